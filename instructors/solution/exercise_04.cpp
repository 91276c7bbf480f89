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
// declarations in the framework's headers. Each task's comment says what must hold (the
// tests check exactly that), which of the framework's functions help, what each test is
// worth and how to test it.
// Build in build/ with `cmake .. && make`, then run the tests with `ctest` in build/.
// BEGIN SOLUTION
//
// Instructors: this is the reference solution, the model answer students read after the
// deadline: plain loops that follow the sheet's formulas. tools/make_skeleton makes the
// students' file from it: it drops what stands between the BEGIN SOLUTION and END SOLUTION
// lines and keeps the text after "SKELETON:" in their place.
// END SOLUTION
#include <cglib/core/discrete_fourier_2d.h>
#include <cglib/core/image.h>
#include <cglib/core/kernel_arguments.h>
#include <cglib/core/not_implemented.h>
#include <cglib/rt/bvh.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

// =========================================================================================
// Task 1: Gaussian filter
// =========================================================================================

// Task 1a: the normalised 1D Gaussian of `kernel_size` taps, centred on tap kernel_size / 2:
// weight i is proportional to exp(-x^2 / (2 sigma^2)) with x = i - kernel_size / 2.
//  - The weights sum to 1 and are symmetric; for size 3 and sigma 1 they read
//    0.274 0.452 0.274. They decrease away from the centre.
//  - sigma = 0 is allowed: it is the limit of ever narrower Gaussians, the unit impulse
//    (1 at the centre, 0 elsewhere). Tiny sigma (1e-30, down to the smallest float) must
//    give exactly the impulse too, and huge sigma (1e30, up to the largest float) exactly
//    equal weights, never NaN: mind that sigma^2 underflows in float.
//  - Float arithmetic is accurate enough: the tests compare with the reference solution's
//    weights (tests/sheet/data/) and with these rules within bounds of float rounding.
//  - The arguments are checked for you (odd size > 0, finite sigma >= 0).
// Points of task 1a (4 in all), by test of ctest -L task1a (Task1a.*):
//   OneDimensionalMatchesTheSheet 0.25, TwoDimensionalMatchesTheSheet 0.25,
//   OneDimensionalMatchesTheReferenceWeights 0.5,
//   TwoDimensionalMatchesTheReferenceWeights 0.5,
//   OneDimensionalSumsToOneForEverySizeAndSigma 0.25,
//   TwoDimensionalSumsToOneForEverySizeAndSigma 0.25, IsSymmetricAboutTheCentre 0.25,
//   TwoDimensionalIsTheOuterProductOfOneDimensional 0.25, SigmaZeroIsTheUnitImpulse 0.25,
//   TinySigmaIsAnExactImpulse 0.25, HugeSigmaGivesEqualWeights 0.25,
//   WeightsDecreaseAwayFromTheCentre 0.25; further checks when grading (the formula for
//   more sizes and sigmas): 0.5.
// Test: ctest -L task1a
std::vector<float> Image::create_gaussian_kernel_1d(int kernel_size, float sigma)
{
    cglib::check_gaussian_kernel_arguments(kernel_size, sigma);
    // BEGIN SOLUTION
    // SKELETON: throw cglib::NotImplemented("1a", "Image::create_gaussian_kernel_1d");
    const int radius = kernel_size / 2;
    std::vector<float> kernel(static_cast<size_t>(kernel_size), 0.0f);
    if (sigma == 0.0f) {
        kernel[static_cast<size_t>(radius)] = 1.0f;
        return kernel;
    }
    // In double: sigma^2 of 1e-30 is 0 in float, and exp(-x^2 / 0) at the centre is NaN.
    // The factor 1 / (sqrt(2 pi) sigma) cancels in the normalisation.
    const double s = sigma;
    std::vector<double> weights(static_cast<size_t>(kernel_size));
    double sum = 0.0;
    for (int i = 0; i < kernel_size; ++i) {
        const double x = i - radius;
        weights[static_cast<size_t>(i)] = std::exp(-(x * x) / (2.0 * s * s));
        sum += weights[static_cast<size_t>(i)];
    }
    for (int i = 0; i < kernel_size; ++i)
        kernel[static_cast<size_t>(i)] = static_cast<float>(weights[static_cast<size_t>(i)] / sum);
    return kernel;
    // END SOLUTION
}

