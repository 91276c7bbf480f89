// The ray inspector's record of a traversal (see bvh_trace.h). Sections: the recorder ·
// inferring the steps · describing a step · tracing a ray
#include <cglib/rt/bvh_trace.h>

#include <cglib/core/platform.h>

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <type_traits>
#include <utility>

namespace cglib {
namespace {

// printf-style text for the step descriptions.
CGLIB_PRINTF_FORMAT(1, 2) std::string format(const char* pattern, ...)
{
    char buffer[256];
    std::va_list arguments;
    va_start(arguments, pattern);
    const int size = std::vsnprintf(buffer, sizeof buffer, pattern, arguments);
    va_end(arguments);
    return std::string(buffer, size > 0 ? std::min(static_cast<std::size_t>(size), sizeof buffer - 1) : 0);
}

} // namespace

// =========================================================================================
// The recorder
// =========================================================================================

void NodeCounts::add(const NodeCounts& other)
{
    if (box_tests.size() < other.box_tests.size())
        box_tests.resize(other.box_tests.size(), 0);
    if (triangle_tests.size() < other.triangle_tests.size())
        triangle_tests.resize(other.triangle_tests.size(), 0);
    for (std::size_t i = 0; i < other.box_tests.size(); ++i)
        box_tests[i] += other.box_tests[i];
    for (std::size_t i = 0; i < other.triangle_tests.size(); ++i)
        triangle_tests[i] += other.triangle_tests[i];
    total_box_tests += other.total_box_tests;
    total_triangle_tests += other.total_triangle_tests;
    rays += other.rays;
}

TraversalRecorder::TraversalRecorder(const BVH& bvh, Mode mode, std::size_t capacity)
    : m_bvh(bvh)
    , m_mode(mode)
    , m_words(new std::uint64_t[detail::entry_words * std::max<std::size_t>(capacity, 1)])
{
    // The words are left uninitialised: a trace touches only the few pages it writes.
    m_record.words = m_words.get();
    m_record.capacity = std::max<std::size_t>(capacity, 1);
    if (mode == Mode::NodeCounts) {
        m_counts.box_tests.assign(bvh.nodes.size(), 0);
        m_counts.triangle_tests.assign(bvh.nodes.size(), 0);
    }
}

// The index of the node at `address` (a node, or its box: the box is the node's first
// member), or -1 if the address lies outside `nodes`. By integer arithmetic, as pointers
// into different objects must not be subtracted.
int TraversalRecorder::node_of(std::uint64_t address) const
{
    static_assert(offsetof(BVH::Node, aabb) == 0, "a node's box is its first member");
    const auto begin = static_cast<std::uint64_t>(reinterpret_cast<std::uintptr_t>(m_bvh.nodes.data()));
    const std::uint64_t bytes = m_bvh.nodes.size() * sizeof(BVH::Node);
    if (address < begin || address - begin >= bytes || (address - begin) % sizeof(BVH::Node) != 0)
        return -1;
    return static_cast<int>((address - begin) / sizeof(BVH::Node));
}

void TraversalRecorder::box_test(const AABB& box, float tmin, float tmax, bool hit, float t_entry)
{
    detail::record_box_test(m_record, &box, tmin, tmax, hit, t_entry);
}

void TraversalRecorder::leaf_test(const BVH::Node& leaf, bool found, const Intersection& best)
{
    detail::record_leaf_test(m_record, leaf, found, best);
}

namespace {

float bits_float(std::uint64_t bits)
{
    const auto b = static_cast<std::uint32_t>(bits);
    float value = 0.0f;
    std::memcpy(&value, &b, sizeof value);
    return value;
}

} // namespace

// An entry: [0] the address of the box or the leaf; a box test: [1] tmin | tmax << 32,
// [2] t_entry | (hit | kind << 1) << 32, [3..5] the box's bytes; a
// leaf test: [1] triangle_idx | num_triangles << 32, [2] (found | kind << 1) << 32,
// [3] best t | best triangle << 32.
TraceEvent TraversalRecorder::decode(const std::uint64_t* entry) const
{
    TraceEvent event;
    const std::uint64_t flags = entry[2] >> 32;
    event.node = node_of(entry[0]);
    event.hit = (flags & 1) != 0;
    if ((flags >> 1) == detail::leaf_entry) {
        event.kind = TraceEvent::Kind::LeafTest;
        event.triangle_idx = static_cast<int>(static_cast<std::uint32_t>(entry[1]));
        event.num_triangles = static_cast<int>(static_cast<std::uint32_t>(entry[1] >> 32));
        event.best.t = bits_float(entry[3]);
        event.best.triangle = static_cast<int>(static_cast<std::uint32_t>(entry[3] >> 32));
        return event;
    }
    event.kind = TraceEvent::Kind::BoxTest;
    event.tmin = bits_float(entry[1]);
    event.tmax = bits_float(entry[1] >> 32);
    event.t_entry = bits_float(entry[2]);
    // The box as tested, to match a copy (whose address is none of the nodes'): its bytes.
    static_assert(sizeof(AABB) == 3 * sizeof(std::uint64_t) && std::is_trivially_copyable_v<AABB>,
        "the hook copies a box as 24 bytes");
    std::memcpy(static_cast<void*>(&event.box), entry + 3, sizeof(AABB));
    return event;
}

std::vector<TraceEvent> TraversalRecorder::events() const
{
    const std::uint64_t kept = std::min(m_record.count, m_record.capacity);
    std::vector<TraceEvent> events;
    events.reserve(static_cast<std::size_t>(kept));
    for (std::uint64_t i = 0; i < kept; ++i)
        events.push_back(decode(m_record.words + detail::entry_words * i));
    return events;
}

std::uint64_t TraversalRecorder::dropped() const
{
    return m_record.count > m_record.capacity ? m_record.count - m_record.capacity : 0;
}

void TraversalRecorder::finish_ray()
{
    if (m_mode != Mode::NodeCounts)
        return;
    ++m_counts.rays;
    const std::uint64_t kept = std::min(m_record.count, m_record.capacity);
    for (std::uint64_t i = 0; i < kept; ++i) {
        const std::uint64_t* entry = m_record.words + detail::entry_words * i;
        const int node = node_of(entry[0]);
        if (((entry[2] >> 33) & 1) == detail::leaf_entry) {
            const auto tests = static_cast<std::uint64_t>(entry[1] >> 32);
            m_counts.total_triangle_tests += tests;
            if (node >= 0)
                m_counts.triangle_tests[static_cast<std::size_t>(node)] += tests;
        } else {
            ++m_counts.total_box_tests;
            if (node >= 0)
                ++m_counts.box_tests[static_cast<std::size_t>(node)];
        }
    }
    m_record.count = 0;
}

RecorderScope::RecorderScope(TraversalRecorder& recorder)
    : m_previous(detail::thread_record)
{
    detail::thread_record = &recorder.record();
}

RecorderScope::~RecorderScope()
{
    detail::thread_record = m_previous;
}

namespace detail {

void record_leaf_test(TraversalRecord& record, const BVH::Node& leaf, bool found, const Intersection& best)
{
    const std::uint64_t n = record.count;
    if (n < record.capacity) {
        std::uint64_t* w = record.words + entry_words * n;
        w[0] = reinterpret_cast<std::uintptr_t>(&leaf);
        w[1] = static_cast<std::uint32_t>(leaf.triangle_idx)
            | std::uint64_t(static_cast<std::uint32_t>(std::max(leaf.num_triangles, 0))) << 32;
        w[2] = (std::uint64_t(found) | leaf_entry << 1) << 32;
        w[3] = float_bits(best.t) | std::uint64_t(static_cast<std::uint32_t>(best.triangle)) << 32;
    }
    record.count = n + 1;
}

} // namespace detail

// =========================================================================================
// Inferring the steps (the method is described at trace_ray in bvh_trace.h)
// =========================================================================================

namespace {

constexpr float no_distance = std::numeric_limits<float>::quiet_NaN();

bool same_box(const AABB& a, const AABB& b)
{
    return a.min == b.min && a.max == b.max;
}

class StepInference
{
public:
    StepInference(const BVH& bvh, const BvhTopology& topology, BvhTrace& trace)
        : m_bvh(bvh)
        , m_topology(topology)
        , m_trace(trace)
        , m_entered(bvh.nodes.size(), 0)
        , m_tested(bvh.nodes.size(), 0)
    {
    }

