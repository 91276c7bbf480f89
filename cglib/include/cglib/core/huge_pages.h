/// \file
/// Memory backed by transparent huge pages, for large buffers that are filled right after
/// they are allocated.
///
/// Fresh memory from the kernel costs one page fault per 4 KiB page when it is first
/// touched. On the virtual machines this course runs on a fault costs about 17 us, so a
/// 10 MB buffer costs some 40 ms before any work is done on it: a third of a 9x9 filter's
/// time and most of a BVH build's. A 2 MiB huge page is faulted once for 512 small pages;
/// filling memory that way measured 12 times faster there.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>

namespace cglib {

/// Asks the kernel to back the whole 2 MiB pages inside [data, data + bytes) with huge
/// pages. Call it before the memory is first touched. A hint only: where the kernel
/// declines (or the system has no transparent huge pages), nothing changes.
void advise_huge_pages(const void* data, std::size_t bytes);

/// A standard allocator that places allocations of 1 MiB and more at 2 MiB boundaries,
/// rounded up to whole 2 MiB pages, and advises huge pages for them, so that all of such a
/// buffer, not only its interior, is eligible. Smaller allocations go to operator new.
template <class T>
struct HugePageAllocator {
    using value_type = T;

    static constexpr std::size_t huge_page = std::size_t(2) << 20;
    static constexpr std::size_t threshold = std::size_t(1) << 20;

    HugePageAllocator() = default;
    template <class U>
    HugePageAllocator(const HugePageAllocator<U>&) noexcept
    {
    }

    T* allocate(std::size_t n)
    {
        // n * sizeof(T) rounded up to whole huge pages must not wrap around.
        if (n > (static_cast<std::size_t>(-1) - huge_page) / sizeof(T))
            throw std::bad_array_new_length();
        const std::size_t bytes = n * sizeof(T);
        if (bytes < threshold)
            return static_cast<T*>(::operator new(bytes));
        const std::size_t rounded = (bytes + huge_page - 1) / huge_page * huge_page;
        void* p = std::aligned_alloc(huge_page, rounded);
        if (!p)
            throw std::bad_alloc();
        advise_huge_pages(p, rounded);
        return static_cast<T*>(p);
    }

    void deallocate(T* p, std::size_t n) noexcept
    {
        if (n * sizeof(T) < threshold)
            ::operator delete(p);
        else
            std::free(p);
    }

    template <class U>
    bool operator==(const HugePageAllocator<U>&) const noexcept
    {
        return true;
    }
    template <class U>
    bool operator!=(const HugePageAllocator<U>&) const noexcept
    {
        return false;
    }
};

} // namespace cglib