// Task 1a: the normalised 2D Gaussian, kernel_size x kernel_size weights row by row:
// weight (i, j) is proportional to exp(-(x^2 + y^2) / (2 sigma^2)), x = i - r, y = j - r,
// r = kernel_size / 2. The same rules as in 1D hold, and the weights are symmetric in x, in
// y and under swapping x and y; for size 3 and sigma 1 it reads
//   0.075 0.124 0.075
//   0.124 0.204 0.124
//   0.075 0.124 0.075
// Because exp(-(x^2 + y^2) / (2 sigma^2)) = exp(-x^2 / (2 sigma^2)) exp(-y^2 / (2 sigma^2)),
// the 2D kernel is also the outer product of the 1D kernel with itself.
// Test: ctest -L task1a
std::vector<float> Image::create_gaussian_kernel_2d(int kernel_size, float sigma)
{
    cglib::check_gaussian_kernel_arguments(kernel_size, sigma);
    // BEGIN SOLUTION
    // SKELETON: throw cglib::NotImplemented("1a", "Image::create_gaussian_kernel_2d");
    const int r = kernel_size / 2;
    std::vector<float> kernel(kernel_size * kernel_size, 0.0f);
    if (sigma == 0.0f) {
        kernel[r * kernel_size + r] = 1.0f;
        return kernel;
    }
    // The sheet's formula in double, as in 1D, each weight rounded to float once: the outer
    // product of the rounded 1D weights rounds twice, and sums to 1 - 1.7e-7 for sigma 1e30.
    const double s = sigma;
    std::vector<double> weights(kernel_size * kernel_size);
    double sum = 0.0;
    for (int j = 0; j < kernel_size; ++j)
        for (int i = 0; i < kernel_size; ++i) {
            const double x = i - r, y = j - r;
            weights[j * kernel_size + i] = std::exp(-(x * x + y * y) / (2.0 * s * s));
            sum += weights[j * kernel_size + i];
        }
    for (size_t i = 0; i < weights.size(); ++i)
        kernel[i] = static_cast<float>(weights[i] / sum);
    return kernel;
    // END SOLUTION
}

// Task 1b: the image filtered with the 2D kernel:
//   out(x, y) = sum over i, j of kernel[j * kernel_size + i] * in(x + i - r, y + j - r)
// with r = kernel_size / 2, and `in` read through getPixel(x, y, wrap_mode), which answers
// for pixels outside the image as the wrap mode says (ZERO, CLAMP, REPEAT).
//  - The result has the image's size; an empty image gives an empty result.
//  - A constant image stays constant under CLAMP and REPEAT; under ZERO a pixel near the
//    border keeps exactly the kernel weight that falls inside the image.
//  - Kernels wider than the image must work (REPEAT wraps around several times), and under
//    REPEAT a cyclically shifted image gives the shifted result.
//  - An image that is 1 in a single pixel gives the kernel mirrored about that pixel (the
//    formula reads in(x + i - r, ..)); a kernel that is 1 at its centre and 0 elsewhere
//    returns the image unchanged. All four channels (r, g, b, a) are filtered alike.
// Helpers: getPixel, pixel(x, y) (or setPixel) of the result, width(), height().
// Points of task 1b (2 in all), by test of ctest -L task1b (Task1b.*):
//   MatchesTheReferenceOutputs 0.5, ImpulseGivesTheMirroredKernel 0.25,
//   ConstantImageStaysConstantUnderClampAndRepeat 0.125,
//   ZeroKeepsTheKernelWeightInsideTheImage 0.25,
//   OnePixelWideOrHighImagesFollowTheSameRules 0.125, ImpulseKernelReturnsTheImage 0.125,
//   RepeatCommutesWithCyclicShifts 0.125, EmptyImageGivesEmptyResult 0.125; further checks
//   when grading (a filter in double on larger images, an asymmetric kernel): 0.375.
// Test: ctest -L task1b
Image Image::filter(const std::vector<float>& kernel, int kernel_size, WrapMode wrap_mode) const
{
    cglib::check_kernel_2d(kernel, kernel_size); // kernel_size^2 weights, odd size
    // BEGIN SOLUTION
    // SKELETON: (void)wrap_mode;
    // SKELETON: throw cglib::NotImplemented("1b", "Image::filter");
    const int r = kernel_size / 2;
    Image result(width(), height());
    for (int y = 0; y < height(); ++y)
        for (int x = 0; x < width(); ++x) {
            glm::vec4 sum(0.0f);
            for (int j = 0; j < kernel_size; ++j)
                for (int i = 0; i < kernel_size; ++i)
                    sum += kernel[static_cast<size_t>(j * kernel_size + i)] * getPixel(x + i - r, y + j - r, wrap_mode);
            result.pixel(x, y) = sum;
        }
    return result;
    // END SOLUTION
}

