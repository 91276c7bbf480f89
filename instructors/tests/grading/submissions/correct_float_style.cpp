// SUBMISSION: correct
// WHAT: float kernels (x / sigma first, so tiny sigma gives no NaN), 2D kernel from the 2D formula, explicit index arithmetic, std::sort, DFT with std::polar per term
//
// Exercise sheet 4: Gaussian filter, BVH with object median split, Fourier bonus.
#include <cglib/core/discrete_fourier_2d.h>
#include <cglib/core/image.h>
#include <cglib/core/kernel_arguments.h>
#include <cglib/rt/bvh.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

// ---- Task 1a ------------------------------------------------------------------------------

// exp(-x^2 / (2 sigma^2)) written as exp(-(x / sigma)^2 / 2): sigma^2 would underflow to 0
// in float for sigma around 1e-30, and 0 / 0 at the centre is NaN. x / sigma is at worst
// +-inf (weight 0) or 0 at the centre (weight 1); for huge sigma it is 0 (all weights 1).
static float gauss_weight(float distance, float sigma)
{
    const float t = distance / sigma;
    return std::exp(-0.5f * t * t);
}

std::vector<float> Image::create_gaussian_kernel_1d(int kernel_size, float sigma)
{
    cglib::check_gaussian_kernel_arguments(kernel_size, sigma);
    const int center = kernel_size / 2;
    std::vector<float> kernel(kernel_size, 0.0f);
    if (sigma == 0.0f) { // the limit: all weight at the centre
        kernel[center] = 1.0f;
        return kernel;
    }
    float sum = 0.0f;
    for (int i = 0; i < kernel_size; ++i) {
        kernel[i] = gauss_weight(float(i - center), sigma);
        sum += kernel[i];
    }
    for (int i = 0; i < kernel_size; ++i)
        kernel[i] /= sum;
    return kernel;
}

std::vector<float> Image::create_gaussian_kernel_2d(int kernel_size, float sigma)
{
    cglib::check_gaussian_kernel_arguments(kernel_size, sigma);
    const int center = kernel_size / 2;
    std::vector<float> kernel(kernel_size * kernel_size, 0.0f);
    if (sigma == 0.0f) {
        kernel[center * kernel_size + center] = 1.0f;
        return kernel;
    }
    float sum = 0.0f;
    for (int j = 0; j < kernel_size; ++j)
        for (int i = 0; i < kernel_size; ++i) {
            const float tx = float(i - center) / sigma;
            const float ty = float(j - center) / sigma;
            const float w = std::exp(-0.5f * (tx * tx + ty * ty));
            kernel[j * kernel_size + i] = w;
            sum += w;
        }
    for (float& w : kernel)
        w /= sum;
    return kernel;
}

// ---- Task 1b ------------------------------------------------------------------------------

Image Image::filter(const std::vector<float>& kernel, int kernel_size, WrapMode wrap_mode) const
{
    cglib::check_kernel_2d(kernel, kernel_size);
    const int w = width(), h = height();
    const int r = kernel_size / 2;
    Image out(w, h);
    std::vector<glm::vec4>& dst = out.pixels();
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            glm::vec4 acc(0.0f);
            for (int ky = 0; ky < kernel_size; ++ky) {
                const int sy = y + ky - r;
                const float* row = &kernel[ky * kernel_size];
                for (int kx = 0; kx < kernel_size; ++kx) {
                    const int sx = x + kx - r;
                    acc += row[kx] * getPixel(sx, sy, wrap_mode);
                }
            }
            dst[y * w + x] = acc;
        }
    }
    return out;
}

// ---- Task 1c ------------------------------------------------------------------------------

Image Image::filter_separable(const std::vector<float>& kernel, WrapMode wrap_mode) const
{
    cglib::check_kernel_1d(kernel);
    const int w = width(), h = height();
    const int size = int(kernel.size());
    const int r = size / 2;

    Image rows(w, h); // pass 1: along x
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            glm::vec4 acc(0.0f);
            for (int k = 0; k < size; ++k)
                acc += kernel[k] * getPixel(x + k - r, y, wrap_mode);
            rows.pixels()[y * w + x] = acc;
        }

    Image out(w, h); // pass 2: along y, on the result of pass 1
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            glm::vec4 acc(0.0f);
            for (int k = 0; k < size; ++k)
                acc += kernel[k] * rows.getPixel(x, y + k - r, wrap_mode);
            out.pixels()[y * w + x] = acc;
        }
    return out;
}

// ---- Task 2a ------------------------------------------------------------------------------

