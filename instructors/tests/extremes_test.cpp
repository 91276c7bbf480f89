// The extremes of numerical stability (cglib/jobs/extremes.h): each case is the test of its
// name here, and holds when its error against the independent reference (long double,
// double or testing every triangle) stays within its bound. cg --tradeoffs reports the same
// measurements, so the report and these tests cannot disagree.
#include <cglib/studies/extremes.h>

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

namespace {

// The case of the running test's own name.
void expect_within_bound()
{
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::string name = std::string(info->test_suite_name()) + "." + info->name();
    const cglib::jobs::ExtremeResult r = cglib::jobs::measure_extreme(name);
    EXPECT_LE(r.error, r.extreme.bound) << r.extreme.input << "\n" << r.extreme.measure << "\n" << r.detail;
}

} // namespace

TEST(GaussExtremes, SigmaFromTinyToHugeMatchesTheGaussian)
{
    expect_within_bound();
}
TEST(GaussExtremes, TwoDimensionalWeightsSumToOneWithinFloatRounding)
{
    expect_within_bound();
}
TEST(GaussExtremes, ConstantImageStaysConstantWithinTheFloatSums)
{
    expect_within_bound();
}
TEST(GaussExtremes, KernelWiderThanTheImageMatchesTheReference)
{
    expect_within_bound();
}
TEST(GaussExtremes, OneByOneAndPrimeSizesMatchTheReference)
{
    expect_within_bound();
}
TEST(GaussExtremes, ValuesNearFltMaxStayFiniteAndAccurate)
{
    expect_within_bound();
}
TEST(GaussExtremes, DenormalValuesKeepTheirAbsoluteAccuracy)
{
    expect_within_bound();
}

TEST(FourierExtremes, OneByNAndNByOneMatchTheReference)
{
    expect_within_bound();
}
TEST(FourierExtremes, PrimeSizesMatchTheReference)
{
    expect_within_bound();
}
TEST(FourierExtremes, AmplitudesUpToFltMaxOverMNAreSafeForEveryMethod)
{
    expect_within_bound();
}
TEST(FourierExtremes, DoubleSumsKeepOutputsNearFltMax)
{
    expect_within_bound();
}
TEST(FourierExtremes, AmplitudesNearFltMinKeepTheirAccuracy)
{
    expect_within_bound();
}

TEST(BvhExtremes, SceneScaledBy1eMinus6HitsEqualBruteForce)
{
    expect_within_bound();
}
TEST(BvhExtremes, SceneScaledBy1e6HitsEqualBruteForce)
{
    expect_within_bound();
}
TEST(BvhExtremes, AxisParallelRaysHitEqualBruteForce)
{
    expect_within_bound();
}
TEST(BvhExtremes, RaysStartingOnASurfaceHitEqualBruteForce)
{
    expect_within_bound();
}
TEST(BvhExtremes, AllTrianglesDegenerateHitEqualBruteForce)
{
    expect_within_bound();
}
TEST(BvhExtremes, AllCentresEqualHitsEqualBruteForce)
{
    expect_within_bound();
}

// Every case with a bound is one of the tests above, and every test above is a case: a
// case added to the job layer without its test (or the other way round) fails here.
TEST(Extremes, EveryBoundedCaseIsATestOfThisProgram)
{
    std::set<std::string> tests;
    const ::testing::UnitTest& unit = *::testing::UnitTest::GetInstance();
    for (int s = 0; s < unit.total_test_suite_count(); ++s) {
        const ::testing::TestSuite& suite = *unit.GetTestSuite(s);
        if (std::string(suite.name()).find("Extremes") == std::string::npos || std::string(suite.name()) == "Extremes")
            continue;
        for (int t = 0; t < suite.total_test_count(); ++t)
            tests.insert(std::string(suite.name()) + "." + suite.GetTestInfo(t)->name());
    }
    std::set<std::string> cases;
    for (const cglib::jobs::Extreme& e : cglib::jobs::extremes()) {
        EXPECT_EQ(e.test.empty(), std::isnan(e.bound)) << "case \"" << e.input << "\": a bound goes with a test";
        if (e.test.empty())
            continue;
        cases.insert(e.test);
        EXPECT_EQ(tests.count(e.test), 1u) << e.test << " is a case without a test";
    }
    for (const std::string& t : tests)
        EXPECT_EQ(cases.count(t), 1u) << t << " is a test without a case";
}

TEST(Extremes, UnknownNameIsRejectedByName)
{
    try {
        cglib::jobs::measure_extreme("GaussExtremes.NoSuchCase");
        FAIL() << "no exception";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("GaussExtremes.NoSuchCase"), std::string::npos) << e.what();
    }
}
