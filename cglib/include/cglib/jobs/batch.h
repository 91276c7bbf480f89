/// \file
/// What the batch jobs of `cg` share: the images they make, written all or nothing, and the
/// report through which they tell the user what they did.
///
/// The job layer (`cglib/jobs/`) holds each task's settings, defaults, inputs and checks,
/// and each job's budget (work_limit.h) and stop on Ctrl-C (interrupt.h), used alike by
/// `cg`'s batch mode and the viewer's scenes. It calls the sheet's functions
/// (04_bvh/exercise_04.cpp), so a program links it together with one exercise library: the
/// reference solution, the students' skeleton or a submission.
#pragma once

#include <cglib/core/image.h>
#include <cglib/core/platform.h>
#include <cglib/core/progress.h>
#include <cglib/jobs/interrupt.h>
#include <cglib/jobs/work_limit.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace cglib::jobs {

/// An image a batch job made, to be written as `file_name` into the output folder; or, if
/// `text` is set, a text file (then `image` is not used).
struct Output {
    std::string file_name;
    Image image;
    std::optional<std::string> text;

    Output() = default;
    Output(std::string name, Image picture)
        : file_name(std::move(name))
        , image(std::move(picture))
    {
    }
    /// A text file `name` holding `contents`.
    static Output text_file(std::string name, std::string contents)
    {
        Output output;
        output.file_name = std::move(name);
        output.text = std::move(contents);
        return output;
    }
};

/// Where a batch job reports. The job layer never prints; `cg` shows these lines on stdout
/// and the progress on stderr.
class Report
{
public:
    virtual ~Report() = default;
    /// One line of the job's report, without a newline.
    virtual void line(const std::string& text) = 0;
    /// A long step (`what`, e.g. "Shaded") has made progress. Called from worker threads,
    /// possibly at once.
    virtual void progress(const std::string& what, const ProgressReporter& progress)
    {
        (void)what;
        (void)progress;
    }
    /// The long step `what` has ended.
    virtual void step_done(const std::string& what, const ProgressReporter& progress)
    {
        (void)what;
        (void)progress;
    }
};

/// A `Report` that drops everything (for callers that only want the outputs).
class SilentReport final : public Report
{
public:
    void line(const std::string&) override { }
};

/// Writes every output into `folder` (created if missing) or none: all are first saved into
/// a staging folder inside it, and only when each has been written are they renamed into
/// place; if a rename fails, the files already placed by this call are removed again.
/// Staging folders that killed runs left in `folder` are removed first (only those whose
/// process no longer runs).
/// Throws `std::runtime_error` naming the folder or file and the problem, and `Interrupted`
/// (writing nothing) once SIGINT has arrived (see interrupt.h).
void write_outputs(const std::string& folder, const std::vector<Output>& outputs);

/// Throws `std::runtime_error`, one line naming `folder`, if `write_outputs` could not
/// write there: it, or the nearest part of its path that exists, is not a folder, or no
/// folder can be made in it. Leaves nothing behind, so that a batch run can check its
/// output folder before any work.
void check_output_folder(const std::string& folder);

/// "%.2f"-style formatting for report lines: `format("%d triangles", n)`.
std::string format(const char* pattern, ...) CGLIB_PRINTF_FORMAT(1, 2);

} // namespace cglib::jobs
