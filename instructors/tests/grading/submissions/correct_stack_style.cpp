// SUBMISSION: correct
// WHAT: 2D kernel from the formula in double, separable filter through a temporary std::vector<glm::vec4> with its own wrap helper, build_bvh fills the children's boxes on the way down, explicit-stack traversal (nearer child first), DFT rows and columns through one strided helper
//
// Exercise sheet 4 -- my solution.
#include <cglib/core/discrete_fourier_2d.h>
#include <cglib/core/image.h>
#include <cglib/core/kernel_arguments.h>
#include <cglib/rt/bvh.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <complex>
#include <utility>
#include <vector>

namespace {

// Unnormalised Gaussian exp(-d2 / (2 sigma^2)) in double: in double sigma^2 does not
// underflow for any positive float sigma (FLT_TRUE_MIN^2 is about 2e-90).
double gaussian(double d2, double sigma)
{
    return std::exp(-d2 / (2.0 * sigma * sigma));
}

std::vector<float> normalised(const std::vector<double>& weights)
{
    double total = 0.0;
    for (double w : weights)
        total += w;
    std::vector<float> result;
    result.reserve(weights.size());
    for (double w : weights)
        result.push_back(static_cast<float>(w / total));
    return result;
}

} // namespace

// Task 1a
std::vector<float> Image::create_gaussian_kernel_1d(int kernel_size, float sigma)
{
    cglib::check_gaussian_kernel_arguments(kernel_size, sigma);
    const int half = kernel_size / 2;
    std::vector<double> w(static_cast<size_t>(kernel_size), 0.0);
    for (int i = -half; i <= half; ++i) {
        if (sigma > 0.0f)
            w[static_cast<size_t>(i + half)] = gaussian(double(i) * i, sigma);
        else
            w[static_cast<size_t>(i + half)] = i == 0 ? 1.0 : 0.0; // sigma 0: unit impulse
    }
    return normalised(w);
}

// Task 1a
std::vector<float> Image::create_gaussian_kernel_2d(int kernel_size, float sigma)
{
    cglib::check_gaussian_kernel_arguments(kernel_size, sigma);
    const int half = kernel_size / 2;
    std::vector<double> w;
    w.reserve(static_cast<size_t>(kernel_size) * static_cast<size_t>(kernel_size));
    for (int y = -half; y <= half; ++y)
        for (int x = -half; x <= half; ++x) {
            if (sigma > 0.0f)
                w.push_back(gaussian(double(x) * x + double(y) * y, sigma));
            else
                w.push_back(x == 0 && y == 0 ? 1.0 : 0.0);
        }
    return normalised(w);
}

// Task 1b
Image Image::filter(const std::vector<float>& kernel, int kernel_size, WrapMode wrap_mode) const
{
    cglib::check_kernel_2d(kernel, kernel_size);
    const int half = kernel_size / 2;
    Image result(width(), height());
    for (int y = 0; y < height(); ++y)
        for (int x = 0; x < width(); ++x) {
            glm::vec4 value(0.0f);
            int k = 0; // runs through the kernel row by row
            for (int dy = -half; dy <= half; ++dy)
                for (int dx = -half; dx <= half; ++dx)
                    value += kernel[static_cast<size_t>(k++)] * getPixel(x + dx, y + dy, wrap_mode);
            result.setPixel(x, y, value);
        }
    return result;
}

namespace {

// Where coordinate c of a line of n pixels reads under the wrap mode; -1 for "zero".
int wrapped(int c, int n, Image::WrapMode mode)
{
    if (c >= 0 && c < n)
        return c;
    switch (mode) {
    case Image::CLAMP:
        return c < 0 ? 0 : n - 1;
    case Image::REPEAT: {
        const int m = c % n;
        return m < 0 ? m + n : m;
    }
    case Image::ZERO:
    default:
        return -1;
    }
}

} // namespace

