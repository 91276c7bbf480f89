// The BVH panel's trade-off section (cglib/gui/bvh_cost_panel.h): the histogram's bins and
// the other builder it compares with.
#include <cglib/gui/bvh_cost_panel.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace jobs = cglib::jobs;

TEST(BvhCostPanel, HistogramCountsEveryValueIntoEqualBinsFromZero)
{
    const std::vector<float> values = { 0.0f, 0.5f, 0.99f, 1.0f, 2.5f, 3.99f, 4.0f, 100.0f };
    const std::vector<float> bins = cglib::gui::histogram(values, 4, 4.0f);
    // [0, 1): 0, 0.5, 0.99; [1, 2): 1; [2, 3): 2.5; [3, 4] and beyond: 3.99, 4, 100.
    EXPECT_EQ(bins, (std::vector<float> { 3.0f, 1.0f, 1.0f, 3.0f }));
}

TEST(BvhCostPanel, HistogramPutsNegativesFirstAndNotANumberLastAndKeepsTheCount)
{
    const std::vector<float> values = { -1.0f, std::numeric_limits<float>::quiet_NaN(), 0.75f };
    const std::vector<float> bins = cglib::gui::histogram(values, 2, 1.0f);
    EXPECT_EQ(bins, (std::vector<float> { 1.0f, 2.0f }));
    EXPECT_EQ(cglib::gui::histogram({}, 0, 0.0f), (std::vector<float> { 0.0f }));
}

TEST(BvhCostPanel, OtherBuilderSwapsMedianAndSahAndKeepsTheRest)
{
    jobs::BvhConfig median;
    median.intersector = cglib::TriangleIntersector::MollerTrumbore;
    median.traversal = "iterative";
    const jobs::BvhConfig sah = cglib::gui::other_builder(median);
    EXPECT_EQ(sah.builder, "sah");
    EXPECT_EQ(sah.intersector, median.intersector);
    EXPECT_EQ(sah.traversal, median.traversal);
    jobs::BvhConfig sah_leaf_3 = sah;
    sah_leaf_3.max_triangles_in_leaf = 3;
    const jobs::BvhConfig back = cglib::gui::other_builder(sah_leaf_3);
    EXPECT_EQ(back.builder, "median");
    EXPECT_EQ(back.max_triangles_in_leaf, BVH::MAX_TRIANGLES_IN_LEAF)
        << "the median builder keeps the sheet's leaf size";
}
