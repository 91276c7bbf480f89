// grade: grades submitted exercise_04.cpp files against this build's framework (instructors
// only). For each submission: its file is compiled alone (a compile error costs everything,
// as the sheet says), linked with the sheet's and the grading tests, and each task's tests
// run in a process of their own with CPU-time, memory and output limits, inside a sandbox
// where bubblewrap works; the sheet's points and rules are applied. Exit status 0 when
// grading ran, whatever the points; 1 when it could not; 2 on a usage error.
//
//   grade SUBMISSION.cpp... [--json FILE] [--csv FILE] [--similarity] [--work-dir DIR]
#include "checks.h"
#include "grading.h"
#include "recipe.h"
#include "report.h"
#include "similarity.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

void write_file(const std::string& path, const std::string& text)
{
    const std::string temporary = path + ".tmp";
    {
        std::ofstream out(temporary, std::ios::trunc);
        out << text;
        if (!out)
            throw std::runtime_error(path + ": cannot write");
    }
    fs::rename(temporary, path);
}

} // namespace

int main(int argc, char** argv)
{
    std::vector<std::string> submissions;
    std::string json, csv, work_dir;
    bool similarity = false, keep = false;
    int threshold = 30;
    grade::GradeSettings settings;
    double test_seconds = 180.0;

    CLI::App app("grade: grades submitted exercise_04.cpp files by the sheet's points and rules");
    app.add_option("submissions", submissions, "the submitted files")
        ->required()
        ->check(CLI::ExistingFile)
        ->type_name("SUBMISSION.cpp");
    app.add_option("--json", json, "also write the results as JSON (see README.md, Grading)")->type_name("FILE");
    app.add_option("--csv", csv, "also write one row per submission as CSV")->type_name("FILE");
    app.add_flag("--similarity", similarity, "compare the submissions with each other beyond the skeleton (sim_c++)");
    app.add_option("--similarity-threshold", threshold,
           "report pairs with at least this share in common, in percent (default 30)")
        ->type_name("PERCENT");
    app.add_option("--work-dir", work_dir, "where each submission is built (default: grade-work/ in this build)")
        ->type_name("DIR");
    app.add_flag("--keep", keep, "keep the work folder for a closer look");
    app.add_option("--build-seconds", settings.build_seconds,
           "the limit for the median build of the Sponza-sized scene (the sheet's: 120)")
        ->type_name("S");
    app.add_option("--test-seconds", test_seconds, "wall-clock limit of each task's tests (default 180)")
        ->type_name("S");
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& error) {
        return app.exit(error);
    }

    try {
        settings.recipe = grade::read_recipe(CGLIB_GRADE_RECIPE);
        settings.work_dir = work_dir.empty() ? fs::path(CGLIB_GRADE_WORK_DIR) : fs::path(work_dir);
        settings.test_limits.wall_seconds = test_seconds;
        settings.test_limits.cpu_seconds = test_seconds;
        settings.test_limits.memory_bytes = std::size_t(4) << 30;
        settings.compile_limits.cpu_seconds = 120.0;
        settings.compile_limits.wall_seconds = 180.0;
        settings.compile_limits.memory_bytes = std::size_t(4) << 30;
        const std::vector<grade::Check> checks = grade::sheet_checks();

        std::vector<grade::SubmissionResult> results;
        for (const std::string& submission : submissions) {
            std::fprintf(stderr, "grade: %s\n", submission.c_str());
            results.push_back(grade::grade_submission(submission, settings, checks));
        }
        grade::SimilarityReport compared;
        if (similarity) {
            grade::SimilaritySettings similar;
            similar.threshold_percent = threshold;
            similar.sandbox = settings.sandbox;
            std::vector<fs::path> files(submissions.begin(), submissions.end());
            compared = grade::find_similar_submissions(files, settings.recipe.skeleton, similar);
        }
        std::cout << grade::markdown_report(results, similarity ? &compared : nullptr);
        if (!json.empty())
            write_file(json, grade::json_report(results, similarity ? &compared : nullptr));
        if (!csv.empty())
            write_file(csv, grade::csv_report(results));
        if (!keep)
            for (const grade::SubmissionResult& result : results) {
                std::error_code ignored;
                fs::remove_all(result.work_folder, ignored);
            }
    } catch (const std::exception& error) {
        std::fprintf(stderr, "grade: %s\n", error.what());
        return 1;
    }
    return 0;
}