// Task 1c: the image filtered with the 1D kernel, first along every row, then along every
// column of that result (both passes read through getPixel with the wrap mode). For the
// Gaussian this equals `filter` with the 2D kernel up to float rounding, at 2k instead of
// k^2 multiplications per pixel for a kernel of k taps. The same rules as for 1b hold; an
// image that is 1 in a single pixel gives the outer product of the kernel with itself,
// mirrored about that pixel.
// Points of task 1c (2 in all), by test of ctest -L task1c (Task1c.*):
//   MatchesTheReferenceOutputs 0.5, ImpulseGivesTheOuterProductOfTheMirroredKernel 0.25,
//   ConstantImageStaysConstantUnderClampAndRepeat 0.125,
//   ZeroKeepsTheKernelWeightInsideTheImage 0.25,
//   OnePixelWideOrHighImagesFollowTheSameRules 0.125, ImpulseKernelReturnsTheImage 0.125,
//   RepeatCommutesWithCyclicShifts 0.125, EmptyImageGivesEmptyResult 0.125; further checks
//   when grading (a filter in double on larger images, an asymmetric kernel): 0.375.
// Test: ctest -L task1c
Image Image::filter_separable(const std::vector<float>& kernel, WrapMode wrap_mode) const
{
    cglib::check_kernel_1d(kernel); // an odd number of weights
    // BEGIN SOLUTION
    // SKELETON: (void)wrap_mode;
    // SKELETON: throw cglib::NotImplemented("1c", "Image::filter_separable");
    const int taps = static_cast<int>(kernel.size());
    const int r = taps / 2;
    Image horizontal(width(), height());
    for (int y = 0; y < height(); ++y)
        for (int x = 0; x < width(); ++x) {
            glm::vec4 sum(0.0f);
            for (int i = 0; i < taps; ++i)
                sum += kernel[static_cast<size_t>(i)] * getPixel(x + i - r, y, wrap_mode);
            horizontal.pixel(x, y) = sum;
        }
    Image result(width(), height());
    for (int y = 0; y < height(); ++y)
        for (int x = 0; x < width(); ++x) {
            glm::vec4 sum(0.0f);
            for (int j = 0; j < taps; ++j)
                sum += kernel[static_cast<size_t>(j)] * horizontal.getPixel(x, y + j - r, wrap_mode);
            result.pixel(x, y) = sum;
        }
    return result;
    // END SOLUTION
}

// =========================================================================================
// Task 2: Bounding volume hierarchy (BVH) with object median split
// =========================================================================================
//
// The tree lives in two arrays (cglib/include/cglib/rt/bvh.h): `nodes`, where nodes[0] is
// the root, and `triangle_indices`, a permutation of the soup's triangle numbers. A node
// owns the num_triangles entries of triangle_indices starting at triangle_idx (figure 3 of
// the sheet). When build_bvh(0, 0) is called, nodes holds only the root, with all
// triangles, and triangle_indices is 0, 1, 2, ...

