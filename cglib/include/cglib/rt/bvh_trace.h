/// \file
/// The ray inspector's record of one traversal: every box test and leaf test a nearest-hit
/// query made for one ray, and the steps a reader follows (node entered, the children's
/// box tests and which child came first, leaf tests, better hits, subtrees skipped).
///
/// A query is recorded through a `TraversalRecorder`. The sheet's `intersect_recursive`
/// reaches it through the hook of traversal_hook.h (its box and leaf calls report to the
/// calling thread's recorder); another traversal may call it itself (jobs/methods.h). Both
/// produce the same events, from which `trace_ray` infers the same kind of step list.
///
/// Sections: events and the recorder · steps · the trace
#pragma once

#include <cglib/rt/bvh.h>
#include <cglib/rt/bvh_topology.h>
#include <cglib/rt/ray.h>
#include <cglib/rt/traversal_hook.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace cglib {

// ---- events and the recorder -----------------------------------------------------------------

/// One call a traversal made, in the order made.
struct TraceEvent {
    enum class Kind {
        BoxTest, ///< `AABB::intersect` of `node`'s box over [tmin, tmax]
        LeafTest, ///< `intersect_leaf` of leaf `node`
    };
    Kind kind = Kind::BoxTest;
    /// The node whose box or leaf it was; -1 if the box or leaf lies outside `nodes` (a
    /// copy), then `box` or the triangle range tells which it was.
    int node = -1;
    AABB box; ///< BoxTest: the box tested
    float tmin = 0.0f; ///< BoxTest: the interval tested
    float tmax = 0.0f;
    bool hit = false; ///< BoxTest: the box was hit; LeafTest: a nearer hit was found
    float t_entry = 0.0f; ///< BoxTest: the entry distance the test returned (if hit)
    int triangle_idx = 0; ///< LeafTest: the leaf's range in `triangle_indices`
    int num_triangles = 0;
    Intersection best; ///< LeafTest: the nearest hit after the call
};

/// Per-node counts of many traversals (a whole frame's rays).
struct NodeCounts {
    std::vector<std::uint64_t> box_tests; ///< per node: tests of its box
    std::vector<std::uint64_t> triangle_tests; ///< per node (leaves): triangle tests in it
    std::uint64_t total_box_tests = 0; ///< including those of boxes that are no node's
    std::uint64_t total_triangle_tests = 0;
    std::uint64_t rays = 0;

    /// Adds `other`, which must count the same tree.
    void add(const NodeCounts& other);
};

/// Receives the box tests and leaf tests of traversals of one BVH, on one thread, in the
/// order made: as a list of events (one ray) or as per-node counts (many rays). The hook
/// (traversal_hook.h) and traversals that record themselves write to it.
class TraversalRecorder
{
public:
    enum class Mode {
        Events, ///< keep every event (`events()`)
        NodeCounts, ///< count per node (`finish_ray()` after each ray, then `counts()`)
    };
    /// Room for `capacity` tests per ray; a traversal that makes more has the rest dropped
    /// (`dropped()` says how many).
    TraversalRecorder(const BVH& bvh, Mode mode, std::size_t capacity = std::size_t(1) << 18);
    TraversalRecorder(TraversalRecorder&&) = default;

    /// A test of `box`, which the recorder finds in `bvh.nodes` by its address.
    void box_test(const AABB& box, float tmin, float tmax, bool hit, float t_entry);
    /// A test of the triangles of `leaf` (found by its address, else by its range) that
    /// left `best` as the nearest hit; `found` if it found a nearer one.
    void leaf_test(const BVH::Node& leaf, bool found, const Intersection& best);

    /// The events of the ray recorded (Events mode).
    std::vector<TraceEvent> events() const;
    /// Tests made beyond the capacity, which are not in `events()` or the counts.
    std::uint64_t dropped() const;
    /// Ends a ray: in NodeCounts mode adds its tests to `counts()` and makes room again.
    void finish_ray();
    const NodeCounts& counts() const { return m_counts; }
    const BVH& bvh() const { return m_bvh; }
    /// What the hook writes to while this recorder is installed.
    detail::TraversalRecord& record() { return m_record; }

private:
    int node_of(std::uint64_t address) const;
    TraceEvent decode(const std::uint64_t* entry) const;

    const BVH& m_bvh;
    Mode m_mode;
    std::unique_ptr<std::uint64_t[]> m_words;
    detail::TraversalRecord m_record;
    NodeCounts m_counts;
};

/// Installs `recorder` as the calling thread's (the hook of traversal_hook.h writes to
/// it) for its scope, and restores the previous one after.
class RecorderScope
{
public:
    explicit RecorderScope(TraversalRecorder& recorder);
    ~RecorderScope();
    RecorderScope(const RecorderScope&) = delete;
    RecorderScope& operator=(const RecorderScope&) = delete;

private:
    detail::TraversalRecord* m_previous;
};

/// True while a recorder is installed on the calling thread.
inline bool traversal_recording_active()
{
    return detail::thread_record != nullptr;
}

namespace detail {
/// Appends a leaf test to `record` (the hook in `BVH::intersect_leaf`).
void record_leaf_test(TraversalRecord& record, const BVH::Node& leaf, bool found, const Intersection& best);
} // namespace detail

// ---- steps -------------------------------------------------------------------------------------

