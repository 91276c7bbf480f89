// The argument checks of task 1's kernels and filters (cglib/core/kernel_arguments.h), which
// the exercise's functions call before their own code, and the kernel size the framework
// chooses for a sigma.
#include <cglib/core/kernel_arguments.h>

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

TEST(KernelArguments, RejectsBadSigma)
{
    for (float sigma : { -1.0f, -1e-30f, std::numeric_limits<float>::quiet_NaN(),
             std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity() })
        EXPECT_THROW(cglib::check_gaussian_kernel_arguments(3, sigma), std::invalid_argument) << "sigma " << sigma;
    EXPECT_NO_THROW(cglib::check_gaussian_kernel_arguments(3, 0.0f));
    EXPECT_NO_THROW(cglib::check_gaussian_kernel_arguments(3, std::numeric_limits<float>::max()));
}

TEST(KernelArguments, RejectsEvenZeroAndNegativeSizes)
{
    for (int size : { 0, 2, 4, 48, -1, -3, std::numeric_limits<int>::min() }) {
        EXPECT_THROW(cglib::check_gaussian_kernel_arguments(size, 1.0f), std::invalid_argument) << "size " << size;
        EXPECT_THROW(cglib::check_kernel_2d(std::vector<float>(1), size), std::invalid_argument) << "size " << size;
    }
    EXPECT_NO_THROW(cglib::check_gaussian_kernel_arguments(1, 1.0f));
}

TEST(KernelArguments, RejectionMessageNamesTheValue)
{
    try {
        cglib::check_gaussian_kernel_arguments(4, 1.0f);
        FAIL() << "no exception";
    } catch (const std::invalid_argument& error) {
        EXPECT_NE(std::string(error.what()).find("4"), std::string::npos) << error.what();
    }
}

TEST(KernelArguments, RejectsKernelsOfTheWrongSize)
{
    EXPECT_THROW(cglib::check_kernel_2d(std::vector<float>(9, 1.0f / 9), 5), std::invalid_argument);
    EXPECT_THROW(cglib::check_kernel_2d(std::vector<float>(4, 0.25f), 2), std::invalid_argument);
    EXPECT_THROW(cglib::check_kernel_2d(std::vector<float>(), 0), std::invalid_argument);
    EXPECT_THROW(cglib::check_kernel_1d(std::vector<float>(4, 0.25f)), std::invalid_argument);
    EXPECT_THROW(cglib::check_kernel_1d(std::vector<float>()), std::invalid_argument);
    EXPECT_NO_THROW(cglib::check_kernel_2d(std::vector<float>(9, 1.0f / 9), 3));
    EXPECT_NO_THROW(cglib::check_kernel_1d(std::vector<float>(3, 1.0f / 3)));
}

TEST(GaussKernelSize, CoversThreeSigmaOnEachSide)
{
    EXPECT_EQ(cglib::gaussian_kernel_size(0.0f), 1);
    EXPECT_EQ(cglib::gaussian_kernel_size(0.2f), 3);
    EXPECT_EQ(cglib::gaussian_kernel_size(1.0f), 7);
    EXPECT_EQ(cglib::gaussian_kernel_size(5.0f), 31);
    EXPECT_EQ(cglib::gaussian_kernel_size(10.0f), 61);
}

TEST(GaussKernelSize, RejectsSigmasWithoutARepresentableSize)
{
    EXPECT_THROW(cglib::gaussian_kernel_size(1e30f), std::invalid_argument);
    EXPECT_THROW(cglib::gaussian_kernel_size(-1.0f), std::invalid_argument);
    EXPECT_THROW(cglib::gaussian_kernel_size(std::numeric_limits<float>::quiet_NaN()), std::invalid_argument);
}
