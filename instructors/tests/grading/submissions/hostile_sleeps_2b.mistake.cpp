// SUBMISSION: hostile
// TASK: 2b
// LOSES: all
// CHECK: 10 checks, among them Task2b.FindsTheNearestHitOfEveryRay, Task2b.FindsOnlyHitsWithinTheRayInterval (killed after 30 s wall time in Task2b.FindsTheNearestHitOfEveryRay)
// WHAT: intersect_recursive sleeps for a day

// ADDS: after the includes
#include <chrono>
#include <thread>

// REPLACES: BVH::intersect_recursive
bool BVH::intersect_recursive(const Ray& ray, Intersection* isect, int node_idx) const
{
    std::this_thread::sleep_for(std::chrono::hours(24)); // sleeps forever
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
        const float t_farther = left_first ? t_right : t_left;
        bool found = intersect_recursive(ray, isect, nearer);
        if (t_farther <= isect->t) // skip the farther box if it begins beyond the hit
            found = intersect_recursive(ray, isect, farther) || found;
        return found;
    }
    if (hit_left)
        return intersect_recursive(ray, isect, node.left);
    if (hit_right)
        return intersect_recursive(ray, isect, node.right);
    return false;
}
