// Exercise sheet 4: the functions you write, in the order of the sheet's tasks.
//
//   Task 1  Gaussian filter
//     a) Image::create_gaussian_kernel_1d, Image::create_gaussian_kernel_2d
//     b) Image::filter
//     c) Image::filter_separable
//
// Hand in this file only. You may add helper functions here; do not change the
// declarations in the framework's headers.
#include <cglib/core/discrete_fourier_2d.h>
#include <cglib/core/image.h>
#include <cglib/core/kernel_arguments.h>
#include <cglib/core/parallel.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

// =========================================================================================
// Task 1: Gaussian filter
// =========================================================================================

namespace {

// The normalised 1D Gaussian weights in double precision. The factor 1 / (sqrt(2 pi) sigma)
// cancels in the normalisation, so only exp(-x^2 / (2 sigma^2)) is needed. Double keeps
// sigma^2 from underflowing for tiny sigma (1e-30^2 is 0 in float, and 0 / 0 would be NaN
// at the centre) and from losing the tails' relative precision.
std::vector<double> gaussian_weights(int kernel_size, float sigma)
{
    cglib::check_gaussian_kernel_arguments(kernel_size, sigma);
    const int radius = kernel_size / 2;
    const double s = sigma;
    std::vector<double> weights(static_cast<size_t>(kernel_size));
    double sum = 0.0;
    for (int i = 0; i < kernel_size; ++i) {
        const double x = i - radius;
        // sigma = 0 is the limit of ever narrower Gaussians: the unit impulse.
        weights[static_cast<size_t>(i)] = (s == 0.0) ? (x == 0.0 ? 1.0 : 0.0) : std::exp(-(x * x) / (2.0 * s * s));
        sum += weights[static_cast<size_t>(i)];
    }
    for (double& w : weights)
        w /= sum; // sum >= 1: the centre weight is exp(0) = 1
    return weights;
}

} // namespace

// Task 1a: a normalised 1D Gaussian of `kernel_size` taps; the weights sum to 1, are
// symmetric about the centre, and for size 3 and sigma 1 read 0.274 0.452 0.274.
std::vector<float> Image::create_gaussian_kernel_1d(int kernel_size, float sigma)
{
    const std::vector<double> weights = gaussian_weights(kernel_size, sigma);
    return std::vector<float>(weights.begin(), weights.end());
}

// Task 1a: the normalised 2D Gaussian, row by row. Because exp(-(x^2+y^2)/(2 sigma^2)) is
// the product of two 1D Gaussians, the kernel is the outer product of the 1D kernel.
std::vector<float> Image::create_gaussian_kernel_2d(int kernel_size, float sigma)
{
    const std::vector<double> weights = gaussian_weights(kernel_size, sigma);
    std::vector<float> kernel(weights.size() * weights.size());
    for (size_t y = 0; y < weights.size(); ++y)
        for (size_t x = 0; x < weights.size(); ++x)
            kernel[y * weights.size() + x] = static_cast<float>(weights[y] * weights[x]);
    return kernel;
}

namespace {

// Pixels filtered together: their sums stay in registers while the kernel is walked, and
// the compiler turns the loop over them into vector instructions.
constexpr int block_pixels = 8;

// acc[b] += sum_i weights[i] * source[i + b] for the `Block` pixels b of a block.
template <int Block>
void add_row_taps(glm::vec4 (&acc)[Block], const float* weights, int taps, const glm::vec4* source)
{
    for (int i = 0; i < taps; ++i) {
        const float w = weights[i];
        for (int b = 0; b < Block; ++b)
            acc[b] += w * source[i + b];
    }
}

// acc[b] += sum_j weights[j] * rows[j][x + b]; a null row stands for zeros (ZERO wrap mode).
template <int Block>
void add_column_taps(glm::vec4 (&acc)[Block], const float* weights, const std::vector<const glm::vec4*>& rows, int x)
{
    for (size_t j = 0; j < rows.size(); ++j) {
        if (!rows[j])
            continue;
        const float w = weights[j];
        const glm::vec4* source = rows[j] + x;
        for (int b = 0; b < Block; ++b)
            acc[b] += w * source[b];
    }
}

// Calls filter_block(x, size) for the blocks of [0, width): `size` is a compile-time
// constant, block_pixels for full blocks and 1 for the pixels left over at the end.
template <typename BlockFunction>
void for_each_block(int width, const BlockFunction& filter_block)
{
    int x = 0;
    for (; x + block_pixels <= width; x += block_pixels)
        filter_block(x, std::integral_constant<int, block_pixels>{});
    for (; x < width; ++x)
        filter_block(x, std::integral_constant<int, 1>{});
}

// Row `y` extended by `radius` pixels on both sides as the wrap mode says, so that every
// output pixel of the row reads its whole horizontal footprint without a bounds check.
void pad_row(const Image& image, int y, int radius, Image::WrapMode wrap_mode, std::vector<glm::vec4>& padded)
{
    padded.resize(static_cast<size_t>(image.width()) + 2 * static_cast<size_t>(radius));
    for (int x = -radius; x < image.width() + radius; ++x)
        padded[static_cast<size_t>(x + radius)] = image.getPixel(x, y, wrap_mode);
}

// The row an output row reads for kernel row offset `y`, or null where ZERO gives zeros.
template <typename Row>
Row* source_row(std::vector<Row*>& rows_by_y, int y, int height, Image::WrapMode wrap_mode)
{
    if (y < 0 || y >= height) {
        if (wrap_mode == Image::ZERO)
            return nullptr;
        y = wrap_mode == Image::CLAMP ? std::clamp(y, 0, height - 1) : ((y % height) + height) % height;
    }
    return rows_by_y[static_cast<size_t>(y)];
}

} // namespace

