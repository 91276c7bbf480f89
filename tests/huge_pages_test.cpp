// HugePageAllocator: large buffers start at a 2 MiB boundary, small ones come from operator
// new, and both behave as ordinary vector storage.
#include <cglib/core/huge_pages.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

namespace {

template <class T>
using HugeVector = std::vector<T, cglib::HugePageAllocator<T>>;

std::uintptr_t offset_in_huge_page(const void* p)
{
    return reinterpret_cast<std::uintptr_t>(p) % cglib::HugePageAllocator<char>::huge_page;
}

} // namespace

TEST(HugePageAllocator, LargeBufferStartsAtHugePageBoundary)
{
    HugeVector<float> v;
    v.reserve(3u << 20); // 12 MiB
    EXPECT_EQ(offset_in_huge_page(v.data()), 0u) << "data at " << v.data();
}

TEST(HugePageAllocator, BufferJustAboveThresholdStartsAtHugePageBoundary)
{
    HugeVector<char> v;
    v.reserve(cglib::HugePageAllocator<char>::threshold);
    EXPECT_EQ(offset_in_huge_page(v.data()), 0u) << "data at " << v.data();
}

TEST(HugePageAllocator, GrowingVectorKeepsEveryValue)
{
    // Growth crosses the threshold, so storage moves from operator new to aligned_alloc
    // and each is released by its own counterpart (ASan reports a mismatch).
    HugeVector<int> v;
    for (int i = 0; i < (1 << 20); ++i)
        v.push_back(i);
    std::vector<int> expected(1 << 20);
    std::iota(expected.begin(), expected.end(), 0);
    EXPECT_TRUE(std::equal(v.begin(), v.end(), expected.begin(), expected.end()));
}

TEST(HugePageAllocator, ImpossibleSizeThrowsInsteadOfWrapping)
{
    cglib::HugePageAllocator<double> allocator;
    EXPECT_THROW((void)allocator.allocate(static_cast<std::size_t>(-1) / 4), std::bad_array_new_length);
}

TEST(HugePageAllocator, AdviceOnUnalignedAndTinyRangesIsHarmless)
{
    std::vector<char> small(100, 1);
    cglib::advise_huge_pages(small.data(), small.size());
    cglib::advise_huge_pages(nullptr, 0);
    EXPECT_EQ(small[99], 1);
}
