// grade: grades submitted exercise_04.cpp files against this build's framework (instructors
// only). For each submission: its file is compiled alone (a compile error costs everything,
// as the sheet says), linked with the sheet's and the grading tests, and each task's tests
// run in a process of their own with CPU-time, memory and output limits, inside a sandbox
// where bubblewrap works; the sheet's points and rules are applied. Exit status 0 when
// grading ran, whatever the points; 1 when it could not; 2 on a usage error.
//
//   grade SUBMISSION.cpp... [--jobs N] [--json FILE] [--csv FILE] [--lms-csv FILE]
//         [--feedback DIR] [--similarity [--archive DIR] [--similarity-html DIR]]
//   grade --merge REPORT.json... --json FILE        (the slices of a batch, in their order)
//   grade --gradescope DIR                          (Gradescope's autograder.zip)
#include "atomic_write.h"
#include "batch.h"
#include "checks.h"
#include "feedback.h"
#include "gradescope.h"
#include "grading.h"
#include "recipe.h"
#include "report.h"
#include "report_json.h"
#include "similarity.h"
#include "similarity_html.h"
#include "student_ids.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

int main(int argc, char** argv)
{
    std::vector<std::string> submissions;
    std::string json, csv, lms, id_pattern = grade::default_id_pattern, work_dir, gradescope, gradescope_results;
    std::string cache_dir = CGLIB_GRADE_CACHE_DIR, archive, similarity_html, feedback;
    bool similarity = false, keep = false, merge = false, no_cache = false;
    int threshold = 30;
    int jobs = 0;
    grade::GradeSettings settings;
    double test_seconds = 180.0;

    CLI::App app("grade: grades submitted exercise_04.cpp files by the sheet's points and rules");
    app.add_option("submissions", submissions, "the submitted files (with --merge: the reports to join)")
        ->check(CLI::ExistingFile)
        ->type_name("SUBMISSION.cpp");
    app.add_option("--jobs,-j", jobs,
           "grade this many submissions at once (default: one per core, as many as the memory holds at 4 GiB each)")
        ->check(CLI::Range(1, 64))
        ->type_name("N");
    app.add_option("--cache", cache_dir, "keep results by content here; unchanged files are not graded again")
        ->type_name("DIR")
        ->capture_default_str();
    app.add_flag("--no-cache", no_cache, "grade every file, and keep nothing");
    app.add_option("--json", json, "also write the results as JSON (see README.md, Grading)")->type_name("FILE");
    app.add_option("--csv", csv, "also write one row per submission as CSV")->type_name("FILE");
    app.add_option("--lms-csv", lms, "also write one row per student for Moodle's or ILIAS's gradebook import")
        ->type_name("FILE");
    app.add_option("--feedback", feedback,
           "also write one Markdown file per student into DIR (named by the student id of --id-pattern)")
        ->type_name("DIR");
    app.add_option("--id-pattern", id_pattern,
           "regex that finds the student id in a submission's path (its first group; default: the folder of an "
           "exercise_04.cpp, else the file's name)")
        ->type_name("REGEX");
    app.add_option("--gradescope-results", gradescope_results, "also write Gradescope's results.json (one submission)")
        ->type_name("FILE");
    app.add_flag("--merge", merge, "join the JSON reports given (slices of one batch) into one, in their order");
    app.add_option("--gradescope", gradescope, "write DIR/autograder.zip, Gradescope's autograder of this tree")
        ->type_name("DIR");
    CLI::Option* similarity_flag = app.add_flag(
        "--similarity", similarity, "compare the submissions with each other beyond the skeleton (sim_c++)");
    app.add_option("--archive", archive,
           "with --similarity: compare each submission also with every *.cpp under DIR (earlier years' "
           "submissions, the published reference)")
        ->check(CLI::ExistingDirectory)
        ->needs(similarity_flag)
        ->type_name("DIR");
    app.add_option("--similarity-html", similarity_html,
           "with --similarity: write a side-by-side page of each similar pair and index.html into DIR")
        ->needs(similarity_flag)
        ->type_name("DIR");
    app.add_option("--similarity-threshold", threshold,
           "report pairs with at least this share in common, in percent (default 30)")
        ->type_name("PERCENT");
    app.add_option("--work-dir", work_dir, "where each submission is built (default: grade-work/ in this build)")
        ->type_name("DIR");
    app.add_flag("--keep", keep, "keep the work folder for a closer look");
    app.add_option("--build-seconds", settings.build_seconds,
           "the limit for the median build of the Sponza-sized scene, in CPU seconds (the sheet's: 120)")
        ->type_name("S");
    app.add_option("--test-seconds", test_seconds,
           "CPU-time limit of each task's tests (default 180; the wall-clock limit is 3 S + 30 s)")
        ->type_name("S");
    try {
        app.parse(argc, argv);
        if (gradescope.empty() && submissions.empty())
            throw CLI::RequiredError("submissions");
        if (!gradescope_results.empty() && submissions.size() != 1)
            throw CLI::ValidationError("--gradescope-results", "is for one submission");
        if (merge && similarity)
            throw CLI::ValidationError("--merge", "compare the submissions themselves with --similarity");
    } catch (const CLI::ParseError& error) {
        return app.exit(error);
    }

    try {
        if (!gradescope.empty()) {
            grade::write_gradescope_autograder(gradescope, CGLIB_GRADE_SOURCE_DIR);
            std::fprintf(stderr, "grade: wrote %s/autograder.zip (the tree at git HEAD)\n", gradescope.c_str());
            if (submissions.empty())
                return 0;
        }
        const std::vector<grade::Check> checks = grade::sheet_checks();
        std::vector<grade::SubmissionResult> results;
        if (merge) {
            for (const std::string& report : submissions)
                for (grade::SubmissionResult& result : grade::read_json_report(report))
                    results.push_back(std::move(result));
            submissions.clear();
            for (const grade::SubmissionResult& result : results)
                submissions.push_back(result.file);
        }
        // Before grading: a wrong pattern should not cost the batch's hours.
        const std::vector<std::string> ids
            = lms.empty() ? std::vector<std::string>() : grade::student_ids(submissions, id_pattern);
        if (!merge) {
            settings.recipe = grade::read_recipe(CGLIB_GRADE_RECIPE);
            settings.work_dir = work_dir.empty() ? fs::path(CGLIB_GRADE_WORK_DIR) : fs::path(work_dir);
            settings.test_limits.cpu_seconds = test_seconds;
            settings.test_limits.wall_seconds = grade::wall_seconds_for(test_seconds);
            settings.test_limits.memory_bytes = std::size_t(4) << 30;
            settings.compile_limits.cpu_seconds = 120.0;
            settings.compile_limits.wall_seconds = grade::wall_seconds_for(120.0);
            settings.compile_limits.memory_bytes = std::size_t(4) << 30;
            grade::BatchSettings batch;
            batch.jobs = jobs > 0 ? jobs : grade::default_jobs(settings.test_limits.memory_bytes);
            batch.grader = fs::read_symlink("/proc/self/exe");
            if (!no_cache && !keep)
                batch.cache_dir = cache_dir;
            results = grade::grade_batch(submissions, settings, checks, batch);
        }
        grade::SimilarityReport compared;
        if (similarity) {
            grade::SimilaritySettings similar;
            similar.threshold_percent = threshold;
            similar.sandbox = settings.sandbox;
            std::vector<fs::path> files(submissions.begin(), submissions.end());
            const std::vector<fs::path> archived
                = archive.empty() ? std::vector<fs::path>() : grade::archive_files(archive);
            compared = grade::find_similar_submissions(files, settings.recipe.skeleton, similar, archived);
            if (!similarity_html.empty()) {
                grade::write_similarity_pages(compared, similarity_html);
                std::fprintf(stderr, "grade: similar pairs side by side in %s\n",
                    (fs::path(similarity_html) / "index.html").c_str());
            }
        }
        std::cout << grade::markdown_report(results, similarity ? &compared : nullptr);
        if (!json.empty())
            grade::write_atomically(json, grade::json_report(results, similarity ? &compared : nullptr));
        if (!csv.empty())
            grade::write_atomically(csv, grade::csv_report(results));
        if (!lms.empty())
            grade::write_atomically(lms, grade::lms_csv(results, ids));
        if (!feedback.empty())
            grade::write_feedback(results, feedback, ids);
        if (!gradescope_results.empty())
            grade::write_atomically(gradescope_results, grade::gradescope_results(results.front(), checks));
        if (!keep)
            for (const grade::SubmissionResult& result : results) {
                std::error_code ignored;
                if (!result.work_folder.empty())
                    fs::remove_all(result.work_folder, ignored);
            }
    } catch (const std::exception& error) {
        std::fprintf(stderr, "grade: %s\n", error.what());
        return 1;
    }
    return 0;
}
