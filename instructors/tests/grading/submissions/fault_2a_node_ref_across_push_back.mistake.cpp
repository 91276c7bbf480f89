// SUBMISSION: fault
// TASK: 2a
// LOSES: all
// CHECK: 15 checks, among them Task2a.NodeBoxIsTheSmallestPaddedBoxOfItsTriangles, Task2a.InnerNodeHoldsExactlyItsChildrensTriangles (crashed: AddressSanitizer found a heap-use-after-free in Task2a.NodeBoxIsTheSmallestPaddedBoxOfItsTriangles)
// WHAT: a Node& to the current node is kept across nodes.push_back and the child indices are written through it

// REPLACES: BVH::build_bvh
void BVH::build_bvh(int node_idx, int depth)
{
    Node& node = nodes[static_cast<size_t>(node_idx)];
    const int first = node.triangle_idx;
    const int count = node.num_triangles;

    AABB box;
    for (int i = first; i < first + count; ++i)
        box.extend(triangle_aabb(triangle_indices[static_cast<size_t>(i)]));
    node.aabb = box;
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
    node.left = left_idx;
    node.right = left_idx + 1;

    build_bvh(left_idx, depth + 1);
    build_bvh(left_idx + 1, depth + 1);
}
