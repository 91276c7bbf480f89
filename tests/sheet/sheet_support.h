// The helpers of the sheet's tests (tests/sheet/*_test.cpp), shipped with them:
//  - the float error bounds that every tolerance comes from;
//  - the inputs that the tests share with their golden values (the test image, the filter
//    kernels, the Fourier inputs, the meshes whose trees are stored);
//  - readers of the golden values in tests/sheet/data/, which the reference solution wrote;
//  - the invariants of task 2a as checks, and the brute-force nearest hit of task 2b.
// The bounds are defined in sheet_support_bounds.cpp, the comparisons, invariants and brute
// force in sheet_support_checks.cpp, the inputs and readers in sheet_support.cpp.
#pragma once

#include "bvh_meshes.h"

#include <cglib/core/complex_image.h>
#include <cglib/core/discrete_fourier_2d.h>
#include <cglib/core/image.h>
#include <cglib/rt/brute_force.h>
#include <cglib/rt/bvh.h>
#include <cglib/rt/bvh_trace.h>

#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace sheet {

// =========================================================================================
// Float error bounds
// =========================================================================================
//
// A tolerance is never "what the reference happens to get": it is a bound on the rounding
// error of every correct way to compute the result in float (Higham, "Accuracy and
// Stability of Numerical Algorithms", 2nd ed., chapters 2 and 3). Results outside it are
// wrong, whatever the order of the sums.

/// The unit roundoff: a correctly rounded +, -, *, / or sqrt has a relative error of at
/// most u (2^-24 for float, 2^-53 for double).
constexpr double float_u = 0x1p-24;
constexpr double double_u = 0x1p-53;

/// gamma(n) = n u / (1 - n u) (Higham, lemma 3.1): n roundings in a row change a result by
/// a factor within 1 +- gamma(n). A sum of n positive terms, or a dot product of n products,
/// computed in float in any order, is within gamma(n) sum |terms| of the exact one.
double gamma_float(long long n);
double gamma_double(long long n);

/// Kernels (task 1a). Weight `index` (row by row) of the normalised Gaussian of `size` taps
/// per side (`dimensions` 1 or 2) computed in float in any plain way lies within
/// `relative * exact + absolute` of the exact weight; `relative` per weight. The parts:
///  - the exponent a = (x^2 [+ y^2]) / (2 sigma^2) within gamma(5) (a few roundings in any
///    order), so exp(-a) within a gamma(5) + 2u (exp to an ulp) + u (one more product,
///    such as a factor 1 / (2 pi sigma^2) that the normalisation cancels);
///  - the normalising sum of n terms: gamma(n), plus the terms' own errors weighted by the
///    weights (`reference`, the kernel's golden values, serve as those weights);
///  - the division by the sum, or a product with its reciprocal: 2u;
///  - in 2D also the outer product of two 1D weights (their bounds and u), whichever bound
///    is larger;
///  - absolute: 4 times the smallest subnormal, for weights near float's underflow.
struct KernelBounds {
    std::vector<double> relative;
    double absolute = 0.0;
};
KernelBounds kernel_bounds(int size, float sigma, int dimensions, const std::vector<float>& reference);
/// How far a weight under test may lie from a golden weight `reference` when both lie
/// within `relative * exact + absolute` of the exact one.
double weight_tolerance(double reference, double relative, double absolute);
/// The sum of a kernel of n weights computed as above is 1 within gamma(n + 1): the sum of
/// n terms divided by the float sum of the same terms, each quotient rounded once (twice
/// with a reciprocal). A 2D kernel made as an outer product has (1 +- gamma(size + 1))^2
/// (1 +- u), hence n = max(size^2, 2 size + 2). Adds the double rounding of the test's own
/// sum of n floats.
double kernel_sum_bound(int size, int dimensions);

/// Filters (tasks 1b and 1c). One output channel of a 2D filter is a dot product of n =
/// size^2 products: within gamma(n) W P of the exact value, W the sum of |weights|, P the
/// largest |pixel|. The separable filter runs two passes of k taps: within
/// (2 gamma(k) + gamma(k)^2) W^2 P.
double filter_2d_bound(int taps, double weight_l1, double max_pixel);
double filter_separable_bound(int taps, double weight_l1, double max_pixel);