// Task 2a: builds the subtree of nodes[node_idx]. These must hold when it returns:
//  - the node's box is the smallest box holding all its triangles, padded by an epsilon
//    on every axis (AABB::extend pads; use triangle_aabb(t) for triangle t's box);
//  - a node holding more than MAX_TRIANGLES_IN_LEAF triangles is split once by
//    reorder_triangles_median: its two new children get the first and the second part of
//    its index range, so an inner node holds exactly its children's triangles; both `left`
//    and `right` are valid indices into `nodes`. A leaf keeps -1 in both;
//  - the split axis is X, Y, Z, X, ... by depth, X at the root (depth 0);
//  - every leaf holds 1 to MAX_TRIANGLES_IN_LEAF triangles;
//  - it terminates for every input, and builds the Sponza-sized hall in well under the
//    sheet's 2 minutes (std::nth_element or std::sort, not a quadratic sort).
// Mind the sheet's hint: nodes.push_back may move all nodes in memory, so every reference
// or pointer to an element of `nodes` is invalid after it. Keep indices, not references.
// Points of task 2a (6 in all), by test of ctest -L task2a (Task2a.*):
//   NodeBoxIsTheSmallestPaddedBoxOfItsTriangles 0.375,
//   InnerNodeHoldsExactlyItsChildrensTriangles 0.375, RootHoldsAllTriangles 0.375,
//   ChildrenAreBothValidOrBothMinusOne 0.375,
//   TriangleRangesAreContiguousAndLeavesTileTheIndices 0.375,
//   LeafHoldsAtMostMaxTriangles 0.375, LeafHoldsAtLeastOneTriangle 0.375,
//   SplitsAlongXYZByDepth 0.375, LeftChildGetsHalfTheTriangles 0.375,
//   TriangleIndicesArePermutation 0.375, EightTrianglesMakeOneLeafAndNineMakeTwo 0.25,
//   NonFiniteTrianglesGoLast 0.25, ReorderOrdersItsRangeAlongTheAxis 0.5; further checks
//   when grading (the Sponza-sized scene built within the sheet's 2 minutes, else no
//   points for 2a; its tree; a build of 200,000 triangles): 1.25.
// Test: ctest -L task2a
void BVH::build_bvh(int node_idx, int depth)
{
    // BEGIN SOLUTION
    // SKELETON: (void)node_idx;
    // SKELETON: (void)depth;
    // SKELETON: throw cglib::NotImplemented("2a", "BVH::build_bvh");
    // Copies, not references: push_back below may move the nodes in memory.
    const int first = nodes[static_cast<size_t>(node_idx)].triangle_idx;
    const int count = nodes[static_cast<size_t>(node_idx)].num_triangles;

    AABB box;
    for (int i = first; i < first + count; ++i)
        box.extend(triangle_aabb(triangle_indices[static_cast<size_t>(i)]));
    nodes[static_cast<size_t>(node_idx)].aabb = box;
    if (count <= MAX_TRIANGLES_IN_LEAF)
        return;

    const int left_count = reorder_triangles_median(first, count, depth % 3);
    Node left, right;
    left.triangle_idx = first;
    left.num_triangles = left_count;
    right.triangle_idx = first + left_count;
    right.num_triangles = count - left_count;
    const int left_idx = static_cast<int>(nodes.size());
    nodes.push_back(left);
    nodes.push_back(right);
    nodes[static_cast<size_t>(node_idx)].left = left_idx;
    nodes[static_cast<size_t>(node_idx)].right = left_idx + 1;

    build_bvh(left_idx, depth + 1);
    build_bvh(left_idx + 1, depth + 1);
    // END SOLUTION
}

// Task 2a: partitions triangle_indices[first_triangle_idx, first_triangle_idx +
// num_triangles) so that no triangle of the first part has its box centre after a centre
// of the second part along `split_axis` (0 X, 1 Y, 2 Z), and returns the size of the first
// part, num_triangles / 2 (the parts differ by at most one). The order is that of the
// centres of the triangles' boxes (triangle_center(t)[split_axis]); within a part it does
// not matter. A triangle with a NaN or infinite vertex has the centre +inf, so it goes
// last. The entries outside the range stay as they are. std::nth_element does this in
// linear time; a full std::sort works too.
// Test: ctest -L task2a
int BVH::reorder_triangles_median(int first_triangle_idx, int num_triangles, int split_axis)
{
    // BEGIN SOLUTION
    // SKELETON: (void)first_triangle_idx;
    // SKELETON: (void)num_triangles;
    // SKELETON: (void)split_axis;
    // SKELETON: throw cglib::NotImplemented("2a", "BVH::reorder_triangles_median");
    const auto begin = triangle_indices.begin() + first_triangle_idx;
    const int half = num_triangles / 2;
    std::nth_element(begin, begin + half, begin + num_triangles,
        [&](int a, int b) { return triangle_center(a)[split_axis] < triangle_center(b)[split_axis]; });
    return half;
    // END SOLUTION
}

