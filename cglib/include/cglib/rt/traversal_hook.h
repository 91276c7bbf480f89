/// \file
/// The hook through which the framework records a traversal that is not its own: the
/// sheet's `BVH::intersect_recursive` calls `AABB::intersect(const Ray&, ...)` and
/// `BVH::intersect_leaf`, and both append to the calling thread's record when one is
/// installed. The ray inspector (bvh_trace.h) installs one while it traces a ray, so it
/// sees every step of the students' code without any change to its interface.
///
/// The box test's part runs inline in the students' loop, so it is built to cost almost
/// nothing there: without a record it is one thread-local load and a branch; with one it
/// writes integers only (the floats' bits). A call, or stores of floats, would tell the
/// compiler that the ray, the boxes and the nodes may have changed, and it would load and
/// divide them again at every node; integer stores cannot alias those floats, ints and
/// pointers, so the compiled traversal keeps them in registers as it does without the
/// hook. The box test of the RaySlabs overload, which traversals that record themselves
/// use, has no hook.
#pragma once

#include <cstdint>
#include <cstring>

namespace cglib::detail {

/// Where a thread's box and leaf tests are written, `entry_words` 64-bit words each (see
/// bvh_trace.cpp, which owns and decodes them).
struct TraversalRecord {
    std::uint64_t* words = nullptr; ///< room for `capacity` entries
    std::uint64_t capacity = 0; ///< entries
    std::uint64_t count = 0; ///< entries made; beyond `capacity` they were dropped
};

// The local-exec model makes the test one load at a fixed offset from the thread pointer.
// The default model of position-independent code (cglib is built with -fPIC) would call
// __tls_get_addr at every box test, initial-exec costs a register and a load more. It
// needs the variable in the program's own thread-local block: cglib and the exercise are
// static libraries linked into programs, which is that case; a shared library made of
// them would fail to link, saying so ("relocation R_X86_64_TPOFF32 ... cannot be used
// when making a shared object").
// (ELF only: the attribute names an ELF model; elsewhere the compiler's default stays.)
#if defined(__GNUC__) && defined(__ELF__)
inline thread_local TraversalRecord* thread_record __attribute__((tls_model("local-exec"))) = nullptr;
#else
inline thread_local TraversalRecord* thread_record = nullptr;
#endif
#if defined(__GNUC__)
#define CGLIB_UNLIKELY(condition) __builtin_expect(static_cast<bool>(condition), 0)
#else
#define CGLIB_UNLIKELY(condition) (condition)
#endif

/// The words of an entry, and its kinds (bit 1 of its third word's upper half).
constexpr std::uint64_t entry_words = 6;
constexpr std::uint64_t box_entry = 0, leaf_entry = 1;

inline std::uint64_t float_bits(float value)
{
    std::uint32_t bits = 0;
    std::memcpy(&bits, &value, sizeof bits);
    return bits;
}

/// Appends a box test to `record`: the box's address and its 24 bytes (a copy of a node's
/// box is matched by them), the interval and the result. The box is read as bytes here,
/// not as the floats the test loaded, so that the compiler need not keep those floats
/// alive for this rarely taken branch.
inline void record_box_test(TraversalRecord& record, const void* box, float tmin, float tmax, bool hit, float t_entry)
{
    const std::uint64_t n = record.count;
    if (n < record.capacity) {
        std::uint64_t* w = record.words + entry_words * n;
        w[0] = reinterpret_cast<std::uintptr_t>(box);
        w[1] = float_bits(tmin) | float_bits(tmax) << 32;
        w[2] = float_bits(t_entry) | (std::uint64_t(hit) | box_entry << 1) << 32;
        std::uint64_t bytes[3];
        std::memcpy(bytes, box, sizeof bytes);
        w[3] = bytes[0];
        w[4] = bytes[1];
        w[5] = bytes[2];
    }
    record.count = n + 1;
}

} // namespace cglib::detail