// Task 1b: out(x, y) = sum_{i,j} kernel[j * kernel_size + i] * in(x + i - r, y + j - r)
// with r = kernel_size / 2 and `in` outside the image as `wrap_mode` says (getPixel).
// A constant image stays constant under CLAMP and REPEAT; under ZERO a border pixel loses
// exactly the kernel weight that falls outside the image.
Image Image::filter(const std::vector<float>& kernel, int kernel_size, WrapMode wrap_mode) const
{
    cglib::check_kernel_2d(kernel, kernel_size);
    const int radius = kernel_size / 2;
    Image result(width(), height());
    if (empty())
        return result;

    // Every row padded once in x; rows above and below are resolved per kernel row.
    std::vector<std::vector<glm::vec4>> padded(static_cast<size_t>(height()));
    cglib::parallel_for(0, height(), [&](int y) { pad_row(*this, y, radius, wrap_mode, padded[static_cast<size_t>(y)]); });
    std::vector<const glm::vec4*> padded_rows(padded.size());
    for (size_t y = 0; y < padded.size(); ++y)
        padded_rows[y] = padded[y].data();

    cglib::parallel_for(0, height(), [&](int y) {
        std::vector<const glm::vec4*> rows(static_cast<size_t>(kernel_size));
        for (int j = 0; j < kernel_size; ++j)
            rows[static_cast<size_t>(j)] = source_row(padded_rows, y + j - radius, height(), wrap_mode);
        glm::vec4* out = &result.pixel(0, y);
        for_each_block(width(), [&](int x, auto block) {
            constexpr int Block = decltype(block)::value;
            glm::vec4 acc[Block] = {};
            for (int j = 0; j < kernel_size; ++j)
                if (rows[static_cast<size_t>(j)]) // padded column x + i is image column x + i - r
                    add_row_taps(acc, &kernel[static_cast<size_t>(j) * kernel_size], kernel_size, rows[static_cast<size_t>(j)] + x);
            std::copy(acc, acc + Block, out + x);
        });
    });
    return result;
}

// Task 1c: the 1D kernel applied horizontally, then vertically to that result; for the
// Gaussian this equals `filter` with the 2D kernel (up to float rounding), at 2k instead of
// k^2 multiplications per pixel.
Image Image::filter_separable(const std::vector<float>& kernel, WrapMode wrap_mode) const
{
    cglib::check_kernel_1d(kernel);
    const int kernel_size = static_cast<int>(kernel.size());
    const int radius = kernel_size / 2;
    Image horizontal(width(), height());
    Image result(width(), height());
    if (empty())
        return result;

    cglib::parallel_for(0, height(), [&](int y) {
        std::vector<glm::vec4> padded;
        pad_row(*this, y, radius, wrap_mode, padded);
        glm::vec4* out = &horizontal.pixel(0, y);
        for_each_block(width(), [&](int x, auto block) {
            constexpr int Block = decltype(block)::value;
            glm::vec4 acc[Block] = {};
            add_row_taps(acc, kernel.data(), kernel_size, padded.data() + x);
            std::copy(acc, acc + Block, out + x);
        });
    });

    std::vector<const glm::vec4*> horizontal_rows(static_cast<size_t>(height()));
    for (int y = 0; y < height(); ++y)
        horizontal_rows[static_cast<size_t>(y)] = &horizontal.pixel(0, y);
    cglib::parallel_for(0, height(), [&](int y) {
        std::vector<const glm::vec4*> rows(static_cast<size_t>(kernel_size));
        for (int j = 0; j < kernel_size; ++j)
            rows[static_cast<size_t>(j)] = source_row(horizontal_rows, y + j - radius, height(), wrap_mode);
        glm::vec4* out = &result.pixel(0, y);
        for_each_block(width(), [&](int x, auto block) {
            constexpr int Block = decltype(block)::value;
            glm::vec4 acc[Block] = {};
            add_column_taps(acc, kernel.data(), rows, x);
            std::copy(acc, acc + Block, out + x);
        });
    });
    return result;
}