// Task 2b: looks in the subtree of nodes[node_idx] for the nearest hit that is nearer than
// isect->t, within [ray.tmin, ray.tmax]; on success stores it in *isect and returns true,
// otherwise returns false and leaves *isect as it is. From an inner node or a leaf other
// than the root it searches only that node's triangles.
// Leaves are given (intersect_leaf). At an inner node, test the ray against both children's
// boxes (node.aabb.intersect(ray, t_min, t_max, &t_entry) gives the distance t_entry at
// which the ray enters a box). These must hold:
//  - the nearest hit is found (the tests compare with testing every triangle);
//  - if the ray meets both boxes, descend into the nearer child first (the smaller entry
//    distance), as the sheet demands, and into the other only if its box begins before the
//    nearest hit found so far: children may overlap, so a hit in the nearer child does not
//    rule out a nearer hit in the other. The tests count the leaves tested
//    (intersect_leaf) to check this.
// Points of task 2b (6 in all), by test of ctest -L task2b (Task2b.*):
//   FindsTheNearestHitOfEveryRay 1.5, FindsOnlyHitsWithinTheRayInterval 0.5,
//   FindsOnlyHitsNearerThanTheGivenOne 0.5, SearchesOnlyTheSubtreeOfTheGivenNode 0.5,
//   DescendsIntoTheNearerChildFirst 0.375, SkipsTheFartherChildBehindTheHit 0.375,
//   SearchesTheFartherChildWhenItsBoxBeginsBeforeTheHit 0.5; further checks when grading
//   (the nearer child first over many rays, trees of another builder, the Sponza-sized
//   scene): 1.75.
// Test: ctest -L task2b
bool BVH::intersect_recursive(const Ray& ray, Intersection* isect, int node_idx) const
{
    const Node& node = nodes[static_cast<size_t>(node_idx)];
    if (node.left == -1) // leaf: given by the framework
        return intersect_leaf(node, ray, isect);

    // BEGIN SOLUTION
    // SKELETON: throw cglib::NotImplemented("2b", "BVH::intersect_recursive");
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

// The centred, unitary 1D transform of `x` (length n), forward (1) or inverse (2):
//   forward:  X_k = 1/sqrt(n) sum_m x_m e^{-2 pi i m (k/n - 1/2)} = 1/sqrt(n) sum_m x_m (-1)^m w^{-mk}
//   inverse:  x_k = 1/sqrt(n) sum_m X_m e^{+2 pi i k (m/n - 1/2)} = 1/sqrt(n) (-1)^k sum_m X_m w^{mk}
// with w = e^{2 pi i / n}, because e^{+-i pi m} = (-1)^m. The powers w^j, j in [0, n), come
// from a table computed in double, and the exponent m k is counted modulo n in integers, so
// no phase error grows with m, k or n. The sums are kept in `Real`.
template <typename Real>
std::vector<std::complex<Real>> centred_dft_1d(
    const std::vector<std::complex<Real>>& x, DiscreteFourier2D::Direction direction)
{
    const int n = static_cast<int>(x.size());
    const double pi = 3.14159265358979323846;
    const double sign = direction == DiscreteFourier2D::FORWARD ? -1.0 : 1.0;
    std::vector<std::complex<Real>> w(static_cast<size_t>(n));
    for (int j = 0; j < n; ++j)
        w[static_cast<size_t>(j)] = std::complex<Real>(std::polar(1.0, sign * 2.0 * pi * j / n));
    const Real scale = static_cast<Real>(1.0 / std::sqrt(static_cast<double>(n)));

    std::vector<std::complex<Real>> result(static_cast<size_t>(n));
    for (int k = 0; k < n; ++k) {
        Real re = 0, im = 0;
        int j = 0; // m * k modulo n
        for (int m = 0; m < n; ++m) {
            // The forward sign (-1)^m goes with each term, the inverse (-1)^k after the sum.
            std::complex<Real> term = x[static_cast<size_t>(m)];
            if (direction == DiscreteFourier2D::FORWARD && m % 2 == 1)
                term = -term;
            const std::complex<Real> wj = w[static_cast<size_t>(j)];
            // term * wj, written out: std::complex's operator* checks for NaN on every call.
            re += term.real() * wj.real() - term.imag() * wj.imag();
            im += term.real() * wj.imag() + term.imag() * wj.real();
            j += k;
            if (j >= n)
                j -= n;
        }
        const Real sign_k = direction == DiscreteFourier2D::INVERSE && k % 2 == 1 ? Real(-1) : Real(1);
        result[static_cast<size_t>(k)] = std::complex<Real>(sign_k * re * scale, sign_k * im * scale);
    }
    return result;
}

template <typename Real> ComplexImage separable_dft(const ComplexImage& input, DiscreteFourier2D::Direction direction)
{
    const int width = input.width, height = input.height;
    std::vector<std::complex<Real>> data(input.values.begin(), input.values.end());

    // Along every row (length width) ...
    std::vector<std::complex<Real>> line(static_cast<size_t>(width));
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x)
            line[static_cast<size_t>(x)] = data[static_cast<size_t>(y) * width + x];
        line = centred_dft_1d(line, direction);
        for (int x = 0; x < width; ++x)
            data[static_cast<size_t>(y) * width + x] = line[static_cast<size_t>(x)];
    }
    // ... then along every column (length height) of that result.
    line.resize(static_cast<size_t>(height));
    for (int x = 0; x < width; ++x) {
        for (int y = 0; y < height; ++y)
            line[static_cast<size_t>(y)] = data[static_cast<size_t>(y) * width + x];
        line = centred_dft_1d(line, direction);
        for (int y = 0; y < height; ++y)
            data[static_cast<size_t>(y) * width + x] = line[static_cast<size_t>(y)];
    }

    ComplexImage output(width, height);
    for (size_t i = 0; i < output.values.size(); ++i)
        output.values[i] = std::complex<float>(data[i]);
    return output;
}

} // namespace
// END SOLUTION