/// What a step of the list says.
enum class TraceStepKind {
    RootTest, ///< the root's box was tested (a traversal with a stack may; the sheet's does not)
    Enter, ///< the traversal entered `node`, at `depth`, with the entry distance `t_entry`
    Children, ///< inner `node`'s children were tested (`left`, `right`); `first` was entered first
    Leaf, ///< leaf `node`'s `triangle_tests` triangles were tested
    Hit, ///< a nearer hit was found in leaf `node`: `best_t`, `best_triangle`
    Skip, ///< child `node` was hit but not entered; `behind_hit` if its box begins behind the hit
    Unknown, ///< a box test of a box that is no node's (a copy the recorder could not match)
};

/// The result of one box test, as a step shows it.
struct BoxResult {
    bool tested = false;
    bool hit = false;
    float t_entry = std::numeric_limits<float>::quiet_NaN(); ///< if hit
};

/// One step of a traversal.
struct TraceStep {
    TraceStepKind kind = TraceStepKind::Enter;
    int node = -1; ///< the node entered, tested, skipped; for Children the parent
    int depth = 0; ///< of `node`
    /// Enter, Skip: the entry distance of the box test that let the traversal in (NaN if the
    /// box was not tested: the sheet's traversal starts inside the root without a test).
    float t_entry = std::numeric_limits<float>::quiet_NaN();
    BoxResult box; ///< RootTest, Unknown: the test
    BoxResult left, right; ///< Children: the tests of the left and right child
    int first = -1; ///< Children: the child entered first; -1 if neither
    int triangle_tests = 0; ///< Leaf
    bool behind_hit = false; ///< Skip: t_entry > the nearest hit's t when it was passed over
    /// The nearest hit found up to and including this step (t = infinity: none yet).
    float best_t = std::numeric_limits<float>::infinity();
    int best_triangle = -1;
};

/// A step in one line, e.g. "node 5 (depth 2): both children hit, 11 at t 0.53 first".
std::string describe_step(const TraceStep& step, const BVH& bvh);

// ---- the trace ---------------------------------------------------------------------------------

/// What the traversal of one ray did, counted.
struct TraceCounts {
    int box_tests = 0; ///< box tests (events), also of boxes that are no node's
    int boxes_hit = 0; ///< ... that hit
    int nodes_entered = 0; ///< Enter steps
    int leaves = 0; ///< leaf tests
    int triangle_tests = 0; ///< triangles tested in them
    int skipped = 0; ///< Skip steps
    int unknown_boxes = 0; ///< box tests of boxes that are no node's
};

/// The viewer's *AABB Intersection Count* of the ray (boxes of the whole tree that the ray
/// meets in [tmin, tmax]) split by what the traversal did with those boxes.
struct AabbCountParts {
    int total = 0; ///< the number that view shows for the pixel
    int entered = 0; ///< boxes of nodes the traversal entered
    int passed = 0; ///< boxes it tested but did not enter (hit behind the nearest hit, or skipped)
    int untested = 0; ///< boxes it never tested: inside subtrees it did not enter
};

/// One ray's traversal: events, steps, counts and its answer.
struct BvhTrace {
    Ray ray;
    std::vector<TraceEvent> events;
    std::vector<TraceStep> steps;
    TraceCounts counts;
    AabbCountParts aabb_count;
    bool hit = false; ///< the query's answer
    Intersection nearest; ///< if hit
    /// What the query threw (e.g. "task 2b: BVH::intersect_recursive is not implemented
    /// yet"); the events before the throw are kept.
    std::string error;
    /// Tests beyond the recorder's capacity, not in the events.
    std::uint64_t dropped = 0;
    /// Notes on what the steps cannot show, e.g. that no box test was recorded.
    std::vector<std::string> notes;
};

/// A nearest-hit query to record: it runs the traversal on the ray for `recorder` (the hook
/// is installed while it runs; a traversal that records explicitly uses `recorder`).
using RecordedQuery = std::function<bool(TraversalRecorder& recorder, Intersection* isect)>;

/// Runs `query` for `ray` with a recorder installed, and infers the steps from its events.
/// An exception of the query goes into `error`.
///
/// How the steps follow from the events, which say only "box of node n tested" and "leaf n
/// tested": a box test of node n happens in the context of n's parent (the sheet tests the
/// children's boxes at their parent), a leaf test in the context of the leaf. The trace
/// keeps the path of entered nodes; at each event it leaves (pops) the entered nodes that
/// are not ancestors of the context, and enters (pushes) the nodes from the path's end down
/// to the context. Entering a child of node p reveals the order: the first child entered
/// after p's box tests was taken first (Children step, then Enter). When p is left, a child
/// whose box was hit in p's context but that was never entered was skipped; the entry
/// distance is the one its box test returned, compared with the nearest hit at that moment.
BvhTrace trace_ray(const BVH& bvh, const BvhTopology& topology, const Ray& ray, const RecordedQuery& query);

/// Infers the steps and counts of `trace.events` (see `trace_ray`) and fills
/// `trace.aabb_count` for `trace.ray`.
void infer_steps(const BVH& bvh, const BvhTopology& topology, BvhTrace& trace);

/// The trace's result in a few lines: the answer (or what the traversal threw), the notes,
/// the counts, and the AABB Intersection Count split by what the traversal did.
std::vector<std::string> describe_trace(const BvhTrace& trace);

} // namespace cglib
