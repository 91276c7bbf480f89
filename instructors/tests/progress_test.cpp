// ProgressReporter: exact counts under concurrency, bounds, the text bar.
#include <cglib/core/progress.h>

#include <gtest/gtest.h>

#include <thread>
#include <vector>

TEST(Progress, CountsEveryUnitFromManyThreads)
{
    cglib::ProgressReporter progress(4 * 10000);
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
        threads.emplace_back([&] {
            for (int i = 0; i < 10000; ++i)
                progress.add();
        });
    for (auto& thread : threads)
        thread.join();
    EXPECT_EQ(progress.done(), 40000);
    EXPECT_TRUE(progress.finished());
    EXPECT_EQ(progress.fraction(), 1.0);
    EXPECT_EQ(progress.remaining_seconds(), 0.0);
}

TEST(Progress, NeverCountsPastTheTotal)
{
    cglib::ProgressReporter progress(3);
    progress.add(2);
    EXPECT_DOUBLE_EQ(progress.fraction(), 2.0 / 3.0);
    EXPECT_FALSE(progress.finished());
    progress.add(5);
    EXPECT_EQ(progress.done(), 3);
    progress.add(-4);
    EXPECT_EQ(progress.done(), 3) << "a negative report is ignored";
}

TEST(Progress, ResetStartsOverAndEmptyJobIsDone)
{
    cglib::ProgressReporter progress(2);
    progress.add(2);
    progress.reset(10);
    EXPECT_EQ(progress.done(), 0);
    EXPECT_EQ(progress.total(), 10);
    EXPECT_LT(progress.remaining_seconds(), 0.0) << "no rate is known before any unit is done";
    progress.reset(0);
    EXPECT_TRUE(progress.finished());
    EXPECT_EQ(progress.fraction(), 1.0);
    EXPECT_THROW(progress.reset(-1), std::invalid_argument);
    EXPECT_THROW(cglib::ProgressReporter(-5), std::invalid_argument);
}

TEST(Progress, BarFillsInProportion)
{
    cglib::ProgressReporter progress(4);
    EXPECT_EQ(cglib::progress_bar(progress, 8).substr(0, 10), "[        ]");
    progress.add(1);
    EXPECT_EQ(cglib::progress_bar(progress, 8).substr(0, 15), "[##      ]  25%");
    progress.add(3);
    EXPECT_EQ(cglib::progress_bar(progress, 8).substr(0, 15), "[########] 100%");
    EXPECT_THROW(cglib::progress_bar(progress, 0), std::invalid_argument);
}