void BVH::build_bvh(int node_idx, int depth)
{
    // Only indices into nodes: push_back below may reallocate it.
    const int first = nodes[node_idx].triangle_idx;
    const int n = nodes[node_idx].num_triangles;

    if (n <= MAX_TRIANGLES_IN_LEAF) {
        AABB box;
        for (int i = first; i < first + n; ++i)
            box.extend(triangle_aabb(triangle_indices[i]));
        nodes[node_idx].aabb = box;
        return;
    }

    const int n_left = reorder_triangles_median(first, n, depth % 3);

    const int left = int(nodes.size());
    const int right = left + 1;
    nodes.push_back(Node());
    nodes.push_back(Node());
    nodes[left].triangle_idx = first;
    nodes[left].num_triangles = n_left;
    nodes[right].triangle_idx = first + n_left;
    nodes[right].num_triangles = n - n_left;
    nodes[node_idx].left = left;
    nodes[node_idx].right = right;

    build_bvh(left, depth + 1);
    build_bvh(right, depth + 1);

    // On the way back up: the union of the children's boxes is the box of all triangles.
    AABB box;
    box.extend(nodes[left].aabb);
    box.extend(nodes[right].aabb);
    nodes[node_idx].aabb = box;
}

int BVH::reorder_triangles_median(int first_triangle_idx, int num_triangles, int split_axis)
{
    std::sort(triangle_indices.begin() + first_triangle_idx,
              triangle_indices.begin() + first_triangle_idx + num_triangles,
              [this, split_axis](int a, int b) { return triangle_center(a)[split_axis] < triangle_center(b)[split_axis]; });
    return num_triangles / 2;
}

// ---- Task 2b ------------------------------------------------------------------------------

bool BVH::intersect_recursive(const Ray& ray, Intersection* isect, int node_idx) const
{
    const Node& node = nodes[static_cast<size_t>(node_idx)];
    if (node.left == -1) // leaf: given by the framework
        return intersect_leaf(node, ray, isect);

    int first = node.left, second = node.right;
    float t_first = 0.0f, t_second = 0.0f;
    const float t_end = std::min(ray.tmax, isect->t);
    bool hit_first = nodes[first].aabb.intersect(ray, ray.tmin, t_end, &t_first);
    bool hit_second = nodes[second].aabb.intersect(ray, ray.tmin, t_end, &t_second);
    if (hit_second && (!hit_first || t_second < t_first)) {
        std::swap(first, second);
        std::swap(t_first, t_second);
        std::swap(hit_first, hit_second);
    }

    bool found = false;
    if (hit_first)
        found = intersect_recursive(ray, isect, first);
    // The boxes may overlap: the other child can still hold a nearer hit.
    if (hit_second && t_second <= isect->t)
        found = intersect_recursive(ray, isect, second) || found;
    return found;
}

// ---- Task 3 (bonus) -----------------------------------------------------------------------

namespace {

const double PI = 3.14159265358979323846;

// One line of n values, read and written at data[offset + i * step]: the centred 1D
// transform, sum_m x_m e^{sign 2 pi i (m k / n - m / 2)} (forward: exponent m (k/n - 1/2),
// inverse: k (m/n - 1/2)) times 1/sqrt(n), summed in Sum.
template <typename Sum>
void transform_line(std::vector<std::complex<double>>& data, int offset, int step, int n,
                    DiscreteFourier2D::Direction direction)
{
    const bool forward = direction == DiscreteFourier2D::FORWARD;
    std::vector<std::complex<double>> in(n);
    for (int i = 0; i < n; ++i)
        in[i] = data[offset + i * step];
    for (int k = 0; k < n; ++k) {
        Sum sum = 0;
        for (int m = 0; m < n; ++m) {
            const double phase = forward ? -2.0 * PI * m * (double(k) / n - 0.5) : 2.0 * PI * k * (double(m) / n - 0.5);
            sum += Sum(in[m] * std::polar(1.0, phase));
        }
        data[offset + k * step] = std::complex<double>(sum) / std::sqrt(double(n));
    }
}

template <typename Sum>
ComplexImage transform_2d(const ComplexImage& input, DiscreteFourier2D::Direction direction)
{
    const int w = input.width, h = input.height;
    std::vector<std::complex<double>> data(input.values.begin(), input.values.end());
    for (int y = 0; y < h; ++y) // every row
        transform_line<Sum>(data, y * w, 1, w, direction);
    for (int x = 0; x < w; ++x) // every column
        transform_line<Sum>(data, x, w, h, direction);
    ComplexImage result(w, h);
    for (size_t i = 0; i < data.size(); ++i)
        result.values[i] = std::complex<float>(data[i]);
    return result;
}

} // namespace

ComplexImage DiscreteFourier2D::transform(const ComplexImage& input, Direction direction, Accumulation accumulation)
{
    input.check_size();
    if (input.empty())
        return ComplexImage(input.width, input.height);
    if (accumulation == FLOAT)
        return transform_2d<std::complex<float>>(input, direction);
    return transform_2d<std::complex<double>>(input, direction);
}
