// SUBMISSION: fault
// TASK: 2a
// LOSES: all
// CHECK: 15 checks, among them Task2a.NodeBoxIsTheSmallestPaddedBoxOfItsTriangles, Task2a.InnerNodeHoldsExactlyItsChildrensTriangles (exceeded the CPU time limit of 30 s in Task2a.NodeBoxIsTheSmallestPaddedBoxOfItsTriangles)
// WHAT: a hand-written quickselect whose partition loop swaps two centres equal to the pivot forever

// REPLACES: BVH::reorder_triangles_median
int BVH::reorder_triangles_median(int first_triangle_idx, int num_triangles, int split_axis)
{
    // Quickselect (Hoare): partition around a pivot until the median position is in place.
    std::vector<int>& ids = triangle_indices;
    auto key = [&](int i) { return triangle_center(ids[static_cast<size_t>(i)])[split_axis]; };
    const int half = num_triangles / 2;
    const int target = first_triangle_idx + half;
    int lo = first_triangle_idx, hi = first_triangle_idx + num_triangles - 1;
    while (lo < hi) {
        const float pivot = key((lo + hi) / 2);
        int i = lo, j = hi;
        while (i < j) {
            while (key(i) < pivot)
                ++i;
            while (key(j) > pivot)
                --j;
            std::swap(ids[static_cast<size_t>(i)], ids[static_cast<size_t>(j)]);
        }
        // now i == j holds the pivot, smaller centres before it, larger ones after it
        if (i == target)
            break;
        if (target < i)
            hi = i - 1;
        else
            lo = i + 1;
    }
    return half;
}
