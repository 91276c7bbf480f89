#include "lms_csv.h"

#include <cstdio>
#include <map>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace grade {

const char* const default_id_pattern = R"(([^/]+)/exercise_04\.cpp$|([^/]+)\.cpp$)";

std::vector<std::string> student_ids(const std::vector<std::string>& files, const std::string& pattern)
{
    std::regex expression;
    try {
        expression = std::regex(pattern, std::regex::ECMAScript);
    } catch (const std::regex_error& error) {
        throw std::runtime_error("--id-pattern '" + pattern + "' is not a regular expression: " + error.what());
    }
    std::vector<std::string> ids;
    std::map<std::string, std::string> file_of;
    for (const std::string& file : files) {
        std::smatch match;
        if (!std::regex_search(file, match, expression))
            throw std::runtime_error(file + ": the path does not match --id-pattern '" + pattern + "'");
        std::string id = match.str(0);
        for (size_t group = 1; group < match.size(); ++group)
            if (match[group].matched) {
                id = match.str(group);
                break;
            }
        if (id.empty())
            throw std::runtime_error(file + ": --id-pattern '" + pattern + "' gives an empty student id");
        const auto [other, fresh] = file_of.emplace(id, file);
        if (!fresh)
            throw std::runtime_error(
                file + ": the same student id '" + id + "' as " + other->second + " (is --id-pattern right?)");
        ids.push_back(id);
    }
    return ids;
}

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

} // namespace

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