    void run()
    {
        for (const TraceEvent& event : m_trace.events) {
            if (event.kind == TraceEvent::Kind::BoxTest)
                box_test(event);
            else
                leaf_test(event);
        }
        unwind_to(-1);
        count_aabb_parts();
    }

private:
    // An entered node on the current path, with what happened inside it on this visit.
    struct Visit {
        int node = -1;
        BoxResult left, right; // the latest tests of its children's boxes
        bool left_entered = false, right_entered = false;
        int first = -1;
        bool children_told = false; // its Children step is in the list
    };

    const BVH::Node& node(int index) const { return m_bvh.nodes[static_cast<std::size_t>(index)]; }
    int parent(int index) const { return m_topology.parent[static_cast<std::size_t>(index)]; }

    void emit(TraceStep step)
    {
        step.depth = step.node >= 0 ? m_topology.depth[static_cast<std::size_t>(step.node)] : 0;
        step.best_t = m_best_t;
        step.best_triangle = m_best_triangle;
        m_trace.steps.push_back(step);
    }

    // A box that is not at its place in `nodes` (a copy): the child of the current node or
    // the root with exactly that box.
    int match_box(const AABB& box) const
    {
        if (!m_path.empty()) {
            const BVH::Node& current = node(m_path.back().node);
            for (const int child : { current.left, current.right })
                if (child >= 0 && same_box(node(child).aabb, box))
                    return child;
        }
        if (!m_bvh.nodes.empty() && same_box(m_bvh.nodes[0].aabb, box))
            return 0;
        return -1;
    }