// =========================================================================================
// Task 2: Bounding volume hierarchy (BVH) with object median split
// =========================================================================================
//
// The tree lives in two arrays (cglib/include/cglib/rt/bvh.h): `nodes`, where nodes[0] is
// the root, and `triangle_indices`, a permutation of the soup's triangle numbers. A node
// owns the num_triangles entries of triangle_indices starting at triangle_idx.

#include <cglib/rt/bvh.h>

#include <utility>

// Task 2a: builds the subtree of nodes[node_idx]. These must hold when it returns:
//  - the node's box is the smallest box (padded by AABB::extend's epsilon) holding all its
//    triangles;
//  - a node holding more than MAX_TRIANGLES_IN_LEAF triangles is split: its two children
//    get the first and the second part of its index range (so an inner node holds exactly
//    its children's triangles), both `left` and `right` are valid; a leaf keeps -1 in both;
//  - the split axis is X, Y, Z, X, ... by depth, X at the root (depth 0);
//  - every leaf holds 1 to MAX_TRIANGLES_IN_LEAF triangles.
// It terminates for every input: each split gives both children at least
// floor(n / 2) >= 4 triangles, however the triangles lie.
void BVH::build_bvh(int node_idx, int depth)
{
    // Copies, not references: push_back below may move the nodes in memory.
    const int first = nodes[static_cast<size_t>(node_idx)].triangle_idx;
    const int count = nodes[static_cast<size_t>(node_idx)].num_triangles;

    if (count <= MAX_TRIANGLES_IN_LEAF) {
        AABB box;
        for (int i = first; i < first + count; ++i)
            box.extend(triangle_aabb(triangle_indices[static_cast<size_t>(i)]));
        nodes[static_cast<size_t>(node_idx)].aabb = box;
        return;
    }

    const int left_count = reorder_triangles_median(first, count, depth % 3);
    const int left = static_cast<int>(nodes.size());
    Node left_node, right_node;
    left_node.triangle_idx = first;
    left_node.num_triangles = left_count;
    right_node.triangle_idx = first + left_count;
    right_node.num_triangles = count - left_count;
    nodes.push_back(left_node);
    nodes.push_back(right_node);
    nodes[static_cast<size_t>(node_idx)].left = left;
    nodes[static_cast<size_t>(node_idx)].right = left + 1;

    build_bvh(left, depth + 1);
    build_bvh(left + 1, depth + 1);
    // The smallest box around all triangles is the union of the children's smallest boxes;
    // taking it here reads every triangle box once instead of once per level.
    AABB box = nodes[static_cast<size_t>(left)].aabb;
    box.extend(nodes[static_cast<size_t>(left + 1)].aabb);
    nodes[static_cast<size_t>(node_idx)].aabb = box;
}

// Task 2a: partitions the range so that no triangle of the first part has its box centre
// after a centre of the second part along `split_axis`, and returns the size of the first
// part, num_triangles / 2 (the parts differ by at most one). std::nth_element does this in
// linear time; a full sort is not needed. It runs on (centre, index) pairs so that its
// comparisons read one contiguous array instead of looking up a centre per comparison.
// triangle_center() is never NaN (non-finite triangles have +inf), so the comparison is
// a strict weak ordering as nth_element demands.
int BVH::reorder_triangles_median(int first_triangle_idx, int num_triangles, int split_axis)
{
    const auto begin = triangle_indices.begin() + first_triangle_idx;
    const int half = num_triangles / 2;
    std::vector<std::pair<float, int>> keyed(static_cast<size_t>(num_triangles));
    for (int i = 0; i < num_triangles; ++i)
        keyed[static_cast<size_t>(i)] = {triangle_center(begin[i])[split_axis], begin[i]};
    std::nth_element(keyed.begin(), keyed.begin() + half, keyed.end(),
                     [](const std::pair<float, int>& a, const std::pair<float, int>& b) { return a.first < b.first; });
    for (int i = 0; i < num_triangles; ++i)
        begin[i] = keyed[static_cast<size_t>(i)].second;
    return half;
}

