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
    // TODO: your solution (see the comment above)
    throw cglib::NotImplemented("1a", "Image::create_gaussian_kernel_1d");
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
    // TODO: your solution (see the comment above)
    throw cglib::NotImplemented("1a", "Image::create_gaussian_kernel_2d");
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
    // TODO: your solution (see the comment above)
    (void)wrap_mode;
    throw cglib::NotImplemented("1b", "Image::filter");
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
    // TODO: your solution (see the comment above)
    (void)wrap_mode;
    throw cglib::NotImplemented("1c", "Image::filter_separable");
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
    // TODO: your solution (see the comment above)
    (void)node_idx;
    (void)depth;
    throw cglib::NotImplemented("2a", "BVH::build_bvh");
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
    // TODO: your solution (see the comment above)
    (void)first_triangle_idx;
    (void)num_triangles;
    (void)split_axis;
    throw cglib::NotImplemented("2a", "BVH::reorder_triangles_median");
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

    // TODO: your solution (see the comment above)
    throw cglib::NotImplemented("2b", "BVH::intersect_recursive");
}

// =========================================================================================
// Task 3 (bonus): Fourier transform
// =========================================================================================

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
    // TODO: your solution (see the comment above)
    (void)direction;
    (void)accumulation;
    throw cglib::NotImplemented("3", "DiscreteFourier2D::transform");
}
