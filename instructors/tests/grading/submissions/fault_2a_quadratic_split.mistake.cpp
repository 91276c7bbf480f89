// SUBMISSION: fault
// TASK: 2a
// LOSES: all
// CHECK: Grade2a.BuildsTheHallInTime (the hall's BVH takes about 50 s, over the fixture's 30 s: by the 2-minute rule no points for 2a)
// WHAT: reorder_triangles_median moves the smallest remaining centre to the front num_triangles/2 times (selection, O(n^2))

// REPLACES: BVH::reorder_triangles_median
int BVH::reorder_triangles_median(int first_triangle_idx, int num_triangles, int split_axis)
{
    const int half = num_triangles / 2;
    const int end = first_triangle_idx + num_triangles;
    // The first half gets the smallest centres: find the smallest of the rest, swap it to the front.
    for (int i = first_triangle_idx; i < first_triangle_idx + half; ++i) {
        int smallest = i;
        for (int j = i + 1; j < end; ++j)
            if (triangle_center(triangle_indices[static_cast<size_t>(j)])[split_axis] <
                triangle_center(triangle_indices[static_cast<size_t>(smallest)])[split_axis])
                smallest = j;
        std::swap(triangle_indices[static_cast<size_t>(i)], triangle_indices[static_cast<size_t>(smallest)]);
    }
    return half;
}
