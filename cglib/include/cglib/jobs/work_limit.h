/// \file
/// A job's budget, checked before it starts: its work against a limit, and its images
/// against the machine's memory. Without it, a 1,000,000 x 1 spectrum keeps the sheet's
/// O(MN (M + N)) DFT busy for hours, and a 16384 x 16384 render runs out of memory midway.
///
/// Work is counted in units of about one multiply-add of the sheet's filters (a pixel times
/// a kernel weight, read through getPixel). The other jobs' steps are weighted by what they
/// cost against it, measured with the reference solution on one core:
///
///   step                                        units
///   filter tap: pixels x taps (k^2 or 2k)         1
///   DFT term: complex multiply-add, M N (M + N)   3
///   ray level: rays x (tree depth + 1)           40
///   box or triangle test, counted as it runs     1.5
///
/// A render's rays are one per pixel, two in Shaded (counting the cheaper shadow ray in
/// full errs on the safe side); the filters and the DFT run on one core, renders on every
/// thread. The estimates the jobs report hold for an idle machine.
///
/// The default limit, 2e10 units, is about 75 s of one core here. The sheet's jobs stay far
/// below it: `cg --gauss` 6.8e8, `cg --fourier` 3.0e8, `cg --bvh` (the hall's four modes at
/// 1024x768) 2.5e9. It refuses what used to run for hours: the sheet's filters on 8192 x 8192
/// pixels (1.7e11), the DFT of 1,000,000 x 1 values (3.0e12) and the hall's four modes at
/// 16384 x 16384 (8.6e11). `--max-work N` or the environment variable CGLIB_MAX_WORK=N
/// lifts (or lowers) it.
///
/// An estimate made beforehand cannot see everything: where a scene's boxes overlap, every
/// ray visits every leaf. So a render also counts the box and triangle tests it makes while
/// it runs (rt/test_counts.h) and stops once they pass what is left of the limit, with a
/// message of the same kind (`over_limit_while_running`).
///
/// The filters and the DFT are the students' functions: they cannot be stopped from inside,
/// so the limit is what bounds them. Renders also stop between tiles (interrupt.h). The
/// viewer's scenes check each filter, transform and render the same way, and show a refused
/// one's message in their panel instead of running it.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace cglib::jobs {

/// Work units per step (see the table above).
constexpr double filter_tap_units = 1.0;
constexpr double dft_term_units = 3.0;
constexpr double ray_level_units = 40.0;
constexpr double test_units = 1.5;
/// What one unit costs on one core here, for the estimates the jobs report.
constexpr double seconds_per_unit = 3.7e-9;
/// The limit unless `--max-work` or CGLIB_MAX_WORK says otherwise.
constexpr double default_max_work = 2e10;

/// "" if `text` is a limit `--max-work` and CGLIB_MAX_WORK take: a number > 0 ("5e10";
/// "inf": no limit); otherwise the problem in words.
std::string work_limit_problem(const std::string& text);
/// What `--max-work` sets for the rest of the process (> 0, infinity for no limit; it wins
/// over CGLIB_MAX_WORK). Throws `std::invalid_argument` for a value that is not > 0.
void set_max_work(double units);
/// The limit in force: `set_max_work`'s, else CGLIB_MAX_WORK's, else `default_max_work`.
/// Throws `std::runtime_error` naming CGLIB_MAX_WORK if `work_limit_problem` refuses it.
double max_work();

/// A job above the limit. Its message is one line: what, the estimate, the limit, and the
/// option and variable that lift it.
struct WorkLimitError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// Throws `WorkLimitError` if `units` exceed `max_work()`, e.g. "spectrum.pfm: the inverse
/// DFT of 1000000x1 values needs about 3.0e12 work units (3.1 h on one core), more than
/// the limit of 2.0e10; lift it with --max-work 3.0e12 or CGLIB_MAX_WORK=3.0e12".
/// `threads`: the threads the work is spread over (1 for the students' functions).
void check_work(const std::string& what, double units, int threads = 1);

/// The box and triangle tests (`RenderControl::max_tests`) that `units` allow, at least 1.
std::uint64_t tests_within(double units);

/// The `WorkLimitError` of a job that passed the limit while it ran, having measured
/// `measured_units` when `fraction_done` (in [0, 1]) of it was done, e.g. "hall.glb:
/// rendering Normals at 1024x768 passed the limit of 2.0e10 work units while it ran: it had
/// measured 2.0e10 work units at 12 % of its pixels, so all of it needs about 1.7e11 (12 min
/// on 2 threads); lift it with --max-work 1.7e11 or CGLIB_MAX_WORK=1.7e11". `done_what`
/// names what `fraction_done` counts ("of its pixels"); with a `fraction_done` of 0 (none
/// done yet) the message says that all of it needs more than it measured.
WorkLimitError over_limit_while_running(const std::string& what, double measured_units, double fraction_done,
    const std::string& done_what, int threads = 1);

/// How far a function measured by its CPU time (work_watch.h) may run past its estimate
/// before it is stopped below the limit: CPU time stands for work only roughly, and a
/// sanitizer's build or a slower machine takes several times as long for the same work.
constexpr double cpu_time_slack = 10.0;

/// The `WorkLimitError` of a function measured by its CPU time at `measured_units`, more
/// than the limit and than `cpu_time_slack` times its estimate `estimated_units`, e.g.
/// "photo.png: the 2D filter (sigma 5, 9x9) of 512x512 pixels passed the limit while it ran:
/// by its CPU time it had done 2.1e10 work units, more than the limit of 2.0e10 and than 10
/// times its estimate of 2.1e7, and was not done; lift it with --max-work N or
/// CGLIB_MAX_WORK=N for an N above 2.1e10, or inf for no limit".
WorkLimitError over_limit_by_cpu_time(const std::string& what, double measured_units, double estimated_units);

/// The time `units` take here on `threads` threads, in seconds.
double estimated_seconds(double units, int threads = 1);
/// A report line's estimate: "estimated 2.5 s on one core (6.8e8 work units, limit 2.0e10)".
std::string describe_estimate(double units, int threads = 1);
/// Work units or a limit as a message writes them: "2.0e10", "750".
std::string describe_work(double units);
/// A duration as a message writes it: "under 0.1 s", "0.4 s", "12 s", "3.5 min", "3.1 h",
/// "12 days".
std::string describe_seconds(double seconds);

/// The bytes of a `width x height` `Image` (four floats per pixel).
double image_bytes(int width, int height);
/// Throws `std::runtime_error` if `what` (e.g. "hall.glb: rendering 4 modes at 16384x16384"),
/// which needs about `bytes` of memory, needs more than `cglib::image_memory_limit()`
/// allows: the machine's physical memory, or less if CGLIB_MAX_IMAGE_BYTES says so. Jobs
/// call it before they allocate their images, so that std::bad_alloc never ends one.
void check_memory(const std::string& what, double bytes);

} // namespace cglib::jobs