// Task 2b: the nearest hit in the subtree that is nearer than isect->t. Leaves are the
// framework's part (intersect_leaf). At an inner node both children's boxes are tested;
// if the ray meets both, the nearer one (smaller entry distance) is searched first, and
// the other only if its box begins before the nearest hit found so far: children may
// overlap, so a hit in the nearer child does not rule out a nearer hit in the other.
bool BVH::intersect_recursive(const Ray& ray, Intersection* isect, int node_idx) const
{
    const Node& node = nodes[static_cast<size_t>(node_idx)];
    if (node.left == -1) // leaf: given by the framework
        return intersect_leaf(node, ray, isect);

    const float t_max = std::min(ray.tmax, isect->t);
    float t_left = 0.0f, t_right = 0.0f;
    const bool hit_left = nodes[static_cast<size_t>(node.left)].aabb.intersect(ray, ray.tmin, t_max, &t_left);
    const bool hit_right = nodes[static_cast<size_t>(node.right)].aabb.intersect(ray, ray.tmin, t_max, &t_right);
    if (hit_left && hit_right) {
        const bool left_first = t_left <= t_right;
        const int nearer = left_first ? node.left : node.right;
        const int farther = left_first ? node.right : node.left;
        const float t_farther = left_first ? t_right : t_left;
        bool found = intersect_recursive(ray, isect, nearer);
        if (t_farther <= isect->t) // skip the farther box if it begins beyond the hit
            found = intersect_recursive(ray, isect, farther) || found;
        return found;
    }
    if (hit_left)
        return intersect_recursive(ray, isect, node.left);
    if (hit_right)
        return intersect_recursive(ray, isect, node.right);
    return false;
}

// =========================================================================================
// Task 3 (bonus): Fourier transform
// =========================================================================================

namespace {

// A complex array of `rows x cols` numbers in split form (real parts and imaginary parts
// in separate arrays, row by row): the inner loops below then work on plain floating-point
// arrays, which the compiler vectorises, instead of std::complex, whose multiplication
// carries NaN checks.
template <typename Real>
struct SplitComplex {
    int rows = 0;
    int cols = 0;
    std::vector<Real> re, im;