// Task 1c
Image Image::filter_separable(const std::vector<float>& kernel, WrapMode wrap_mode) const
{
    cglib::check_kernel_1d(kernel);
    const int w = width(), h = height();
    const int half = static_cast<int>(kernel.size()) / 2;

    // Horizontal pass into a plain buffer, row by row.
    std::vector<glm::vec4> tmp(static_cast<size_t>(w) * static_cast<size_t>(h), glm::vec4(0.0f));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            glm::vec4 value(0.0f);
            for (int d = -half; d <= half; ++d)
                value += kernel[static_cast<size_t>(d + half)] * getPixel(x + d, y, wrap_mode);
            tmp[static_cast<size_t>(y) * w + x] = value;
        }

    // Vertical pass over the buffer; it is not an Image, so the wrap mode is applied here.
    Image result(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            glm::vec4 value(0.0f);
            for (int d = -half; d <= half; ++d) {
                const int sy = wrapped(y + d, h, wrap_mode);
                if (sy >= 0)
                    value += kernel[static_cast<size_t>(d + half)] * tmp[static_cast<size_t>(sy) * w + x];
            }
            result.setPixel(x, y, value);
        }
    return result;
}

namespace {

AABB box_of_range(const BVH& bvh, int first, int count)
{
    AABB box;
    for (int i = first; i < first + count; ++i)
        box.extend(bvh.triangle_aabb(bvh.triangle_indices[static_cast<size_t>(i)]));
    return box;
}

} // namespace

// Task 2a. The root's box is computed when the build starts at the root; every other box
// is filled in by the parent as it creates the child, so each node arrives with its box.
void BVH::build_bvh(int node_idx, int depth)
{
    if (node_idx == 0)
        nodes[0].aabb = box_of_range(*this, nodes[0].triangle_idx, nodes[0].num_triangles);

    const int start = nodes[static_cast<size_t>(node_idx)].triangle_idx;
    const int count = nodes[static_cast<size_t>(node_idx)].num_triangles;
    if (count <= MAX_TRIANGLES_IN_LEAF)
        return; // a leaf: left and right stay -1

    const int split = reorder_triangles_median(start, count, depth % 3);

    Node a;
    a.triangle_idx = start;
    a.num_triangles = split;
    a.aabb = box_of_range(*this, a.triangle_idx, a.num_triangles);
    Node b;
    b.triangle_idx = start + split;
    b.num_triangles = count - split;
    b.aabb = box_of_range(*this, b.triangle_idx, b.num_triangles);

    const int a_idx = static_cast<int>(nodes.size());
    nodes.push_back(a);
    const int b_idx = static_cast<int>(nodes.size());
    nodes.push_back(b);
    // nodes may have moved: write through the index, never through an old reference
    nodes[static_cast<size_t>(node_idx)].left = a_idx;
    nodes[static_cast<size_t>(node_idx)].right = b_idx;

    build_bvh(a_idx, depth + 1);
    build_bvh(b_idx, depth + 1);
}

// Task 2a
int BVH::reorder_triangles_median(int first_triangle_idx, int num_triangles, int split_axis)
{
    std::vector<int>::iterator first = triangle_indices.begin() + first_triangle_idx;
    std::vector<int>::iterator last = first + num_triangles;
    std::vector<int>::iterator middle = first + num_triangles / 2;
    auto before = [this, split_axis](int lhs, int rhs) {
        return triangle_center(lhs)[split_axis] < triangle_center(rhs)[split_axis];
    };
    std::nth_element(first, middle, last, before);
    return static_cast<int>(middle - first);
}

