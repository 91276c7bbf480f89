/// \file
/// The box and triangle tests each thread has made, counted where they are made: in
/// `AABB::intersect` and in the two triangle tests, through which every traversal goes, the
/// sheet's `intersect_recursive` too. A render reads its thread's counts before and after
/// each ray, and so bounds its work by what it measures, whatever the scene's boxes look
/// like (renderer.h).
///
/// A count is one instruction where it is made: an add to a fixed offset from the thread
/// pointer (the local-exec model, see traversal_hook.h), and an integer store, which the
/// compiler knows cannot change the ray's or the boxes' floats.
#pragma once

#include <cstdint>

namespace cglib {

/// Tests made by one thread since it started; they only grow.
struct TestCounts {
    std::uint64_t box_tests = 0;
    std::uint64_t triangle_tests = 0;

    std::uint64_t total() const { return box_tests + triangle_tests; }
};

#if defined(__GNUC__) && defined(__ELF__)
inline thread_local TestCounts thread_test_counts __attribute__((tls_model("local-exec")));
#else
inline thread_local TestCounts thread_test_counts;
#endif

} // namespace cglib