/// Fourier (bonus). For one 1D transform of length n of a plain solution: each output is
/// 1/sqrt(n) sum of n products x_m w_m, where w_m is e^{i phase} rounded to float or kept in
/// double (error u, plus 8 pi n double_u from a phase up to 2 pi n computed in double), each
/// complex product within sqrt(2) gamma(2), the sum within gamma(n), all in the accumulation
/// type; then scaled and stored as float (2u). Summed over k with Cauchy-Schwarz, the
/// relative L2 error of a pass is at most sqrt(n) E + 2u, E the per-term bound; a 2D
/// transform of width N and height M is within (1 + pass(N)) (1 + pass(M)) - 1. A length of
/// 1 is exact (a copy). The result X' of a transform of x is then within that bound times
/// |x|_2 of the exact X, in L2 and so in every coefficient.
double dft_bound(int width, int height, DiscreteFourier2D::Accumulation accumulation);
/// The sharper bound for one coefficient of a 1D transform of length n (an 1 x n or n x 1
/// input): |X'_k - X_k| <= (E |x|_1 + 2u |X_k| sqrt(n)) / sqrt(n).
double dft_coefficient_bound_1d(int n, DiscreteFourier2D::Accumulation accumulation, double l1_norm, double magnitude);

// =========================================================================================
// Data files
// =========================================================================================
//
// tests/sheet/data/ holds golden values of the reference solution as text: lines starting
// with '#' are comments, every other line is one row of numbers separated by spaces (a
// kernel row, an image row of pixels r g b a, a row of complex numbers re im, a BVH node).
// Floats are written with %.9g, which gives back the same float.

/// The folder of the committed data (CGLIB_SHEET_DATA_DIR).
std::string data_dir();
/// The rows of numbers of `dir/name`, as floats. Throws std::runtime_error naming the file
/// if it is missing or holds something else.
std::vector<std::vector<float>> read_rows(const std::string& dir, const std::string& name);
/// All numbers of the file, row after row.
std::vector<float> read_values(const std::string& dir, const std::string& name);

// =========================================================================================
// Task 1: kernels and images
// =========================================================================================

/// A (size, sigma) pair whose kernels (1D and 2D) are stored.
struct KernelCase {
    int size;
    float sigma;
};
/// The stored pairs: the sheet's (3, 1), the edges (1, 1), (7, 0), (7, 1e-30), (5, 1e30),
/// and (9, 0.5), (5, 1), (9, 2), (17, 4); the filter tests use (5, 1) and (17, 4).
const std::vector<KernelCase>& kernel_cases();
/// "kernels/kernel_1d_5_1.txt" and the like.
std::string kernel_file(const KernelCase& c, int dimensions);
/// The stored reference kernel (row by row for 2D).
std::vector<float> stored_kernel(const std::string& dir, const KernelCase& c, int dimensions);

/// The test image of the filters: 7 x 5 pixels (both prime), every channel a different
/// multiple of 1/64 in [0, 1), no symmetry (a mirrored or transposed index shows).
Image test_image();

/// A kernel of the filter tests: a name for messages and files, and its weights (1D, or 2D
/// row by row, `size` per side).
struct FilterKernel {
    std::string name;
    int size;
    std::vector<float> weights;
};
/// The 2D kernels of task 1b: "asymmetric3" (nine different weights), "asymmetric9" (wider
/// than the image), "gauss5" and "gauss17" (the stored kernels (5, 1) and (17, 4), the
/// latter wider than the image on both sides, so REPEAT wraps more than once).
std::vector<FilterKernel> filter_kernels_2d(const std::string& dir);
/// The 1D kernels of task 1c, named alike.
std::vector<FilterKernel> filter_kernels_1d(const std::string& dir);

const Image::WrapMode all_wrap_modes[] = { Image::ZERO, Image::CLAMP, Image::REPEAT };
const char* wrap_name(Image::WrapMode mode);
/// "filter/filter_gauss5_CLAMP.txt", "filter/separable_gauss5_CLAMP.txt".
std::string filter_file(const std::string& function, const FilterKernel& kernel, Image::WrapMode mode);
/// A stored filter output as an image.
Image stored_image(const std::string& dir, const std::string& name, int width, int height);