// Task 3: the sheet's centred, unitary DFT of an image of M rows (height) and N columns
// (width): equation (1) for FORWARD, equation (2) for INVERSE (what the reconstruction of
// assets/mystery.pfm needs). Use the sheet's tip: the 2D sum is separable, a 1D transform
// along every row followed by a 1D transform along every column of that result, which
// costs O(MN (M + N)) instead of O(M^2 N^2). These must hold:
//  - any M and N work (not only powers of two or squares), also 1 x N and N x 1; an empty
//    input gives an empty result;
//  - transform(transform(x, FORWARD), INVERSE) == x, and sum |X|^2 == sum |x|^2 (Parseval);
//  - `accumulation` says in which type the sums are kept: FLOAT or DOUBLE;
//  - the result is accurate to float rounding also for long rows and columns (8191
//    samples, where the phase m k reaches 6.7e7): compute the phases in double (std::polar
//    with doubles), or count m k modulo the length, not as a float angle.
// The tests compare with the reference solution's transforms (tests/sheet/data/) and with
// these rules within bounds of float rounding.
// Helpers: ComplexImage::at(x, y) or values[y * width + x], std::complex, std::polar.
// Points of the bonus task 3 (8 in all), by test of ctest -L bonus (Bonus.*):
//   MatchesTheReferenceTransforms 1.25, ForwardThenInverseIsIdentity 0.625,
//   InverseThenForwardIsIdentity 0.625, KeepsTheEnergy 0.5, IsLinear 0.5,
//   DeltaHasFlatAmplitudeAndLinearPhase 0.5, OneRowOrColumnSignalsFollowTheSameRules 0.5,
//   ConstantLandsAtTheCentre 0.25,
//   CentreCoefficientInvertsToAConstant 0.25, CosineLandsOnTwoMirroredPeaks 0.25,
//   DefaultDirectionIsTheInverse 0.125, EmptyInputGivesEmptyOutput 0.125; further checks
//   when grading (the sheet's sums in double, long signals, the mystery image, large
//   sizes): 2.5.
// Test: ctest -L bonus
ComplexImage DiscreteFourier2D::transform(const ComplexImage& input, Direction direction, Accumulation accumulation)
{
    input.check_size(); // values holds width * height numbers
    // BEGIN SOLUTION
    // SKELETON: (void)direction;
    // SKELETON: (void)accumulation;
    // SKELETON: throw cglib::NotImplemented("3", "DiscreteFourier2D::transform");
    if (input.empty())
        return ComplexImage(input.width, input.height);
    return accumulation == DOUBLE ? separable_dft<double>(input, direction) : separable_dft<float>(input, direction);
    // END SOLUTION
}
