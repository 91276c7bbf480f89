/// \file
/// The hook through which the framework records a traversal that is not its own: the
/// sheet's `BVH::intersect_recursive` calls `AABB::intersect(const Ray&, ...)` and
/// `BVH::intersect_leaf`, and both report to the calling thread's recorder when one is
/// installed. The ray inspector (bvh_trace.h) installs one while it traces a single ray, so
/// it sees every step of the students' code without any change to its interface. Without a
/// recorder, each of the two calls costs one thread-local load and a branch more.
#pragma once

struct AABB;

namespace cglib {

class TraversalRecorder;

namespace detail {

// The initial-exec model makes the load two instructions. The default model of
// position-independent code (cglib is built with -fPIC) would call __tls_get_addr at every
// box test. cglib is a static library linked into programs, whose thread-local block is
// set up at start, which is what initial-exec needs (a shared library made from it and
// loaded with dlopen might be refused, with "cannot allocate memory in static TLS block").
#if defined(__GNUC__)
inline thread_local TraversalRecorder* thread_recorder __attribute__((tls_model("initial-exec"))) = nullptr;
#define CGLIB_UNLIKELY(condition) __builtin_expect(static_cast<bool>(condition), 0)
#else
inline thread_local TraversalRecorder* thread_recorder = nullptr;
#define CGLIB_UNLIKELY(condition) (condition)
#endif

/// Reports a box test to `recorder` (defined in bvh_trace.cpp, out of line: the hot path
/// keeps only the test for null).
void record_box_test(TraversalRecorder& recorder, const AABB& box, float tmin, float tmax, bool hit, float t_entry);

} // namespace detail

/// The recorder of the calling thread, null unless the framework is tracing a ray on it.
inline TraversalRecorder* active_traversal_recorder() noexcept
{
    return detail::thread_recorder;
}

} // namespace cglib