// Task 2b, with an explicit stack instead of recursive calls: the nearer child is taken
// next, the farther one waits on the stack with its entry distance and is dropped when it
// comes up if a hit nearer than that entry has been found in the meantime.
bool BVH::intersect_recursive(const Ray& ray, Intersection* isect, int node_idx) const
{
    const Node& node = nodes[static_cast<size_t>(node_idx)];
    if (node.left == -1) // leaf: given by the framework
        return intersect_leaf(node, ray, isect);

    bool found = false;
    std::vector<std::pair<int, float>> stack; // node, entry distance
    stack.reserve(2 * BVH::max_depth);
    stack.emplace_back(node_idx, ray.tmin);
    while (!stack.empty()) {
        const std::pair<int, float> top = stack.back();
        stack.pop_back();
        if (top.second > isect->t)
            continue; // begins behind the nearest hit so far
        const Node& current = nodes[static_cast<size_t>(top.first)];
        if (current.left == -1) {
            if (intersect_leaf(current, ray, isect))
                found = true;
            continue;
        }
        const float limit = std::min(ray.tmax, isect->t);
        float t_l = 0.0f, t_r = 0.0f;
        const bool l = nodes[static_cast<size_t>(current.left)].aabb.intersect(ray, ray.tmin, limit, &t_l);
        const bool r = nodes[static_cast<size_t>(current.right)].aabb.intersect(ray, ray.tmin, limit, &t_r);
        if (l && r) {
            // Push the farther child first, so that the nearer one is popped next.
            if (t_l <= t_r) {
                stack.emplace_back(current.right, t_r);
                stack.emplace_back(current.left, t_l);
            } else {
                stack.emplace_back(current.left, t_l);
                stack.emplace_back(current.right, t_r);
            }
        } else if (l) {
            stack.emplace_back(current.left, t_l);
        } else if (r) {
            stack.emplace_back(current.right, t_r);
        }
    }
    return found;
}

// Task 3 (bonus)
namespace {

// In-place centred unitary 1D DFT of the n values line[0], line[stride], ..., summed in
// type S. e^{-2 pi i m (k/n - 1/2)} = (-1)^m w^{-mk} and e^{2 pi i k (m/n - 1/2)} =
// (-1)^k w^{mk} with w = e^{2 pi i / n}; m k is reduced modulo n before it becomes an
// angle, so long lines keep exact phases.
template <typename S>
void dft_strided(std::complex<double>* line, int n, int stride, bool forward)
{
    const double two_pi = 6.283185307179586476925;
    std::vector<std::complex<double>> twiddle(static_cast<size_t>(n));
    for (int j = 0; j < n; ++j)
        twiddle[static_cast<size_t>(j)] = std::polar(1.0, (forward ? -two_pi : two_pi) * j / n);

    std::vector<std::complex<double>> out(static_cast<size_t>(n));
    for (int k = 0; k < n; ++k) {
        std::complex<S> acc(0, 0);
        for (int m = 0; m < n; ++m) {
            const long long mk = static_cast<long long>(m) * k % n;
            std::complex<double> term = line[static_cast<std::ptrdiff_t>(m) * stride] * twiddle[static_cast<size_t>(mk)];
            if (forward && (m & 1))
                term = -term;
            acc += std::complex<S>(term);
        }
        std::complex<double> value(acc);
        if (!forward && (k & 1))
            value = -value;
        out[static_cast<size_t>(k)] = value / std::sqrt(static_cast<double>(n));
    }
    for (int k = 0; k < n; ++k)
        line[static_cast<std::ptrdiff_t>(k) * stride] = out[static_cast<size_t>(k)];
}

template <typename S>
ComplexImage dft_2d(const ComplexImage& input, bool forward)
{
    const int w = input.width, h = input.height;
    std::vector<std::complex<double>> grid(input.values.begin(), input.values.end());
    for (int y = 0; y < h; ++y)
        dft_strided<S>(grid.data() + static_cast<std::ptrdiff_t>(y) * w, w, 1, forward); // row y
    for (int x = 0; x < w; ++x)
        dft_strided<S>(grid.data() + x, h, w, forward); // column x
    ComplexImage output(w, h);
    std::transform(grid.begin(), grid.end(), output.values.begin(),
                   [](const std::complex<double>& z) { return std::complex<float>(z); });
    return output;
}

} // namespace

ComplexImage DiscreteFourier2D::transform(const ComplexImage& input, Direction direction, Accumulation accumulation)
{
    input.check_size();
    if (input.empty())
        return ComplexImage(input.width, input.height);
    const bool forward = direction == FORWARD;
    return accumulation == FLOAT ? dft_2d<float>(input, forward) : dft_2d<double>(input, forward);
}
