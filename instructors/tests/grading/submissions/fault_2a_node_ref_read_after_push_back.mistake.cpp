// SUBMISSION: fault
// TASK: 2a
// LOSES: all
// CHECK: 15 checks, among them Task2a.NodeBoxIsTheSmallestPaddedBoxOfItsTriangles, Task2a.InnerNodeHoldsExactlyItsChildrensTriangles (crashed: AddressSanitizer found a heap-use-after-free in Task2a.NodeBoxIsTheSmallestPaddedBoxOfItsTriangles)
// WHAT: a Node& to the current node is kept across nodes.push_back and read after it (the right child's range, the child indices)

// REPLACES: BVH::build_bvh
void BVH::build_bvh(int node_idx, int depth)
{
    Node& node = nodes[static_cast<size_t>(node_idx)];

    AABB box;
    for (int i = node.triangle_idx; i < node.triangle_idx + node.num_triangles; ++i)
        box.extend(triangle_aabb(triangle_indices[static_cast<size_t>(i)]));
    node.aabb = box;
    if (node.num_triangles <= MAX_TRIANGLES_IN_LEAF)
        return;

    const int left_count = reorder_triangles_median(node.triangle_idx, node.num_triangles, depth % 3);
    node.left = static_cast<int>(nodes.size());
    node.right = node.left + 1;
    Node left;
    left.triangle_idx = node.triangle_idx;
    left.num_triangles = left_count;
    nodes.push_back(left);
    Node right;
    right.triangle_idx = node.triangle_idx + left_count;
    right.num_triangles = node.num_triangles - left_count;
    const int left_idx = node.left, right_idx = node.right;
    nodes.push_back(right);

    build_bvh(left_idx, depth + 1);
    build_bvh(right_idx, depth + 1);
}