    // A leaf passed as a copy: the leaf with that triangle range.
    int match_leaf(const TraceEvent& event) const
    {
        if (event.triangle_idx < 0
            || static_cast<std::size_t>(event.triangle_idx) >= m_topology.leaf_of_position.size())
            return -1;
        const int leaf = m_topology.leaf_of_position[static_cast<std::size_t>(event.triangle_idx)];
        if (leaf >= 0 && node(leaf).triangle_idx == event.triangle_idx
            && node(leaf).num_triangles == event.num_triangles)
            return leaf;
        return -1;
    }

    void box_test(const TraceEvent& event)
    {
        ++m_trace.counts.box_tests;
        m_trace.counts.boxes_hit += event.hit ? 1 : 0;
        const int tested = event.node >= 0 ? event.node : match_box(event.box);
        const BoxResult result { true, event.hit, event.hit ? event.t_entry : no_distance };
        if (tested < 0) {
            ++m_trace.counts.unknown_boxes;
            TraceStep step;
            step.kind = TraceStepKind::Unknown;
            step.box = result;
            emit(step);
            return;
        }
        m_tested[static_cast<std::size_t>(tested)] = 1;
        // A box is tested in its parent's context: the sheet tests children at their parent.
        const int context = parent(tested);
        unwind_to(context);
        if (context < 0) {
            m_root_test = result;
            TraceStep step;
            step.kind = TraceStepKind::RootTest;
            step.node = tested;
            step.box = result;
            emit(step);
            return;
        }
        descend_to(context);
        Visit& visit = m_path.back();
        (node(context).left == tested ? visit.left : visit.right) = result;
    }

    void leaf_test(const TraceEvent& event)
    {
        const int leaf = event.node >= 0 ? event.node : match_leaf(event);
        ++m_trace.counts.leaves;
        m_trace.counts.triangle_tests += event.num_triangles;
        if (leaf >= 0) {
            unwind_to(leaf);
            descend_to(leaf);
        }
        TraceStep step;
        step.kind = TraceStepKind::Leaf;
        step.node = leaf;
        step.triangle_tests = event.num_triangles;
        emit(step);
        if (event.hit && event.best.t <= m_best_t) {
            m_best_t = event.best.t;
            m_best_triangle = event.best.triangle;
            TraceStep hit;
            hit.kind = TraceStepKind::Hit;
            hit.node = leaf;
            emit(hit);
        }
    }

    // Leaves the entered nodes that are not ancestors of `context` (-1: all of them).
    void unwind_to(int context)
    {
        while (!m_path.empty() && !(context >= 0 && m_topology.is_ancestor_or_self(m_path.back().node, context)))
            leave();
    }

    // Enters the nodes from the end of the path down to `context`.
    void descend_to(int context)
    {
        const int end = m_path.empty() ? -1 : m_path.back().node;
        std::vector<int> chain;
        for (int n = context; n >= 0 && n != end; n = parent(n))
            chain.push_back(n);
        for (auto it = chain.rbegin(); it != chain.rend(); ++it)
            enter(*it);
    }