/// Whether `actual` is a `width x height` image whose every channel c of pixel (x, y) lies
/// within `tolerance(x, y, c)` of `expected(x, y, c)`; else names the worst pixel, channel,
/// both values and the tolerance. `what` starts the message ("gauss5, CLAMP").
using PixelValue = std::function<double(int x, int y, int channel)>;
::testing::AssertionResult image_matches(const std::string& what, const Image& actual, int width, int height,
    const PixelValue& expected, const PixelValue& tolerance);
::testing::AssertionResult image_matches(
    const std::string& what, const Image& actual, const Image& expected, double tolerance);

/// sum |w| and max |pixel| over all channels, for the bounds.
double l1_norm(const std::vector<float>& weights);
double max_abs(const Image& image);

// =========================================================================================
// Bonus: Fourier
// =========================================================================================

/// The sizes (width x height) whose forward and inverse transforms are stored: 1 x 5, 5 x 1,
/// 3 x 2, 7 x 4.
struct DftSize {
    int width;
    int height;
};
const std::vector<DftSize>& dft_sizes();
/// The input of those transforms: multiples of 1/8 and 1/16, different in every entry.
ComplexImage dft_input(int width, int height);
/// "dft/forward_7x4.txt", "dft/inverse_7x4.txt".
std::string dft_file(const DftSize& size, DiscreteFourier2D::Direction direction);
ComplexImage stored_complex(const std::string& dir, const std::string& name, int width, int height);
/// sqrt(sum |z|^2) in double.
double l2_norm(const ComplexImage& image);
/// Whether `actual` is a `width x height` grid whose every coefficient lies within
/// `tolerance` of `expected(x, y)`; else names the worst coefficient, both values and the
/// tolerance.
::testing::AssertionResult complex_matches(const std::string& what, const ComplexImage& actual, int width, int height,
    const std::function<std::complex<double>(int x, int y)>& expected, double tolerance);

// =========================================================================================
// Task 2: meshes, stored trees, invariants, brute force
// =========================================================================================

/// A mesh with a name for messages and files.
struct NamedMesh {
    std::string name;
    std::shared_ptr<const TriangleSoup> soup;
};
/// The meshes of the build tests: empty, 1, 8 and 9 triangles, random 20000, sphere 64x128,
/// grid 64x64, 10,000 triangles with one box centre, 5000 zero-area ones, 3000 random ones
/// scaled by 1e30 and 1e-30 and moved by 1e6, 3000 with NaN and infinite vertices, 50 near
/// FLT_MAX with subnormal coordinates, and the stored meshes below.
const std::vector<NamedMesh>& build_meshes();
/// The stored meshes, made from integer arithmetic only (every vertex a multiple of a power
/// of two, from the raw numbers of std::mt19937, which the standard fixes), so that every
/// compiler and library makes the same vertices as the stored trees were built over:
/// "random800" (overlapping boxes of sizes 1/512 to 1/8), "box" (a closed box surface of
/// 12 x 8 x 6 unit quads), "grid16" (a flat 16 x 16 grid), "layers" (four parallel 8 x 8
/// grids), "same_centre300" (different triangles, all with one box centre).
const std::vector<NamedMesh>& data_meshes();
/// "bvh/random800_nodes.txt" (one node a line: min xyz, max xyz, left, right,
/// triangle_idx, num_triangles) and "bvh/random800_indices.txt" (one index a line).
std::string tree_nodes_file(const std::string& mesh);
std::string tree_indices_file(const std::string& mesh);

/// The arrays of a built tree.
struct StoredTree {
    std::vector<BVH::Node> nodes;
    std::vector<int> triangle_indices;
};
StoredTree read_tree(const std::string& dir, const std::string& mesh);
/// A builder that copies the tree in (the BVH constructor checks it).
BVH::Builder copy_tree(StoredTree tree);
/// The BVH of a stored mesh with its stored reference tree. Throws std::runtime_error if a
/// node's box is not the padded box of its triangles (the data does not belong to the mesh).
std::shared_ptr<const BVH> stored_bvh(
    const NamedMesh& mesh, cglib::TriangleIntersector intersector = cglib::TriangleIntersector::Watertight);

