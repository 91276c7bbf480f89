// SUBMISSION: correct
// WHAT: the shortest readable solution: double kernel with the centre tap set to 1, outer product, one pass helper for the separable filter, nodes.resize, array-indexed children, naive separable DFT
#include <cglib/core/discrete_fourier_2d.h>
#include <cglib/core/image.h>
#include <cglib/core/kernel_arguments.h>
#include <cglib/rt/bvh.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

std::vector<float> Image::create_gaussian_kernel_1d(int kernel_size, float sigma)
{
    cglib::check_gaussian_kernel_arguments(kernel_size, sigma);
    // In double, so that sigma^2 never underflows; sigma = 0 gives exp(-inf) = 0 off the centre.
    const int r = kernel_size / 2;
    std::vector<double> w(kernel_size);
    double sum = 0.0;
    for (int i = 0; i < kernel_size; ++i)
        sum += w[i] = i == r ? 1.0 : std::exp(-double(i - r) * (i - r) / (2.0 * sigma * sigma));
    std::vector<float> kernel;
    for (double x : w)
        kernel.push_back(float(x / sum));
    return kernel;
}

std::vector<float> Image::create_gaussian_kernel_2d(int kernel_size, float sigma)
{
    const std::vector<float> g = create_gaussian_kernel_1d(kernel_size, sigma);
    std::vector<float> kernel;
    for (float gy : g)
        for (float gx : g)
            kernel.push_back(gy * gx);
    return kernel;
}

Image Image::filter(const std::vector<float>& kernel, int kernel_size, WrapMode wrap_mode) const
{
    cglib::check_kernel_2d(kernel, kernel_size);
    const int r = kernel_size / 2;
    Image out(width(), height());
    for (int y = 0; y < height(); ++y)
        for (int x = 0; x < width(); ++x)
            for (int j = -r; j <= r; ++j)
                for (int i = -r; i <= r; ++i)
                    out.pixel(x, y) += kernel[(j + r) * kernel_size + i + r] * getPixel(x + i, y + j, wrap_mode);
    return out;
}

// One pass of a 1D kernel along the direction (dx, dy).
static Image filter_1d(const Image& in, const std::vector<float>& kernel, int dx, int dy, Image::WrapMode wrap_mode)
{
    const int r = int(kernel.size()) / 2;
    Image out(in.width(), in.height());
    for (int y = 0; y < in.height(); ++y)
        for (int x = 0; x < in.width(); ++x)
            for (int i = -r; i <= r; ++i)
                out.pixel(x, y) += kernel[i + r] * in.getPixel(x + i * dx, y + i * dy, wrap_mode);
    return out;
}

Image Image::filter_separable(const std::vector<float>& kernel, WrapMode wrap_mode) const
{
    cglib::check_kernel_1d(kernel);
    return filter_1d(filter_1d(*this, kernel, 1, 0, wrap_mode), kernel, 0, 1, wrap_mode);
}

void BVH::build_bvh(int node_idx, int depth)
{
    const int first = nodes[node_idx].triangle_idx, n = nodes[node_idx].num_triangles;
    for (int i = first; i < first + n; ++i)
        nodes[node_idx].aabb.extend(triangle_aabb(triangle_indices[i]));
    if (n <= MAX_TRIANGLES_IN_LEAF)
        return;
    const int half = reorder_triangles_median(first, n, depth % 3);
    const int l = int(nodes.size());
    nodes.resize(l + 2); // invalidates references into nodes: indices only
    nodes[l].triangle_idx = first;
    nodes[l].num_triangles = half;
    nodes[l + 1].triangle_idx = first + half;
    nodes[l + 1].num_triangles = n - half;
    nodes[node_idx].left = l;
    nodes[node_idx].right = l + 1;
    build_bvh(l, depth + 1);
    build_bvh(l + 1, depth + 1);
}

int BVH::reorder_triangles_median(int first_triangle_idx, int num_triangles, int split_axis)
{
    const auto begin = triangle_indices.begin() + first_triangle_idx;
    std::nth_element(begin, begin + num_triangles / 2, begin + num_triangles, [&](int a, int b) {
        return triangle_center(a)[split_axis] < triangle_center(b)[split_axis];
    });
    return num_triangles / 2;
}

bool BVH::intersect_recursive(const Ray& ray, Intersection* isect, int node_idx) const
{
    const Node& node = nodes[static_cast<size_t>(node_idx)];
    if (node.left == -1) // leaf: given by the framework
        return intersect_leaf(node, ray, isect);

    const int child[2] = {node.left, node.right};
    float t[2];
    bool hit[2];
    for (int i = 0; i < 2; ++i)
        hit[i] = nodes[child[i]].aabb.intersect(ray, ray.tmin, std::min(ray.tmax, isect->t), &t[i]);
    const int a = hit[1] && (!hit[0] || t[1] < t[0]) ? 1 : 0, b = 1 - a; // a: the nearer child
    bool found = hit[a] && intersect_recursive(ray, isect, child[a]);
    if (hit[b] && t[b] <= isect->t) // boxes overlap: the other child may still hold a nearer hit
        found = intersect_recursive(ray, isect, child[b]) || found;
    return found;
}

// The centred unitary 1D DFT of v, with the sums in T.
template <typename T>
static void dft_1d(std::vector<std::complex<double>>& v, bool forward)
{
    const double pi = 3.14159265358979323846;
    const int n = int(v.size());
    std::vector<std::complex<double>> out(n);
    for (int k = 0; k < n; ++k) {
        std::complex<T> sum = 0;
        for (int m = 0; m < n; ++m) {
            // forward: e^{-2 pi i m (k/n - 1/2)}, inverse: e^{+2 pi i k (m/n - 1/2)}
            const double turns = forward ? -m * (double(k) / n - 0.5) : k * (double(m) / n - 0.5);
            sum += std::complex<T>(v[m] * std::polar(1.0, 2.0 * pi * turns));
        }
        out[k] = std::complex<double>(sum) / std::sqrt(double(n));
    }
    v = out;
}

template <typename T>
static ComplexImage dft_2d(ComplexImage data, bool forward)
{
    std::vector<std::complex<double>> line;
    for (int y = 0; y < data.height; ++y) { // rows
        line.assign(data.values.begin() + y * data.width, data.values.begin() + (y + 1) * data.width);
        dft_1d<T>(line, forward);
        for (int x = 0; x < data.width; ++x)
            data.at(x, y) = std::complex<float>(line[x]);
    }
    for (int x = 0; x < data.width; ++x) { // columns
        line.clear();
        for (int y = 0; y < data.height; ++y)
            line.push_back(data.at(x, y));
        dft_1d<T>(line, forward);
        for (int y = 0; y < data.height; ++y)
            data.at(x, y) = std::complex<float>(line[y]);
    }
    return data;
}

ComplexImage DiscreteFourier2D::transform(const ComplexImage& input, Direction direction, Accumulation accumulation)
{
    input.check_size();
    return accumulation == FLOAT ? dft_2d<float>(input, direction == FORWARD) : dft_2d<double>(input, direction == FORWARD);
}
