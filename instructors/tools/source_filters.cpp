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

} // namespace cglib_tools