/// A BVH over `soup` built by `builder`, or the message of what the build threw (for
/// instance "task 2a: BVH::build_bvh is not implemented yet").
struct BuildResult {
    std::shared_ptr<const BVH> bvh;
    std::string error;
};
BuildResult try_build(std::shared_ptr<const TriangleSoup> soup, const BVH::Builder& builder);

// The invariants of task 2a, each a check that names the node and the values that break
// it. `leaf_limit` is the most triangles a leaf may hold.
::testing::AssertionResult split_where_due(const BVH& bvh, int leaf_limit);
::testing::AssertionResult boxes_are_smallest_padded(const BVH& bvh);
::testing::AssertionResult inner_nodes_hold_their_childrens_triangles(const BVH& bvh);
::testing::AssertionResult root_holds_all_triangles(const BVH& bvh);
::testing::AssertionResult children_both_valid_or_both_minus_one(const BVH& bvh);
::testing::AssertionResult ranges_are_contiguous_and_leaves_tile_the_indices(const BVH& bvh);
::testing::AssertionResult leaves_hold_at_most(const BVH& bvh, int leaf_limit);
::testing::AssertionResult leaves_hold_at_least_one(const BVH& bvh);
::testing::AssertionResult indices_are_a_permutation(const BVH& bvh);
/// The median split's own rules: the children of a node at depth d are ordered along axis
/// d % 3 (no centre of the left child after one of the right child), and the left child
/// holds num_triangles / 2 of them.
::testing::AssertionResult split_along_xyz_by_depth(const BVH& bvh);
::testing::AssertionResult left_child_holds_half(const BVH& bvh);
/// All of the above (the median rules only if `median`).
::testing::AssertionResult all_invariants(const BVH& bvh, int leaf_limit, bool median);

/// The depth of every node (root 0), -1 for nodes the root does not reach.
std::vector<int> node_depths(const BVH& bvh);
/// The box-centre coordinate the median split orders by, from the vertices; +inf for a
/// triangle with a non-finite vertex (as `BVH::triangle_center`).
float centre_along(const TriangleSoup& soup, int triangle, int axis);

/// The nearest hit over all triangles of `soup`, the framework's reference (rt/brute_force.h).
using cglib::brute_force;
/// Where a ray passes through an edge or vertex that two triangles share, both are hit at
/// the same point in exact arithmetic, but each test rounds its own t, and the Moller-Trumbore
/// test (not watertight) may even report a hit just outside a triangle, beyond the padded box
/// that the BVH culls with; the other triangle is then the right answer. Neither test's
/// rounding of t has a useful a-priori bound at such grazing edges (its condition grows
/// without limit), so a tie is a hit no farther than 2^-18 t (64 float ulps) behind the
/// nearest, as the framework's traversal tests have always allowed.
constexpr float tie_margin = 0x1p-18f;
/// Whether a traversal's answer (`hit`, `isect`) equals the brute force's (`expected_hit`,
/// `expected`): the same hit or miss, and the same triangle with the same t, u, v, or
/// another triangle that its own test hits at the reported t, a tie (see tie_margin).
::testing::AssertionResult same_hit(const TriangleSoup& soup, cglib::TriangleIntersector intersector, const Ray& ray,
    bool expected_hit, const Intersection& expected, bool hit, const Intersection& isect);
/// "grazing ray 17 origin (..) direction (..) t in [.., ..]" for failure messages.
std::string describe(const cglib_test::TestRay& ray, int index);

/// Counts what `BVH::intersect_leaf` tests on the calling thread while it lives, through the
/// framework's traversal recorder (cglib/rt/bvh_trace.h), which also traces the sheet's
/// recursion for the ray inspector. Call `finish_ray()` after each ray.
class LeafCounting
{
public:
    explicit LeafCounting(const BVH& bvh);
    LeafCounting(const LeafCounting&) = delete;
    LeafCounting& operator=(const LeafCounting&) = delete;
    void finish_ray() { m_recorder.finish_ray(); }
    /// The leaves whose triangles were tested, each once, over the finished rays.
    long long leaves() const;
    /// The triangle tests of the finished rays.
    long long triangles() const { return static_cast<long long>(m_recorder.counts().total_triangle_tests); }

private:
    cglib::TraversalRecorder m_recorder;
    cglib::RecorderScope m_scope;
};

} // namespace sheet
