// Exercise sheet 4: the functions you write, in the order of the sheet's tasks.
//
//   Task 1  Gaussian filter
//     a) Image::create_gaussian_kernel_1d, Image::create_gaussian_kernel_2d
//     b) Image::filter
//     c) Image::filter_separable
//   Task 2  Bounding volume hierarchy
//     a) BVH::build_bvh, BVH::reorder_triangles_median
//     b) BVH::intersect_recursive
//   Task 3  (bonus) Fourier transform
//     DiscreteFourier2D::transform
//
// Hand in this file only. You may add helper functions here; do not change the
// declarations in the framework's headers.
//
// (Instructors: this is the reference solution. tools/make_skeleton makes the students'
// file from it: it drops what stands between the BEGIN SOLUTION and END SOLUTION lines,
// and keeps the text after "SKELETON:" in their place.)
#include <cglib/core/cpu_dispatch.h>
#include <cglib/core/discrete_fourier_2d.h>
#include <cglib/core/image.h>
#include <cglib/core/kernel_arguments.h>
#include <cglib/core/parallel.h>
#include <cglib/rt/bvh.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

// =========================================================================================
// Task 1: Gaussian filter
// =========================================================================================

// BEGIN SOLUTION
namespace {

// The normalised 1D Gaussian weights in double precision. The factor 1 / (sqrt(2 pi) sigma)
// cancels in the normalisation, so only exp(-x^2 / (2 sigma^2)) is needed. Double keeps
// sigma^2 from underflowing for tiny sigma (1e-30^2 is 0 in float, and 0 / 0 would be NaN
// at the centre) and from losing the tails' relative precision.
std::vector<double> gaussian_weights(int kernel_size, float sigma)
{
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
// END SOLUTION

// Task 1a: a normalised 1D Gaussian of `kernel_size` taps; the weights sum to 1, are
// symmetric about the centre, and for size 3 and sigma 1 read 0.274 0.452 0.274.
std::vector<float> Image::create_gaussian_kernel_1d(int kernel_size, float sigma)
{
    cglib::check_gaussian_kernel_arguments(kernel_size, sigma); // odd size > 0, finite sigma >= 0
    // BEGIN SOLUTION
    // SKELETON: return {};
    const std::vector<double> weights = gaussian_weights(kernel_size, sigma);
    return std::vector<float>(weights.begin(), weights.end());
    // END SOLUTION
}

// Task 1a: the normalised 2D Gaussian, row by row. Because exp(-(x^2+y^2)/(2 sigma^2)) is
// the product of two 1D Gaussians, the kernel is the outer product of the 1D kernel.
std::vector<float> Image::create_gaussian_kernel_2d(int kernel_size, float sigma)
{
    cglib::check_gaussian_kernel_arguments(kernel_size, sigma);
    // BEGIN SOLUTION
    // SKELETON: return {};
    const std::vector<double> weights = gaussian_weights(kernel_size, sigma);
    std::vector<float> kernel(weights.size() * weights.size());
    for (size_t y = 0; y < weights.size(); ++y)
        for (size_t x = 0; x < weights.size(); ++x)
            kernel[y * weights.size() + x] = static_cast<float>(weights[y] * weights[x]);
    return kernel;
    // END SOLUTION
}

// BEGIN SOLUTION
namespace {

// How the 2D filter is organised, for speed: the image is cut into vertical strips of
// `strip_width` columns, and each thread filters whole strips. Within a strip, blocks of
// `block_pixels` output pixels are summed together: their sums stay in registers while the
// kernel is walked, and the compiler turns the loop over them into vector instructions.
// Every output pixel adds its terms in the same order (kernel row by row, left to right),
// so the result does not depend on the thread count.
constexpr int strip_width = 16;
constexpr int block_pixels = 8;

// Pixels are handled as runs of floats (4 per pixel, RGBA): the loops below then read like
// the vector instructions they compile to, one multiply-add for each float of a block.
constexpr int channels = 4;

const float* floats(const glm::vec4* pixels)
{
    return &pixels->x;
}

// acc[c] += sum_i weights[i] * source[i][c] over the floats c of a block of `Block` pixels,
// where source[i] is `source` moved right by i pixels.
template <int Block>
void add_row_taps(float (&acc)[channels * Block], const float* weights, int taps, const glm::vec4* source)
{
    for (int i = 0; i < taps; ++i) {
        const float w = weights[i];
        const float* s = floats(source + i);
        for (int c = 0; c < channels * Block; ++c)
            acc[c] += w * s[c];
    }
}

template <int Block>
void store(const float (&acc)[channels * Block], glm::vec4* out)
{
    for (int b = 0; b < Block; ++b)
        out[b] = glm::vec4(acc[channels * b], acc[channels * b + 1], acc[channels * b + 2], acc[channels * b + 3]);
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

// The columns [x0 - radius, x0 + width + radius) of every row, so that each output pixel of
// the strip reads its whole horizontal footprint without a bounds check: `rows[y]` points at
// column x0 - radius of row y. Strips away from the image's left and right edges point into
// the image itself; the others are copied through getPixel, which applies the wrap mode.
struct PaddedStrip {
    std::vector<glm::vec4> storage;
    std::vector<const glm::vec4*> rows;

    PaddedStrip(const Image& image, int x0, int width, int radius, Image::WrapMode wrap_mode)
        : rows(static_cast<size_t>(image.height()))
    {
        const int padded_width = width + 2 * radius;
        if (x0 - radius >= 0 && x0 + width + radius <= image.width()) {
            for (int y = 0; y < image.height(); ++y)
                rows[static_cast<size_t>(y)] = &image.pixel(x0 - radius, y);
            return;
        }
        storage.resize(static_cast<size_t>(padded_width) * static_cast<size_t>(image.height()));
        for (int y = 0; y < image.height(); ++y) {
            glm::vec4* row = storage.data() + static_cast<size_t>(y) * static_cast<size_t>(padded_width);
            for (int i = 0; i < padded_width; ++i)
                row[i] = image.getPixel(x0 - radius + i, y, wrap_mode);
            rows[static_cast<size_t>(y)] = row;
        }
    }
};

// The source row that row y reads under the wrap mode, or -1 where ZERO gives zeros.
int wrapped_row(int y, int height, Image::WrapMode wrap_mode)
{
    if (y >= 0 && y < height)
        return y;
    if (wrap_mode == Image::ZERO)
        return -1;
    return wrap_mode == Image::CLAMP ? std::clamp(y, 0, height - 1) : ((y % height) + height) % height;
}

// The row that kernel row offset `y` reads, or null where the ZERO wrap mode gives zeros.
const glm::vec4* source_row(const std::vector<const glm::vec4*>& rows, int y, Image::WrapMode wrap_mode)
{
    const int row = wrapped_row(y, static_cast<int>(rows.size()), wrap_mode);
    return row < 0 ? nullptr : rows[static_cast<size_t>(row)];
}

// For output row y: the source rows of the kernel rows 0..kernel_size-1.
void kernel_rows(const std::vector<const glm::vec4*>& rows, int y, int kernel_size, Image::WrapMode wrap_mode,
                 std::vector<const glm::vec4*>& out)
{
    out.resize(static_cast<size_t>(kernel_size));
    for (int j = 0; j < kernel_size; ++j)
        out[static_cast<size_t>(j)] = source_row(rows, y + j - kernel_size / 2, wrap_mode);
}

int strip_count(int width)
{
    return (width + strip_width - 1) / strip_width;
}

// ---- the separable filter ---------------------------------------------------------------
//
// Both passes compute the same thing, a weighted sum of `taps` rows of pixels,
//   out[x] = sum_t weights[t] * rows[t][x],
// where horizontally rows[t] is the source row moved right by t pixels, and vertically, for
// output row y, the horizontal result of row y + t - radius. It is cheap per
// pixel (2 * taps multiply-adds), so the time goes to how fast the multiply-adds issue and
// how often each pixel travels through memory: the image is cut into strips of
// `separable_strip_width` columns, and each strip is filtered row by row, horizontally into
// a buffer of the last `taps` rows (9 KB for 9 taps), which stays in the cache, and
// vertically from there into the result. The source is read about once (the strips overlap
// by the kernel's radius), the result written once, and no intermediate image is made.
//
// The sums of a block of pixels stay in registers while the taps are walked. They are
// independent of each other, so the CPU works on all of them at once instead of waiting
// for each multiply-add to finish (4 cycles) before starting the next one of the same sum.
// Every output value adds its terms in the same order, whatever the strip and the thread.
//
// 64 columns: measured as fast as wider strips for 9 taps, and faster for 49 taps, whose
// buffer of 49 rows grows with the strip's width.
constexpr int separable_strip_width = 64;

// Writes the `Block` pixels of `out` starting at pixel x (see weighted_sum).
//
// The loops over the block's floats are unrolled completely ("#pragma GCC unroll 64": 64
// floats are the largest block, 16 pixels), so that the compiler sees one vector
// instruction per register of sums and keeps the sums in registers. Left to itself, GCC's
// -O3 fused pairs of taps into a loop over single floats, and copied the sums through the
// stack to the output.
template <int Block>
CGLIB_ALWAYS_INLINE void weighted_sum_block(const float* weights, const glm::vec4* const* rows, int taps, int x,
                                            glm::vec4* out)
{
    // The first tap sets the sums (a kernel has at least one), instead of adding to zeros.
    float acc[channels * Block];
    const float* first = floats(rows[0] + x);
#pragma GCC unroll 64
    for (int c = 0; c < channels * Block; ++c)
        acc[c] = weights[0] * first[c];
    for (int t = 1; t < taps; ++t) {
        const float w = weights[t];
        const float* s = floats(rows[t] + x);
#pragma GCC unroll 64
        for (int c = 0; c < channels * Block; ++c)
            acc[c] += w * s[c];
    }
    float* o = &out[x].x;
#pragma GCC unroll 64
    for (int c = 0; c < channels * Block; ++c)
        o[c] = acc[c];
}

// out[x] = sum_t weights[t] * rows[t][x] for x in [0, columns), in blocks of `Block` pixels
// and single pixels for what is left over.
template <int Block>
CGLIB_ALWAYS_INLINE void weighted_sum(const float* weights, const glm::vec4* const* rows, int taps, int columns,
                                      glm::vec4* out)
{
    int x = 0;
    for (; x + Block <= columns; x += Block)
        weighted_sum_block<Block>(weights, rows, taps, x, out);
    for (; x < columns; ++x)
        weighted_sum_block<1>(weights, rows, taps, x, out);
}

// Filters the columns [x0, x0 + columns) of `image` into `result`, `Block` pixels at a time.
template <int Block>
CGLIB_ALWAYS_INLINE void separable_strip(const Image& image, const std::vector<float>& kernel,
                                         Image::WrapMode wrap_mode, int x0, int columns, Image& result)
{
    const int taps = static_cast<int>(kernel.size());
    const int radius = taps / 2;
    const int height = image.height();
    const auto row_size = static_cast<size_t>(columns);

    // The horizontal results of the last `taps` rows, row p in slot p % taps: all that the
    // vertical pass of an output row reads.
    std::vector<glm::vec4> recent(static_cast<size_t>(taps) * row_size);
    // A source row with the wrap mode's border, for strips at the left and right edges
    // (the others read the image itself).
    const bool inside = x0 - radius >= 0 && x0 + columns + radius <= image.width();
    std::vector<glm::vec4> padded(inside ? 0 : row_size + 2 * static_cast<size_t>(radius));
    std::vector<const glm::vec4*> rows(static_cast<size_t>(taps));

    // Row p of the horizontal pass filters source row p - radius (through the wrap mode);
    // output row y needs rows y .. y + taps - 1, so it is done once row y + taps - 1 is.
    for (int p = 0; p < height + 2 * radius; ++p) {
        glm::vec4* horizontal = &recent[static_cast<size_t>(p % taps) * row_size];
        const int source_y = wrapped_row(p - radius, height, wrap_mode);
        if (source_y < 0) {
            std::fill(horizontal, horizontal + row_size, glm::vec4(0.0f));
        } else {
            const glm::vec4* source = nullptr;
            if (inside) {
                source = &image.pixel(x0 - radius, source_y);
            } else {
                // getPixel only for the pixels outside the image; the rest is copied.
                const int inside_begin = std::max(0, x0 - radius);
                const int inside_end = std::min(image.width(), x0 + columns + radius);
                for (int x = x0 - radius; x < inside_begin; ++x)
                    padded[static_cast<size_t>(x - (x0 - radius))] = image.getPixel(x, source_y, wrap_mode);
                std::copy(&image.pixel(inside_begin, source_y), &image.pixel(inside_end - 1, source_y) + 1,
                          padded.begin() + (inside_begin - (x0 - radius)));
                for (int x = inside_end; x < x0 + columns + radius; ++x)
                    padded[static_cast<size_t>(x - (x0 - radius))] = image.getPixel(x, source_y, wrap_mode);
                source = padded.data();
            }
            for (int t = 0; t < taps; ++t)
                rows[static_cast<size_t>(t)] = source + t;
            weighted_sum<Block>(kernel.data(), rows.data(), taps, columns, horizontal);
        }

        const int y = p - (taps - 1);
        if (y < 0)
            continue;
        for (int t = 0; t < taps; ++t)
            rows[static_cast<size_t>(t)] = &recent[static_cast<size_t>((y + t) % taps) * row_size];
        weighted_sum<Block>(kernel.data(), rows.data(), taps, columns, &result.pixel(x0, y));
    }
}

// The strip in two versions, for the CPUs with AVX2 and FMA and for all others (see
// cglib/core/cpu_dispatch.h). A block of 16 pixels is 64 sums: 8 AVX2 registers of 8 floats,
// enough independent work for both multiply-add units; with SSE2 registers of 4 floats 8
// pixels fill 8 of the 16 registers, and 16 pixels would not fit.
CGLIB_TARGET_AVX2_FMA void separable_strip_avx2(const Image& image, const std::vector<float>& kernel,
                                                Image::WrapMode wrap_mode, int x0, int columns, Image& result)
{
    separable_strip<16>(image, kernel, wrap_mode, x0, columns, result);
}

void separable_strip_baseline(const Image& image, const std::vector<float>& kernel, Image::WrapMode wrap_mode,
                              int x0, int columns, Image& result)
{
    separable_strip<8>(image, kernel, wrap_mode, x0, columns, result);
}

} // namespace
// END SOLUTION

// Task 1b: out(x, y) = sum_{i,j} kernel[j * kernel_size + i] * in(x + i - r, y + j - r)
// with r = kernel_size / 2 and `in` outside the image as `wrap_mode` says (getPixel).
// A constant image stays constant under CLAMP and REPEAT; under ZERO a border pixel loses
// exactly the kernel weight that falls outside the image.
Image Image::filter(const std::vector<float>& kernel, int kernel_size, WrapMode wrap_mode) const
{
    cglib::check_kernel_2d(kernel, kernel_size); // kernel_size^2 weights, odd size
    // BEGIN SOLUTION
    // SKELETON: return Image(width(), height());
    const int radius = kernel_size / 2;
    Image result(width(), height());
    if (empty())
        return result;

    cglib::parallel_for(0, strip_count(width()), [&](int strip_index) {
        const int x0 = strip_index * strip_width;
        const int columns = std::min(strip_width, width() - x0);
        const PaddedStrip strip(*this, x0, columns, radius, wrap_mode);
        std::vector<const glm::vec4*> rows;
        for (int y = 0; y < height(); ++y) {
            kernel_rows(strip.rows, y, kernel_size, wrap_mode, rows);
            glm::vec4* out = &result.pixel(x0, y);
            for_each_block(columns, [&](int x, auto block) {
                constexpr int Block = decltype(block)::value;
                float acc[channels * Block] = {};
                for (int j = 0; j < kernel_size; ++j)
                    if (rows[static_cast<size_t>(j)])
                        add_row_taps<Block>(acc, &kernel[static_cast<size_t>(j) * kernel_size], kernel_size,
                                            rows[static_cast<size_t>(j)] + x);
                store<Block>(acc, out + x);
            });
        }
    });
    return result;
    // END SOLUTION
}

// Task 1c: the 1D kernel applied horizontally, then vertically to that result; for the
// Gaussian this equals `filter` with the 2D kernel (up to float rounding), at 2k instead of
// k^2 multiplications per pixel.
Image Image::filter_separable(const std::vector<float>& kernel, WrapMode wrap_mode) const
{
    cglib::check_kernel_1d(kernel); // an odd number of weights
    // BEGIN SOLUTION
    // SKELETON: return Image(width(), height());
    Image result(width(), height());
    if (empty())
        return result;

    const bool avx2 = cglib::cpu_has_avx2_fma();
    const int strips = (width() + separable_strip_width - 1) / separable_strip_width;
    cglib::parallel_for(0, strips, [&](int strip_index) {
        const int x0 = strip_index * separable_strip_width;
        const int columns = std::min(separable_strip_width, width() - x0);
        if (avx2)
            separable_strip_avx2(*this, kernel, wrap_mode, x0, columns, result);
        else
            separable_strip_baseline(*this, kernel, wrap_mode, x0, columns, result);
    });
    return result;
    // END SOLUTION
}

// =========================================================================================
// Task 2: Bounding volume hierarchy (BVH) with object median split
// =========================================================================================
//
// The tree lives in two arrays (cglib/include/cglib/rt/bvh.h): `nodes`, where nodes[0] is
// the root, and `triangle_indices`, a permutation of the soup's triangle numbers. A node
// owns the num_triangles entries of triangle_indices starting at triangle_idx.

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
    // BEGIN SOLUTION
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
    // END SOLUTION
}

// Task 2a: partitions the range so that no triangle of the first part has its box centre
// after a centre of the second part along `split_axis`, and returns the size of the first
// part, num_triangles / 2 (the parts differ by at most one). std::nth_element does this in
// linear time; a full sort is not needed. (Sorting (centre, index) pairs instead, for
// contiguous reads, measured no faster on the hall scene.) triangle_center() is never NaN (non-finite triangles have +inf), so the comparison is
// a strict weak ordering as nth_element demands.
int BVH::reorder_triangles_median(int first_triangle_idx, int num_triangles, int split_axis)
{
    // BEGIN SOLUTION
    // SKELETON: return num_triangles / 2;
    const auto begin = triangle_indices.begin() + first_triangle_idx;
    const int half = num_triangles / 2;
    std::nth_element(begin, begin + half, begin + num_triangles, [&](int a, int b) {
        return triangle_center(a)[split_axis] < triangle_center(b)[split_axis];
    });
    return half;
    // END SOLUTION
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

    // BEGIN SOLUTION
    // SKELETON: return false;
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
    // END SOLUTION
}

// =========================================================================================
// Task 3 (bonus): Fourier transform
// =========================================================================================

// BEGIN SOLUTION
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
// END SOLUTION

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
    // BEGIN SOLUTION
    // SKELETON: return ComplexImage(input.width, input.height);
    if (input.empty())
        return ComplexImage(input.width, input.height);
    return accumulation == DOUBLE ? separable_dft<double>(input, direction) : separable_dft<float>(input, direction);
    // END SOLUTION
}
