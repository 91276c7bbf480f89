/// \file
/// `cglib::build_sah`: the framework's BVH builder by the binned surface area heuristic
/// (Wald, "On fast Construction of SAH-based Bounding Volume Hierarchies", 2007). It makes
/// trees that trace faster than the sheet's object median split, in about twice its time.
#pragma once

#include <cglib/rt/bvh.h>

namespace cglib {

/// The smallest and largest leaf size limit `build_sah` takes.
constexpr int min_sah_leaf_size = 1;
constexpr int max_sah_leaf_size = 255;

/// Builds `bvh` (a fresh one, as `BVH::Builder` is handed it) by the binned SAH: at every
/// node, triangle centres are sorted into 16 bins per axis, and of the 3 x 15 planes between
/// bins the one with the least expected cost wins; a node becomes a leaf when that is
/// cheaper and it holds at most `max_triangles_in_leaf` triangles. Where no plane separates
/// the centres, or below depth 64, the node is split at the object median. Throws
/// `std::invalid_argument` for a leaf size outside [min_sah_leaf_size, max_sah_leaf_size].
void build_sah(BVH& bvh, int max_triangles_in_leaf);

/// `build_sah` as a `BVH::Builder`: `BVH bvh(soup, cglib::sah_builder(4));`. Checks the
/// leaf size at once.
BVH::Builder sah_builder(int max_triangles_in_leaf);

} // namespace cglib
