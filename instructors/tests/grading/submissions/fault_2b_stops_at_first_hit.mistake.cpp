// SUBMISSION: fault
// TASK: 2b
// LOSES: 4.25
// CHECK: 7 checks, among them Task2b.FindsTheNearestHitOfEveryRay, Task2b.FindsOnlyHitsWithinTheRayInterval
// WHAT: after a hit in the nearer child intersect_recursive returns without looking into the farther, overlapping child

// REPLACES: BVH::intersect_recursive
bool BVH::intersect_recursive(const Ray& ray, Intersection* isect, int node_idx) const
{
    const Node& node = nodes[static_cast<size_t>(node_idx)];
    if (node.left == -1) // leaf: given by the framework
        return intersect_leaf(node, ray, isect);

    const float t_max = std::min(ray.tmax, isect->t);
    float t_left = 0.0f, t_right = 0.0f;
    const bool hit_left = nodes[static_cast<size_t>(node.left)].aabb.intersect(ray, ray.tmin, t_max, &t_left);
    const bool hit_right = nodes[static_cast<size_t>(node.right)].aabb.intersect(ray, ray.tmin, t_max, &t_right);
    if (hit_left && hit_right) {
        const bool left_first = t_left <= t_right;
        const int nearer = left_first ? node.left : node.right;
        const int farther = left_first ? node.right : node.left;
        if (intersect_recursive(ray, isect, nearer))
            return true; // found in the nearer child: the farther one lies behind it
        return intersect_recursive(ray, isect, farther);
    }
    if (hit_left)
        return intersect_recursive(ray, isect, node.left);
    if (hit_right)
        return intersect_recursive(ray, isect, node.right);
    return false;
}