    void enter(int index)
    {
        TraceStep step;
        step.kind = TraceStepKind::Enter;
        step.node = index;
        if (!m_path.empty()) {
            Visit& visit = m_path.back();
            const bool is_left = node(visit.node).left == index;
            const BoxResult& test = is_left ? visit.left : visit.right;
            if (test.tested && test.hit)
                step.t_entry = test.t_entry;
            (is_left ? visit.left_entered : visit.right_entered) = true;
            if (visit.first < 0) {
                visit.first = index;
                tell_children(visit);
            }
        } else if (m_root_test.tested && m_root_test.hit) {
            step.t_entry = m_root_test.t_entry;
        }
        m_entered[static_cast<std::size_t>(index)] = 1;
        ++m_trace.counts.nodes_entered;
        emit(step);
        Visit visit;
        visit.node = index;
        m_path.push_back(visit);
    }

    void tell_children(Visit& visit)
    {
        if (visit.children_told)
            return;
        visit.children_told = true;
        TraceStep step;
        step.kind = TraceStepKind::Children;
        step.node = visit.node;
        step.left = visit.left;
        step.right = visit.right;
        step.first = visit.first;
        emit(step);
    }

    void leave()
    {
        Visit visit = m_path.back();
        m_path.pop_back();
        const BVH::Node& n = node(visit.node);
        if (n.left < 0)
            return;
        tell_children(visit);
        const std::pair<int, const BoxResult*> children[] = { { n.left, &visit.left }, { n.right, &visit.right } };
        for (const auto& [child, test] : children) {
            const bool entered = child == n.left ? visit.left_entered : visit.right_entered;
            if (!test->tested || !test->hit || entered)
                continue;
            TraceStep step;
            step.kind = TraceStepKind::Skip;
            step.node = child;
            step.t_entry = test->t_entry;
            step.behind_hit = test->t_entry > m_best_t;
            ++m_trace.counts.skipped;
            emit(step);
        }
    }

    // The AABB Intersection Count view's number for the ray: every node's box over the
    // ray's whole interval, split by what the traversal did with it.
    void count_aabb_parts()
    {
        AabbCountParts& parts = m_trace.aabb_count;
        const Ray& ray = m_trace.ray;
        const RaySlabs slabs(ray);
        for (std::size_t i = 0; i < m_bvh.nodes.size(); ++i) {
            float t = 0.0f;
            if (!m_bvh.nodes[i].aabb.intersect(slabs, ray.tmin, ray.tmax, &t))
                continue;
            ++parts.total;
            if (m_entered[i])
                ++parts.entered;
            else if (m_tested[i])
                ++parts.passed;
            else
                ++parts.untested;
        }
    }

