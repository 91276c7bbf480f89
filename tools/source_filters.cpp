#include "source_filters.h"

#include <cctype>
#include <sstream>
#include <vector>

namespace cglib_tools {
namespace {

// Whether `line` is exactly `marker` after indentation; `indent` receives the indentation.
bool is_marker(const std::string& line, const std::string& marker, std::string* indent)
{
    const size_t start = line.find_first_not_of(" \t");
    if (start == std::string::npos || line.compare(start, marker.size(), marker) != 0)
        return false;
    if (line.find_first_not_of(" \t\r", start + marker.size()) != std::string::npos)
        return false;
    if (indent)
        *indent = line.substr(0, start);
    return true;
}

bool last_line_blank(const std::ostringstream& out)
{
    const std::string& text = out.str();
    return text.size() >= 2 && text.compare(text.size() - 2, 2, "\n\n") == 0;
}

std::string where(const std::string& name, int line)
{
    return name + ":" + std::to_string(line) + ": ";
}

// The preprocessor directive of a line ("if", "ifdef", "else", "endif", ...) and what
// follows it, or an empty directive.
std::string directive(const std::string& line, std::string* rest)
{
    const size_t hash = line.find_first_not_of(" \t");
    if (hash == std::string::npos || line[hash] != '#')
        return {};
    const size_t start = line.find_first_not_of(" \t", hash + 1);
    if (start == std::string::npos)
        return {};
    size_t end = start;
    while (end < line.size() && (std::isalpha(static_cast<unsigned char>(line[end])) != 0))
        ++end;
    *rest = line.substr(end);
    return line.substr(start, end - start);
}

} // namespace

std::string make_skeleton(const std::string& text, const std::string& name)
{
    std::istringstream in(text);
    std::ostringstream out;
    std::string line, indent;
    bool in_solution = false, block_has_skeleton = false;
    int line_number = 0, begin_line = 0;
    const std::string skeleton_prefix = "// SKELETON: ";
    while (std::getline(in, line)) {
        ++line_number;
        if (is_marker(line, "// BEGIN SOLUTION", &indent)) {
            if (in_solution)
                throw FilterError(
                    where(name, line_number) + "BEGIN SOLUTION inside the block of line " + std::to_string(begin_line));
            in_solution = true;
            block_has_skeleton = false;
            begin_line = line_number;
        } else if (is_marker(line, "// END SOLUTION", nullptr)) {
            if (!in_solution)
                throw FilterError(where(name, line_number) + "END SOLUTION without BEGIN SOLUTION");
            in_solution = false;
            if (!block_has_skeleton && !indent.empty()) // a function body left empty still says what to do
                out << indent << "// TODO: your solution (see the comment above)\n";
        } else if (in_solution) {
            const size_t start = line.find_first_not_of(" \t");
            if (start != std::string::npos && line.compare(start, skeleton_prefix.size(), skeleton_prefix) == 0) {
                if (!block_has_skeleton)
                    out << indent << "// TODO: your solution (see the comment above)\n";
                block_has_skeleton = true;
                out << line.substr(0, start) << line.substr(start + skeleton_prefix.size()) << "\n";
            }
        } else if (!(line.empty() && last_line_blank(out))) { // where a block was dropped, one blank line, not two
            out << line << "\n";
        }
    }
    if (in_solution)
        throw FilterError(where(name, begin_line) + "BEGIN SOLUTION is never closed");
    return out.str();
}

std::string strip_instructor_blocks(const std::string& text, const std::string& name)
{
    // One entry per open conditional: whether its lines are dropped now, and whether it is
    // an instructors-only block (then its #else part is kept and the directives go).
    struct Open {
        bool instructors;
        bool dropping;
    };
    std::vector<Open> open;
    std::istringstream in(text);
    std::ostringstream out;
    std::string line, rest;
    int line_number = 0, begin_line = 0;
    auto dropping = [&] {
        for (const Open& o : open)
            if (o.dropping)
                return true;
        return false;
    };
    while (std::getline(in, line)) {
        ++line_number;
        const std::string d = directive(line, &rest);
        if (d == "if" || d == "ifdef" || d == "ifndef") {
            const bool instructors = d == "if" && rest.find_first_not_of(" \t") != std::string::npos
                && rest.substr(rest.find_first_not_of(" \t")).rfind("CGLIB_INSTRUCTOR_EDITION", 0) == 0
                && rest.find_first_of("&|!<>=") == std::string::npos;
            if (instructors) {
                begin_line = line_number;
                open.push_back({ true, true });
                continue;
            }
            open.push_back({ false, false });
        } else if (d == "else" && !open.empty() && open.back().instructors) {
            open.back().dropping = false;
            continue;
        } else if ((d == "elif") && !open.empty() && open.back().instructors) {
            throw FilterError(where(name, line_number) + "#elif in an instructors-only block");
        } else if (d == "endif") {
            if (open.empty())
                throw FilterError(where(name, line_number) + "#endif without #if");
            const bool instructors = open.back().instructors;
            open.pop_back();
            if (instructors)
                continue;
        }
        if (!dropping())
            out << line << "\n";
    }
    if (!open.empty() && open.back().instructors)
        throw FilterError(where(name, begin_line) + "#if CGLIB_INSTRUCTOR_EDITION is never closed");
    return out.str();
}

} // namespace cglib_tools
