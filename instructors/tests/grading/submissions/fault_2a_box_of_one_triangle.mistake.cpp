// SUBMISSION: fault
// TASK: 2a
// LOSES: 1.125
// CHECK: Task2a.NodeBoxIsTheSmallestPaddedBoxOfItsTriangles, Grade2a.HallTreeKeepsEveryInvariant, Grade2a.NodeReferencesSurvivePushBack
// WHAT: the node box is assigned (box = triangle_aabb(t)) in the loop instead of extended, so it is the last triangle's box

// REPLACES: BVH::build_bvh
void BVH::build_bvh(int node_idx, int depth)
{
    // Copies, not references: push_back below may move the nodes in memory.
    const int first = nodes[static_cast<size_t>(node_idx)].triangle_idx;
    const int count = nodes[static_cast<size_t>(node_idx)].num_triangles;

    AABB box;
    for (int i = first; i < first + count; ++i)
        box = triangle_aabb(triangle_indices[static_cast<size_t>(i)]);
    nodes[static_cast<size_t>(node_idx)].aabb = box;
    if (count <= MAX_TRIANGLES_IN_LEAF)
        return;

    const int left_count = reorder_triangles_median(first, count, depth % 3);
    Node left, right;
    left.triangle_idx = first;
    left.num_triangles = left_count;
    right.triangle_idx = first + left_count;
    right.num_triangles = count - left_count;
    const int left_idx = static_cast<int>(nodes.size());
    nodes.push_back(left);
    nodes.push_back(right);
    nodes[static_cast<size_t>(node_idx)].left = left_idx;
    nodes[static_cast<size_t>(node_idx)].right = left_idx + 1;

    build_bvh(left_idx, depth + 1);
    build_bvh(left_idx + 1, depth + 1);
}
