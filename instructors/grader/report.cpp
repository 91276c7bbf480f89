#include "report.h"

#include <cstdio>
#include <sstream>

namespace grade {
namespace {

std::string number(double value)
{
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
}

std::string csv_field(const std::string& text)
{
    if (text.find_first_of(",\"\n\r") == std::string::npos)
        return text;
    std::string out = "\"";
    for (const char c : text)
        out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

std::string table_cell(const std::string& text)
{
    std::string out;
    for (const char c : text)
        out += c == '|' ? std::string("\\|") : c == '\n' ? std::string(" ") : std::string(1, c);
    return out;
}

} // namespace

std::string markdown_report(const std::vector<SubmissionResult>& results, const SimilarityReport* similarity)
{
    std::ostringstream out;
    for (const SubmissionResult& r : results) {
        out << "## " << r.file << "\n\n";
        if (!r.compiled)
            out << "Does not compile: " << table_cell(r.compile_error) << "\n\n";
        out << "| task | points | of |\n| --- | ---: | ---: |\n";
        for (size_t t = 0; t < r.tasks.size(); ++t)
            out << "| " << sheet_tasks()[t].title << " | " << number(r.tasks[t].points) << " | "
                << number(r.tasks[t].max) << " |\n";
        out << "| **total** | **" << number(r.total) << "** | " << number(practical_points()) << " + 8 |\n";
        out << "| **by the sheet's rules** | **" << number(r.sheet_total) << "** | "
            << (r.passed ? "passed" : "not passed") << " |\n\n";
        if (r.build_seconds >= 0.0)
            out << "The BVH build of the hall took " << number(r.build_seconds) << " s.\n\n";
        if (!r.findings.empty()) {
            out << "Lost points:\n";
            for (const std::string& finding : r.findings)
                out << "- " << finding << "\n";
            out << "\n";
        }
    }
    if (results.size() > 1) {
        int passed = 0, compiled = 0;
        double sum = 0.0;
        for (const SubmissionResult& r : results) {
            passed += r.passed;
            compiled += r.compiled;
            sum += r.sheet_total;
        }
        out << "## Summary\n\n| file | ";
        for (const Task& task : sheet_tasks())
            out << task.id << " | ";
        out << "total | sheet | passed |\n| --- |";
        for (size_t t = 0; t < sheet_tasks().size() + 3; ++t)
            out << " ---: |";
        out << "\n";
        for (const SubmissionResult& r : results) {
            out << "| " << table_cell(r.file) << " | ";
            for (const TaskResult& task : r.tasks)
                out << number(task.points) << " | ";
            out << number(r.total) << " | " << number(r.sheet_total) << " | " << (r.passed ? "yes" : "no") << " |\n";
        }
        out << "\n"
            << results.size() << " submissions, " << compiled << " compile, " << passed
            << " pass; average by the sheet's rules " << number(sum / double(results.size())) << " points.\n\n";
    }
    if (similarity) {
        out << "## Similar submissions\n\n";
        if (!similarity->checked)
            out << "Not checked: " << similarity->note << "\n";
        else if (similarity->pairs.empty())
            out << "No pair shares more than the threshold beyond the skeleton.\n";
        for (const SimilarPair& pair : similarity->pairs)
            out << "- " << pair.percent << " %: " << pair.file_a.string() << " and "
                << (pair.archived ? "the archived " : "") << pair.file_b.string() << " (" << pair.tokens_a << " and "
                << pair.tokens_b << " tokens of their own)\n";
        out << "\n";
    }
    if (!results.empty() && !results.front().isolation.empty())
        out << "Runs: " << results.front().isolation << "\n";
    return out.str();
}

std::string csv_report(const std::vector<SubmissionResult>& results)
{
    std::ostringstream out;
    out << "file";
    for (const Task& task : sheet_tasks())
        out << "," << task.id;
    out << ",total,sheet_total,passed\n";
    for (const SubmissionResult& r : results) {
        out << csv_field(r.file);
        for (const TaskResult& task : r.tasks)
            out << "," << number(task.points);
        out << "," << number(r.total) << "," << number(r.sheet_total) << "," << (r.passed ? "yes" : "no") << "\n";
    }
    return out.str();
}

std::string lms_csv(const std::vector<SubmissionResult>& results, const std::vector<std::string>& ids)
{
    std::ostringstream out;
    out << "student_id";
    for (const Task& task : sheet_tasks())
        out << "," << task.id;
    out << ",total,passed\n";
    for (size_t i = 0; i < results.size(); ++i) {
        const SubmissionResult& r = results[i];
        // By the sheet's rules: what gives 0 in all gives 0 in each task.
        const bool zero = !r.compiled || r.sheet_total == 0.0;
        out << csv_field(ids.at(i));
        for (const TaskResult& task : r.tasks)
            out << "," << number(zero ? 0.0 : task.points);
        out << "," << number(r.sheet_total) << "," << (r.passed ? 1 : 0) << "\n";
    }
    return out.str();
}

} // namespace grade
