// Grading a batch (instructors only): several submissions at once, each in a job of its
// own with the same limits, and a cache that grades again only what changed.
#pragma once

#include "grading.h"

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace grade {

struct BatchSettings {
    /// How many submissions are graded at once; each job runs one program at a time.
    int jobs = 1;
    /// Where results are kept by content, empty for none: a submission whose bytes and
    /// grading build (grader, recipe, the objects and libraries it links, the limits) were
    /// graded before is not graded again.
    std::filesystem::path cache_dir;
    /// The grader's own program, part of the build a result depends on.
    std::filesystem::path grader;
};

/// How many jobs fit this machine: one per core this process may run on, but no more than
/// its memory holds at `memory_per_job` bytes each (at least one).
int default_jobs(std::size_t memory_per_job);

/// Grades `files` as grade_submission does, `batch.jobs` at a time; the results are in the
/// order of `files`, whatever the order they finish in. Throws std::runtime_error when the
/// grader cannot work (as grade_submission) or the cache cannot be written.
std::vector<SubmissionResult> grade_batch(const std::vector<std::string>& files, const GradeSettings& settings,
    const std::vector<Check>& checks, const BatchSettings& batch);

} // namespace grade
