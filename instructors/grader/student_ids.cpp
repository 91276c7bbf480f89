#include "student_ids.h"

#include <map>
#include <regex>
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

} // namespace grade