    const BVH& m_bvh;
    const BvhTopology& m_topology;
    BvhTrace& m_trace;
    std::vector<Visit> m_path;
    BoxResult m_root_test;
    std::vector<char> m_entered, m_tested;
    float m_best_t = std::numeric_limits<float>::infinity();
    int m_best_triangle = -1;
};

} // namespace

void infer_steps(const BVH& bvh, const BvhTopology& topology, BvhTrace& trace)
{
    trace.steps.clear();
    trace.counts = {};
    trace.aabb_count = {};
    StepInference(bvh, topology, trace).run();
}

// =========================================================================================
// Describing a step
// =========================================================================================

namespace {

std::string distance(float t)
{
    return std::isnan(t) ? std::string("?") : format("%.4g", double(t));
}

std::string child_text(int child, const BoxResult& test)
{
    if (!test.tested)
        return format("%d not tested", child);
    if (!test.hit)
        return format("%d missed", child);
    return format("%d hit at t %s", child, distance(test.t_entry).c_str());
}

} // namespace

std::string describe_step(const TraceStep& step, const BVH& bvh)
{
    switch (step.kind) {
    case TraceStepKind::RootTest:
        return step.box.hit ? "root box hit, entry at t " + distance(step.box.t_entry) : "root box missed: no hit";
    case TraceStepKind::Enter:
        return format("enter node %d (depth %d), ", step.node, step.depth)
            + (std::isnan(step.t_entry) ? std::string("its box not tested") : "entry at t " + distance(step.t_entry));
    case TraceStepKind::Children: {
        const BVH::Node& node = bvh.nodes.at(static_cast<std::size_t>(step.node));
        std::string text = format("node %d: ", step.node);
        if (step.left.hit && step.right.hit) {
            const bool left_nearer = step.left.t_entry <= step.right.t_entry;
            text
                += "both children hit, " + child_text(node.left, step.left) + ", " + child_text(node.right, step.right);
            if (step.first >= 0) {
                const bool first_nearer = (step.first == node.left) == left_nearer;
                text += format("; %d first", step.first) + (first_nearer ? " (the nearer)" : " (the farther!)");
            }
            return text;
        }
        text += child_text(node.left, step.left) + ", " + child_text(node.right, step.right);
        if (step.first >= 0 && step.first == (step.left.hit ? node.left : node.right))
            text += format("; into %d", step.first);
        else if (step.first >= 0)
            text += format("; entered %d although its box was not hit!", step.first);
        return text;
    }
    case TraceStepKind::Leaf:
        if (step.node < 0)
            return format("leaf (a copy, no node's range): %d triangle tests", step.triangle_tests);
        return format(
            "leaf %d: %d triangle test%s", step.node, step.triangle_tests, step.triangle_tests == 1 ? "" : "s");
    case TraceStepKind::Hit:
        return format("nearer hit: triangle %d at t ", step.best_triangle) + distance(step.best_t);
    case TraceStepKind::Skip:
        if (step.behind_hit)
            return format("skip node %d: its box begins at t %s, behind the hit at t %s", step.node,
                distance(step.t_entry).c_str(), distance(step.best_t).c_str());
        return format("node %d was hit at t %s but never entered, though the nearest hit is at t %s!", step.node,
            distance(step.t_entry).c_str(), std::isinf(step.best_t) ? "infinity" : distance(step.best_t).c_str());
    case TraceStepKind::Unknown:
        return std::string("a box that is no node's (a copy?) ")
            + (step.box.hit ? "hit at t " + distance(step.box.t_entry) : std::string("missed"));
    }
    return "?";
}

std::vector<std::string> describe_trace(const BvhTrace& trace)
{
    std::vector<std::string> lines;
    if (!trace.error.empty())
        lines.push_back("the traversal threw: " + trace.error);
    else if (trace.hit)
        lines.push_back(format("hit: triangle %d at t ", trace.nearest.triangle) + distance(trace.nearest.t));
    else
        lines.push_back("no hit");
    for (const std::string& note : trace.notes)
        lines.push_back("note: " + note);
    const TraceCounts& c = trace.counts;
    lines.push_back(format("%d nodes entered, %d box tests (%d hit), %d leaves with %d triangle tests, %d skipped",
        c.nodes_entered, c.box_tests, c.boxes_hit, c.leaves, c.triangle_tests, c.skipped));
    if (c.unknown_boxes > 0)
        lines.push_back(format("%d box tests of boxes that are no node's", c.unknown_boxes));
    const AabbCountParts& a = trace.aabb_count;
    lines.push_back(format("AABB Intersection Count: %d = %d entered + %d tested, not entered + %d never tested",
        a.total, a.entered, a.passed, a.untested));
    return lines;
}

// =========================================================================================
// Tracing a ray
// =========================================================================================

BvhTrace trace_ray(const BVH& bvh, const BvhTopology& topology, const Ray& ray, const RecordedQuery& query)
{
    BvhTrace trace;
    trace.ray = ray;
    TraversalRecorder recorder(bvh, TraversalRecorder::Mode::Events);
    try {
        const RecorderScope scope(recorder);
        Intersection isect;
        trace.hit = query(recorder, &isect);
        if (trace.hit)
            trace.nearest = isect;
    } catch (const std::exception& error) {
        trace.error = error.what();
    }
    trace.events = recorder.events();
    trace.dropped = recorder.dropped();
    infer_steps(bvh, topology, trace);

    if (trace.dropped > 0)
        trace.notes.push_back(format("the traversal made %llu tests more than the %zu recorded",
            static_cast<unsigned long long>(trace.dropped), trace.events.size()));
    if (!trace.error.empty())
        return trace;
    if (trace.counts.box_tests == 0 && trace.counts.leaves > 0 && bvh.nodes.size() > 1)
        trace.notes.push_back("no box test was recorded: the inspector sees those made with "
                              "AABB::intersect(const Ray&, ...), not with the RaySlabs overload");
    if (trace.events.empty() && !bvh.nodes.empty())
        trace.notes.push_back("the traversal made no box test and no leaf test");
    const bool leaves_found = trace.counts.leaves > 0 && !trace.steps.empty() && trace.steps.back().best_triangle >= 0;
    const int leaf_triangle = trace.steps.empty() ? -1 : trace.steps.back().best_triangle;
    if (trace.hit != leaves_found || (trace.hit && trace.nearest.triangle != leaf_triangle))
        trace.notes.push_back(format("the query answered %s, the leaf tests found %s",
            trace.hit ? format("triangle %d", trace.nearest.triangle).c_str() : "no hit",
            leaves_found ? format("triangle %d", leaf_triangle).c_str() : "none"));
    return trace;
}

} // namespace cglib
