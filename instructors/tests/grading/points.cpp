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
        { "Task1a.OneDimensionalMatchesTheSheet", "1a", 0.25 },
        { "Task1a.TwoDimensionalMatchesTheSheet", "1a", 0.25 },
        { "Task1a.OneDimensionalMatchesTheReferenceWeights", "1a", 0.5 },
        { "Task1a.TwoDimensionalMatchesTheReferenceWeights", "1a", 0.5 },
        { "Task1a.OneDimensionalSumsToOneForEverySizeAndSigma", "1a", 0.25 },
        { "Task1a.TwoDimensionalSumsToOneForEverySizeAndSigma", "1a", 0.25 },
        { "Task1a.IsSymmetricAboutTheCentre", "1a", 0.25 },
        { "Task1a.TwoDimensionalIsTheOuterProductOfOneDimensional", "1a", 0.25 },
        { "Task1a.SigmaZeroIsTheUnitImpulse", "1a", 0.25 },
        { "Task1a.TinySigmaIsAnExactImpulse", "1a", 0.25 },
        { "Task1a.HugeSigmaGivesEqualWeights", "1a", 0.25 },
        { "Task1a.WeightsDecreaseAwayFromTheCentre", "1a", 0.25 },
        { "Grade1a.FollowsTheGaussianShape", "1a", 0.25 },
        { "Grade1a.MatchesTheFormulaForManySizesAndSigmas", "1a", 0.25 },

        // Task 1b (2 points): 1.625 for the sheet's tests, 0.375 for the double reference.
        { "Task1b.MatchesTheReferenceOutputs", "1b", 0.5 },
        { "Task1b.ImpulseGivesTheMirroredKernel", "1b", 0.25 },
        { "Task1b.ConstantImageStaysConstantUnderClampAndRepeat", "1b", 0.25 },
        { "Task1b.ZeroKeepsTheKernelWeightInsideTheImage", "1b", 0.25 },
        { "Task1b.ImpulseKernelReturnsTheImage", "1b", 0.125 },
        { "Task1b.RepeatCommutesWithCyclicShifts", "1b", 0.125 },
        { "Task1b.EmptyImageGivesEmptyResult", "1b", 0.125 },
        { "Grade1b.MatchesTheDoubleReference", "1b", 0.25 },
        { "Grade1b.AsymmetricKernelIsAppliedAsDocumented", "1b", 0.125 },

        // Task 1c (2 points): as 1b.
        { "Task1c.MatchesTheReferenceOutputs", "1c", 0.5 },
        { "Task1c.ImpulseGivesTheOuterProductOfTheMirroredKernel", "1c", 0.25 },
        { "Task1c.ConstantImageStaysConstantUnderClampAndRepeat", "1c", 0.25 },
        { "Task1c.ZeroKeepsTheKernelWeightInsideTheImage", "1c", 0.25 },
        { "Task1c.ImpulseKernelReturnsTheImage", "1c", 0.125 },
        { "Task1c.RepeatCommutesWithCyclicShifts", "1c", 0.125 },
        { "Task1c.EmptyImageGivesEmptyResult", "1c", 0.125 },
        { "Grade1c.MatchesTheDoubleReference", "1c", 0.25 },
        { "Grade1c.AsymmetricKernelIsAppliedAsDocumented", "1c", 0.125 },

        // Task 2a (6 points): 4.75 for the sheet's list of rules, 1.25 for the hall in time
        // and the builds large enough to move the nodes many times.
        { "Task2a.NodeBoxIsTheSmallestPaddedBoxOfItsTriangles", "2a", 0.375 },
        { "Task2a.InnerNodeHoldsExactlyItsChildrensTriangles", "2a", 0.375 },
        { "Task2a.RootHoldsAllTriangles", "2a", 0.375 },
        { "Task2a.ChildrenAreBothValidOrBothMinusOne", "2a", 0.375 },
        { "Task2a.TriangleRangesAreContiguousAndLeavesTileTheIndices", "2a", 0.375 },
        { "Task2a.LeafHoldsAtMostMaxTriangles", "2a", 0.375 },
        { "Task2a.LeafHoldsAtLeastOneTriangle", "2a", 0.375 },
        { "Task2a.SplitsAlongXYZByDepth", "2a", 0.375 },
        { "Task2a.LeftChildGetsHalfTheTriangles", "2a", 0.375 },
        { "Task2a.TriangleIndicesArePermutation", "2a", 0.375 },
        { "Task2a.EightTrianglesMakeOneLeafAndNineMakeTwo", "2a", 0.25 },
        { "Task2a.NonFiniteTrianglesGoLast", "2a", 0.25 },
        { "Task2a.ReorderOrdersItsRangeAlongTheAxis", "2a", 0.5 },
        { "Grade2a.BuildsTheHallInTime", "2a", 0.5 },
        { "Grade2a.HallTreeKeepsEveryInvariant", "2a", 0.25 },
        { "Grade2a.NodeReferencesSurvivePushBack", "2a", 0.5 },

        // Task 2b (6 points): 4.25 for the sheet's tests, 1.75 for the traversal order over
        // many rays and the trees of another builder.
        { "Task2b.FindsTheNearestHitOfEveryRay", "2b", 1.5 },
        { "Task2b.FindsOnlyHitsWithinTheRayInterval", "2b", 0.5 },
        { "Task2b.FindsOnlyHitsNearerThanTheGivenOne", "2b", 0.5 },
        { "Task2b.SearchesOnlyTheSubtreeOfTheGivenNode", "2b", 0.5 },
        { "Task2b.DescendsIntoTheNearerChildFirst", "2b", 0.375 },
        { "Task2b.SkipsTheFartherChildBehindTheHit", "2b", 0.375 },
        { "Task2b.SearchesTheFartherChildWhenItsBoxBeginsBeforeTheHit", "2b", 0.5 },
        { "Grade2b.NearerChildFirst", "2b", 1.0 },
        { "Grade2b.FindsTheNearestHitOnSahTrees", "2b", 0.5 },
        { "Grade2b.AgreesWithTheFrameworkInTheHall", "2b", 0.25 },

        // Bonus (8 points): 5.5 for the sheet's tests, 2.5 for the naive sum, long rows, the
        // mystery image and large round trips.
        { "Bonus.MatchesTheReferenceTransforms", "bonus", 1.5 },
        { "Bonus.ForwardThenInverseIsIdentity", "bonus", 0.75 },
        { "Bonus.InverseThenForwardIsIdentity", "bonus", 0.75 },
        { "Bonus.KeepsTheEnergy", "bonus", 0.5 },
        { "Bonus.IsLinear", "bonus", 0.5 },
        { "Bonus.DeltaHasFlatAmplitudeAndLinearPhase", "bonus", 0.5 },
        { "Bonus.ConstantLandsAtTheCentre", "bonus", 0.25 },
        { "Bonus.CentreCoefficientInvertsToAConstant", "bonus", 0.25 },
        { "Bonus.CosineLandsOnTwoMirroredPeaks", "bonus", 0.25 },
        { "Bonus.DefaultDirectionIsTheInverse", "bonus", 0.125 },
        { "Bonus.EmptyInputGivesEmptyOutput", "bonus", 0.125 },
        { "GradeBonus.MatchesTheNaiveDoubleSum", "bonus", 0.75 },
        { "GradeBonus.PhasesStayExactForLongSignals", "bonus", 0.5 },
        { "GradeBonus.ReconstructsTheMysteryImage", "bonus", 1.0 },
        { "GradeBonus.LargeSizesRoundTrip", "bonus", 0.25 },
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
