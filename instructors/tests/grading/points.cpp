// The points table (see points.h). The split within a task follows what a check covers:
// the comparisons with the reference's values and the brute force carry the most, the
// edge cases and the checks that only repeat another's conclusion the least.
#include "points.h"

#include <stdexcept>

namespace grading {

const std::vector<Task>& tasks()
{
    static const std::vector<Task> all = {
        { "1a", 4.0, "task1a", "Task1a", "Grade1a" },
        { "1b", 2.0, "task1b", "Task1b", "Grade1b" },
        { "1c", 2.0, "task1c", "Task1c", "Grade1c" },
        { "2a", 6.0, "task2a", "Task2a", "Grade2a" },
        { "2b", 6.0, "task2b", "Task2b", "Grade2b" },
        { "bonus", 8.0, "bonus", "Bonus", "GradeBonus" },
    };
    return all;
}

const std::vector<Check>& checks()
{
    static const std::vector<Check> all = {
        // Task 1a (4 points): 3.5 for the sheet's tests, 0.5 for the formula checks.
        { "Task1a.OneDimensionalMatchesTheSheet", "1a", 0.25,
            "The 1D Gauß-Filterkernel of size 3 with sigma 1 has the sheet's weights 0.274 0.452 0.274 (to three "
            "decimals)." },
        { "Task1a.TwoDimensionalMatchesTheSheet", "1a", 0.25,
            "The 2D Gauß-Filterkernel of size 3 with sigma 1 has the sheet's 3x3 weights (0.075 0.124 0.075 / 0.124 "
            "0.204 0.124 / 0.075 0.124 0.075, to three decimals)." },
        { "Task1a.OneDimensionalMatchesTheReferenceWeights", "1a", 0.5,
            "The 1D Gauß-Filterkernel has the reference solution's weights for many sizes and sigmas, up to float "
            "rounding." },
        { "Task1a.TwoDimensionalMatchesTheReferenceWeights", "1a", 0.5,
            "The 2D Gauß-Filterkernel has the reference solution's weights for many sizes and sigmas, up to float "
            "rounding." },
        { "Task1a.OneDimensionalSumsToOneForEverySizeAndSigma", "1a", 0.25,
            "The 1D kernel is normalised: for every odd size up to 201 and sigma from 0.1 to 1e9 its weights are "
            "finite, not negative and sum to 1." },
        { "Task1a.TwoDimensionalSumsToOneForEverySizeAndSigma", "1a", 0.25,
            "The 2D kernel is normalised: for odd sizes up to 201 and sigma from 0.1 to 1e9 its weights are finite, "
            "not negative and sum to 1." },
        { "Task1a.IsSymmetricAboutTheCentre", "1a", 0.25,
            "Both kernels are exactly symmetric about their centre (the 2D kernel also in x, in y and under swapping x "
            "and y)." },
        { "Task1a.TwoDimensionalIsTheOuterProductOfOneDimensional", "1a", 0.25,
            "The 2D kernel is the outer product of the 1D kernel with itself (the Gauß-Filter is separierbar), up to "
            "float rounding." },
        { "Task1a.SigmaZeroIsTheUnitImpulse", "1a", 0.25,
            "With sigma = 0 both kernels are the unit impulse: 1 at the centre, 0 elsewhere." },
        { "Task1a.TinySigmaIsAnExactImpulse", "1a", 0.25,
            "With a tiny sigma (0.01 down to the smallest float) both kernels are exactly the unit impulse, never "
            "NaN." },
        { "Task1a.HugeSigmaGivesEqualWeights", "1a", 0.25,
            "With a huge sigma (1e12 up to the largest float) all weights of both kernels are exactly equal, never "
            "NaN." },
        { "Task1a.WeightsDecreaseAwayFromTheCentre", "1a", 0.25,
            "The weights of the 1D kernel never grow from the centre outwards." },
        { "Grade1a.FollowsTheGaussianShape", "1a", 0.25,
            "Each weight divided by the centre weight is exp(-x^2 / (2 sigma^2)): the shape of the Gauß-Glocke." },
        { "Grade1a.MatchesTheFormulaForManySizesAndSigmas", "1a", 0.25,
            "Every weight of the 1D and 2D kernels is the normalised Gaussian of the sheet's formula, for sizes 1 to "
            "49 and sigmas 0.3 to 100." },

        // Task 1b (2 points): 1.625 for the sheet's tests, 0.375 for the double reference.
        { "Task1b.MatchesTheReferenceOutputs", "1b", 0.5,
            "Image::filter gives the reference solution's result on a test image in every wrap mode (ZERO, CLAMP, "
            "REPEAT), with asymmetric and Gauß kernels, some wider than the image." },
        { "Task1b.ImpulseGivesTheMirroredKernel", "1b", 0.25,
            "Filtering an image that is 1 in a single pixel gives the Filterkernel mirrored about that pixel, in every "
            "wrap mode." },
        { "Task1b.ConstantImageStaysConstantUnderClampAndRepeat", "1b", 0.125,
            "A constant image stays constant (times the sum of the weights) under CLAMP and REPEAT." },
        { "Task1b.ZeroKeepsTheKernelWeightInsideTheImage", "1b", 0.25,
            "Under ZERO, filtering an image of ones gives in each pixel exactly the sum of the kernel weights that "
            "fall inside the image." },
        { "Task1b.OnePixelWideOrHighImagesFollowTheSameRules", "1b", 0.125,
            "Images of one pixel, one row or one column follow the same rules: a constant image stays constant "
            "under CLAMP and REPEAT, and ZERO keeps the weight inside the image." },
        { "Task1b.ImpulseKernelReturnsTheImage", "1b", 0.125,
            "A kernel that is 1 at its centre and 0 elsewhere returns the image unchanged, in every wrap mode." },
        { "Task1b.RepeatCommutesWithCyclicShifts", "1b", 0.125,
            "Under REPEAT, filtering a cyclically shifted image gives the shifted result, also with kernels wider than "
            "the image." },
        { "Task1b.EmptyImageGivesEmptyResult", "1b", 0.125,
            "Filtering an empty image gives an empty image, in every wrap mode." },
        { "Grade1b.MatchesTheDoubleReference", "1b", 0.25,
            "Image::filter matches a convolution computed in double on random images of many sizes, with Gauß kernels "
            "up to 49x49, in every wrap mode." },
        { "Grade1b.AsymmetricKernelIsAppliedAsDocumented", "1b", 0.125,
            "A 3x3 kernel of nine different weights is applied the way the task's formula says (weight (i, j) reads "
            "pixel (x + i - r, y + j - r)), not transposed or mirrored." },

        // Task 1c (2 points): as 1b.
        { "Task1c.MatchesTheReferenceOutputs", "1c", 0.5,
            "Image::filter_separable gives the reference solution's result on a test image in every wrap mode (ZERO, "
            "CLAMP, REPEAT), with asymmetric and Gauß kernels, some wider than the image." },
        { "Task1c.ImpulseGivesTheOuterProductOfTheMirroredKernel", "1c", 0.25,
            "Filtering an image that is 1 in a single pixel gives the outer product of the 1D kernel with itself, "
            "mirrored about that pixel." },
        { "Task1c.ConstantImageStaysConstantUnderClampAndRepeat", "1c", 0.125,
            "A constant image stays constant (times the square of the weights' sum) under CLAMP and REPEAT." },
        { "Task1c.ZeroKeepsTheKernelWeightInsideTheImage", "1c", 0.25,
            "Under ZERO, filtering an image of ones gives in each pixel the weight inside the image along x times that "
            "along y." },
        { "Task1c.OnePixelWideOrHighImagesFollowTheSameRules", "1c", 0.125,
            "Images of one pixel, one row or one column follow the same rules: a constant image stays constant "
            "under CLAMP and REPEAT, and ZERO keeps the weight inside the image." },
        { "Task1c.ImpulseKernelReturnsTheImage", "1c", 0.125,
            "A kernel that is 1 at its centre and 0 elsewhere returns the image unchanged, in every wrap mode." },
        { "Task1c.RepeatCommutesWithCyclicShifts", "1c", 0.125,
            "Under REPEAT, filtering a cyclically shifted image gives the shifted result, also with kernels wider than "
            "the image." },
        { "Task1c.EmptyImageGivesEmptyResult", "1c", 0.125,
            "Filtering an empty image gives an empty image, in every wrap mode." },
        { "Grade1c.MatchesTheDoubleReference", "1c", 0.25,
            "Image::filter_separable matches a 2D convolution in double with the outer product of the kernel, on "
            "random images of many sizes with Gauß kernels up to 49 taps." },
        { "Grade1c.AsymmetricKernelIsAppliedAsDocumented", "1c", 0.125,
            "A 5-tap kernel of different weights is applied the way the task says, first horizontally, then "
            "vertically, not mirrored." },

        // Task 2a (6 points): 4.75 for the sheet's list of rules, 1.25 for the hall in time
        // and the builds large enough to move the nodes many times.
        { "Task2a.NodeBoxIsTheSmallestPaddedBoxOfItsTriangles", "2a", 0.375,
            "The AABB of every node (Knoten) is the smallest box around all triangles of its subtree, enlarged by the "
            "epsilon of AABB::extend." },
        { "Task2a.InnerNodeHoldsExactlyItsChildrensTriangles", "2a", 0.375,
            "Every inner node (innerer Knoten) holds exactly the triangles of its two children: the left child's range "
            "starts where its parent's does, the right child's where the left one's ends." },
        { "Task2a.RootHoldsAllTriangles", "2a", 0.375, "The root (Wurzelknoten) holds all triangles, from index 0." },
        { "Task2a.ChildrenAreBothValidOrBothMinusOne", "2a", 0.375,
            "The child pointers left and right of every node are both valid indices into BVH::nodes or both -1 "
            "(Blattknoten), never mixed, and every node but the root has one parent." },
        { "Task2a.TriangleRangesAreContiguousAndLeavesTileTheIndices", "2a", 0.375,
            "Every node's triangles lie in one contiguous piece of BVH::triangle_indices from Node::triangle_idx, and "
            "each entry belongs to exactly one leaf." },
        { "Task2a.LeafHoldsAtMostMaxTriangles", "2a", 0.375,
            "No leaf (Blattknoten) holds more than BVH::MAX_TRIANGLES_IN_LEAF triangles." },
        { "Task2a.LeafHoldsAtLeastOneTriangle", "2a", 0.375, "No leaf (Blattknoten) holds fewer than one triangle." },
        { "Task2a.SplitsAlongXYZByDepth", "2a", 0.375,
            "The split runs along the main axes in the order X, Y, Z, X, ... by depth, the root along X: no triangle "
            "of a left child has its AABB centre behind one of the right child." },
        { "Task2a.LeftChildGetsHalfTheTriangles", "2a", 0.375,
            "Every split (Object Median Split) gives the left child num_triangles / 2 triangles and the right child "
            "the rest, so the parts differ by at most one." },
        { "Task2a.TriangleIndicesArePermutation", "2a", 0.375,
            "After the build, BVH::triangle_indices holds every triangle number exactly once: reordered, nothing lost "
            "or doubled." },
        { "Task2a.EightTrianglesMakeOneLeafAndNineMakeTwo", "2a", 0.25,
            "Eight triangles (MAX_TRIANGLES_IN_LEAF) stay a single leaf; nine are split into a root with two leaves." },
        { "Task2a.NonFiniteTrianglesGoLast", "2a", 0.25,
            "Triangles with a NaN vertex (their centre is +inf) end up after all finite triangles, and the build "
            "terminates." },
        { "Task2a.ReorderOrdersItsRangeAlongTheAxis", "2a", 0.5,
            "reorder_triangles_median on its own: it returns num_triangles / 2, changes only its range of the index "
            "list, and puts no triangle of the first part behind one of the second along the split axis." },
        { "Grade2a.BuildsTheHallInTime", "2a", 0.5,
            "The BVH of a Sponza-sized scene (262,000 triangles) is built within the sheet's 2 minutes; if not, task "
            "2a earns no points." },
        { "Grade2a.HallTreeKeepsEveryInvariant", "2a", 0.25,
            "The BVH of the Sponza-sized scene keeps every rule of the sheet's list." },
        { "Grade2a.NodeReferencesSurvivePushBack", "2a", 0.5,
            "A build of 200,000 random triangles (some 50,000 nodes, so BVH::nodes moves in memory many times) keeps "
            "every rule and uses no node reference after push_back (the sheet's Hinweis)." },

        // Task 2b (6 points): 4.25 for the sheet's tests, 1.75 for the traversal order over
        // many rays and the trees of another builder.
        { "Task2b.FindsTheNearestHitOfEveryRay", "2b", 1.5,
            "intersect_recursive finds the nearest hit (Schnittpunkt) of every ray, the same as testing every "
            "triangle, for rays from outside and inside, along the axes and grazing edges." },
        { "Task2b.FindsOnlyHitsWithinTheRayInterval", "2b", 0.5,
            "Only hits within the ray's interval [tmin, tmax] count." },
        { "Task2b.FindsOnlyHitsNearerThanTheGivenOne", "2b", 0.5,
            "When isect already holds a hit, only a nearer one counts; without one the result is false and isect stays "
            "as it was." },
        { "Task2b.SearchesOnlyTheSubtreeOfTheGivenNode", "2b", 0.5,
            "Started at an inner node or a leaf, the traversal finds the nearest hit among that node's triangles "
            "only." },
        { "Task2b.DescendsIntoTheNearerChildFirst", "2b", 0.375,
            "When the ray hits both children's boxes, the nearer child (Kindknoten), whose box the ray enters first, "
            "is searched first." },
        { "Task2b.SkipsTheFartherChildBehindTheHit", "2b", 0.375,
            "The farther child is not searched when the hit found in the nearer child lies before the farther child's "
            "box begins." },
        { "Task2b.SearchesTheFartherChildWhenItsBoxBeginsBeforeTheHit", "2b", 0.5,
            "The farther child is still searched when its box begins before the hit found so far (children may "
            "overlap), and its nearer hit is returned." },
        { "Grade2b.NearerChildFirst", "2b", 1.0,
            "Over 20,000 rays on larger trees, intersect_recursive tests no more triangles than a traversal that "
            "searches the nearer child first (with a small allowance for ties)." },
        { "Grade2b.FindsTheNearestHitOnSahTrees", "2b", 0.5,
            "The nearest hit is found on trees built another way (surface area heuristic, leaves of 1 and 4 triangles) "
            "for several meshes." },
        { "Grade2b.AgreesWithTheFrameworkInTheHall", "2b", 0.25,
            "In the Sponza-sized scene, 20,000 rays find the same nearest hits as testing every triangle." },

        // Bonus (8 points): 5.5 for the sheet's tests, 2.5 for the naive sum, long rows, the
        // mystery image and large round trips.
        { "Bonus.MatchesTheReferenceTransforms", "bonus", 1.25,
            "DiscreteFourier2D::transform gives the reference solution's forward and inverse transforms (equations (1) "
            "and (2)) of small inputs: 3x2 and 7x4." },
        { "Bonus.ForwardThenInverseIsIdentity", "bonus", 0.625,
            "The inverse transform of the forward transform gives back the input, with FLOAT and with DOUBLE sums." },
        { "Bonus.InverseThenForwardIsIdentity", "bonus", 0.625,
            "The forward transform of the inverse transform gives back the input, with FLOAT and with DOUBLE sums." },
        { "Bonus.KeepsTheEnergy", "bonus", 0.5,
            "The transform keeps the energy: the sum of the squared magnitudes of the Fourierkoeffizienten equals that "
            "of the input (Parseval)." },
        { "Bonus.IsLinear", "bonus", 0.5, "The transform is linear: the transform of a x + b y is a T(x) + b T(y)." },
        { "Bonus.DeltaHasFlatAmplitudeAndLinearPhase", "bonus", 0.5,
            "The spectrum of a single 1 among zeros has the same amplitude everywhere and a phase that grows linearly, "
            "as equation (1) says." },
        { "Bonus.OneRowOrColumnSignalsFollowTheSameRules", "bonus", 0.5,
            "Signals of one row or one column (and 1x1) follow the same rules: the reference's transforms of 1x5 and "
            "5x1, both round trips, the energy, a delta's transform." },
        { "Bonus.ConstantLandsAtTheCentre", "bonus", 0.25,
            "The spectrum of a constant image (even sizes) is a single Fourierkoeffizient c sqrt(MN) at the centre "
            "(N/2, M/2), 0 elsewhere." },
        { "Bonus.CentreCoefficientInvertsToAConstant", "bonus", 0.25,
            "The inverse transform of a spectrum that is nonzero only at the centre is a constant image." },
        { "Bonus.CosineLandsOnTwoMirroredPeaks", "bonus", 0.25,
            "The spectrum of a cosine has two peaks mirrored about the centre, 0 elsewhere." },
        { "Bonus.DefaultDirectionIsTheInverse", "bonus", 0.125,
            "transform(x) without further arguments computes the inverse transform with DOUBLE sums." },
        { "Bonus.EmptyInputGivesEmptyOutput", "bonus", 0.125, "An empty input (0x0 or 0x5) gives an empty result." },
        { "GradeBonus.MatchesTheNaiveDoubleSum", "bonus", 0.75,
            "Forward and inverse transforms of random inputs of many sizes match the sheet's equations (1) and (2) "
            "summed term by term in double." },
        { "GradeBonus.PhasesStayExactForLongSignals", "bonus", 0.5,
            "For a signal of 8191 samples, where the phase m k reaches 6.7e7, every coefficient is accurate to float "
            "rounding." },
        { "GradeBonus.ReconstructsTheMysteryImage", "bonus", 1.0,
            "The reconstruction (Rekonstruktion) of the secret Graustufenbild from assets/mystery.pfm is right." },
        { "GradeBonus.LargeSizesRoundTrip", "bonus", 0.25,
            "Forward then inverse transform of large inputs (384x384, 1021x3) gives back the input." },
    };
    return all;
}

std::vector<Check> checks_of(const std::string& task)
{
    std::vector<Check> result;
    for (const Check& check : checks())
        if (task == check.task)
            result.push_back(check);
    return result;
}

double points_of(const std::string& task)
{
    double sum = 0.0;
    for (const Check& check : checks_of(task))
        sum += check.points;
    return sum;
}

std::string gtest_filter(const std::string& task)
{
    std::string filter;
    for (const Check& check : checks_of(task))
        filter += (filter.empty() ? "" : ":") + std::string(check.test);
    if (filter.empty())
        throw std::invalid_argument("grading: '" + task + "' is not a task of the sheet (1a, 1b, 1c, 2a, 2b, bonus)");
    return filter;
}

} // namespace grading