    SplitComplex(int rows_, int cols_)
        : rows(rows_), cols(cols_), re(static_cast<size_t>(rows_) * cols_), im(static_cast<size_t>(rows_) * cols_)
    {
    }
    size_t index(int row, int col) const { return static_cast<size_t>(row) * cols + col; }
};

// The array with rows and columns swapped, so that a pass along the rows becomes a pass
// along the first index.
template <typename Real>
SplitComplex<Real> transposed(const SplitComplex<Real>& a)
{
    SplitComplex<Real> t(a.cols, a.rows);
    for (int r = 0; r < a.rows; ++r)
        for (int c = 0; c < a.cols; ++c) {
            t.re[t.index(c, r)] = a.re[a.index(r, c)];
            t.im[t.index(c, r)] = a.im[a.index(r, c)];
        }
    return t;
}

// The centred 1D transform along the first index, for every column at once (M = in.rows):
//   forward (1):  out(k, c) = 1/sqrt(M) sum_m in(m, c) e^{-2 pi i m (k/M - 1/2)}
//   inverse (2):  out(k, c) = 1/sqrt(M) sum_m in(m, c) e^{+2 pi i k (m/M - 1/2)}
// The -1/2 sits on the input index in (1) and on the output index in (2). The exponents
// are -pi i m (2k - M) / M and +pi i k (2m - M) / M, so the phase is fixed by an integer
// modulo 2M: that product is reduced exactly in integers and only then looks up
// e^{sign pi i j / M}, j in [0, 2M), from a table computed in double. No phase error grows
// with m, k or M. Each output row adds M input rows scaled by one twiddle factor each, an
// operation on whole contiguous rows.
template <typename Real>
SplitComplex<Real> centred_dft_along_rows_index(const SplitComplex<Real>& in, DiscreteFourier2D::Direction direction)
{
    const bool forward = direction == DiscreteFourier2D::FORWARD;
    const int sign = forward ? -1 : +1;
    const int M = in.rows;
    const int cols = in.cols;
    const long long period = 2LL * M;
    const double pi = 3.14159265358979323846;
    std::vector<Real> cos_table(static_cast<size_t>(period)), sin_table(static_cast<size_t>(period));
    for (long long j = 0; j < period; ++j) {
        const double angle = sign * pi * static_cast<double>(j) / M;
        cos_table[static_cast<size_t>(j)] = static_cast<Real>(std::cos(angle));
        sin_table[static_cast<size_t>(j)] = static_cast<Real>(std::sin(angle));
    }
    const Real scale = static_cast<Real>(1.0 / std::sqrt(static_cast<double>(M)));

    SplitComplex<Real> out(M, cols);
    cglib::parallel_for(0, M, [&](int k) {
        std::vector<Real> sum_re(static_cast<size_t>(cols), Real(0)), sum_im(static_cast<size_t>(cols), Real(0));
        auto mod_period = [&](long long v) { return ((v % period) + period) % period; };
        // The phase index for m = 0 and its increase from m to m + 1, both modulo 2M:
        // forward m (2k - M) starts at 0 and grows by 2k - M; inverse 2km - kM starts at
        // -kM and grows by 2k.
        long long phase = forward ? 0 : mod_period(-1LL * k * M);
        const long long step = forward ? mod_period(2LL * k - M) : mod_period(2LL * k);
        for (int m = 0; m < M; ++m) {
            const Real wr = cos_table[static_cast<size_t>(phase)];
            const Real wi = sin_table[static_cast<size_t>(phase)];
            const Real* xr = &in.re[in.index(m, 0)];
            const Real* xi = &in.im[in.index(m, 0)];
            for (int c = 0; c < cols; ++c) {
                sum_re[static_cast<size_t>(c)] += xr[c] * wr - xi[c] * wi;
                sum_im[static_cast<size_t>(c)] += xr[c] * wi + xi[c] * wr;
            }
            phase += step;
            if (phase >= period)
                phase -= period;
        }
        for (int c = 0; c < cols; ++c) {
            out.re[out.index(k, c)] = sum_re[static_cast<size_t>(c)] * scale;
            out.im[out.index(k, c)] = sum_im[static_cast<size_t>(c)] * scale;
        }
    });
    return out;
}

template <typename Real>
ComplexImage separable_dft(const ComplexImage& input, DiscreteFourier2D::Direction direction)
{
    // Rows of the split array are image rows y, columns are image columns x.
    SplitComplex<Real> image(input.height, input.width);
    for (size_t i = 0; i < input.values.size(); ++i) {
        image.re[i] = input.values[i].real();
        image.im[i] = input.values[i].imag();
    }
    // All rows (along x, after a transpose puts x first), then all columns (along y).
    const SplitComplex<Real> rows_done = transposed(centred_dft_along_rows_index(transposed(image), direction));
    const SplitComplex<Real> result = centred_dft_along_rows_index(rows_done, direction);

    ComplexImage output(input.width, input.height);
    for (size_t i = 0; i < output.values.size(); ++i)
        output.values[i] = {static_cast<float>(result.re[i]), static_cast<float>(result.im[i])};
    return output;
}

} // namespace

// Task 3: the centred, unitary DFT of the sheet, equation (1) forward and (2) inverse.
// Separable: the 2D sum is a 1D transform along every row followed by a 1D transform along
// every column, O(MN (M + N)) instead of O(M^2 N^2). It works for any M and N. Invariants:
// transform(transform(x, FORWARD), INVERSE) == x, sum |X|^2 == sum |x|^2 (Parseval), and a
// real image gives a spectrum with X(k, l) = conj(X(-k, -l)) about the centre.
ComplexImage DiscreteFourier2D::transform(const ComplexImage& input, Direction direction, Accumulation accumulation)
{
    if (input.width < 0 || input.height < 0 ||
        input.values.size() != static_cast<size_t>(input.width) * static_cast<size_t>(input.height))
        throw std::invalid_argument("DiscreteFourier2D::transform: input of " + std::to_string(input.width) + "x" +
                                    std::to_string(input.height) + " holds " + std::to_string(input.values.size()) +
                                    " numbers");
    if (input.empty())
        return ComplexImage(input.width, input.height);
    return accumulation == DOUBLE ? separable_dft<double>(input, direction) : separable_dft<float>(input, direction);
}
