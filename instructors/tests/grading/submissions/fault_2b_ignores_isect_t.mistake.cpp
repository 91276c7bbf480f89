// SUBMISSION: fault
// TASK: 2b
// LOSES: 1.375
// CHECK: Task2b.SkipsTheFartherChildBehindTheHit, Grade2b.NearerChildFirst
// WHAT: intersect_recursive tests the children's boxes up to ray.tmax and always enters the second child, ignoring isect->t

// REPLACES: BVH::intersect_recursive
bool BVH::intersect_recursive(const Ray& ray, Intersection* isect, int node_idx) const
{
    const Node& node = nodes[static_cast<size_t>(node_idx)];
    if (node.left == -1) // leaf: given by the framework
        return intersect_leaf(node, ray, isect);

    const float t_max = ray.tmax;
    float t_left = 0.0f, t_right = 0.0f;
    const bool hit_left = nodes[static_cast<size_t>(node.left)].aabb.intersect(ray, ray.tmin, t_max, &t_left);
    const bool hit_right = nodes[static_cast<size_t>(node.right)].aabb.intersect(ray, ray.tmin, t_max, &t_right);
    if (hit_left && hit_right) {
        const bool left_first = t_left <= t_right;
        const int nearer = left_first ? node.left : node.right;
        const int farther = left_first ? node.right : node.left;
        bool found = intersect_recursive(ray, isect, nearer);
        found = intersect_recursive(ray, isect, farther) || found;
        return found;
    }
    if (hit_left)
        return intersect_recursive(ray, isect, node.left);
    if (hit_right)
        return intersect_recursive(ray, isect, node.right);
    return false;
}
