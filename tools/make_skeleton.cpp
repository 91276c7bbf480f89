// make_skeleton: makes the students' exercise file from the reference solution.
//
//   make_skeleton REFERENCE.cpp SKELETON.cpp
//
// Lines from "// BEGIN SOLUTION" to "// END SOLUTION" are dropped, except that a line
// "// SKELETON: text" inside such a block becomes "text" at the same indentation, after a
// "// TODO" line. An indented block (inside a function) always leaves the TODO line; a
// block at the left margin without such lines (helper functions) leaves nothing.
// Unbalanced markers are an error (exit 1); the output is written only when the whole
// input is well-formed.
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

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

} // namespace

int main(int argc, char** argv)
{
    if (argc != 3) {
        std::cerr << "usage: make_skeleton REFERENCE.cpp SKELETON.cpp\n";
        return 2;
    }
    const std::string source = argv[1], target = argv[2];
    std::ifstream in(source);
    if (!in) {
        std::cerr << "make_skeleton: " << source << ": cannot open file\n";
        return 1;
    }

    std::ostringstream out;
    std::string line, indent;
    bool in_solution = false, block_has_skeleton = false;
    int line_number = 0, begin_line = 0;
    const std::string skeleton_prefix = "// SKELETON: ";
    while (std::getline(in, line)) {
        ++line_number;
        if (is_marker(line, "// BEGIN SOLUTION", &indent)) {
            if (in_solution) {
                std::cerr << "make_skeleton: " << source << ":" << line_number << ": BEGIN SOLUTION inside the block of line "
                          << begin_line << "\n";
                return 1;
            }
            in_solution = true;
            block_has_skeleton = false;
            begin_line = line_number;
        } else if (is_marker(line, "// END SOLUTION", nullptr)) {
            if (!in_solution) {
                std::cerr << "make_skeleton: " << source << ":" << line_number << ": END SOLUTION without BEGIN SOLUTION\n";
                return 1;
            }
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
    if (in_solution) {
        std::cerr << "make_skeleton: " << source << ":" << begin_line << ": BEGIN SOLUTION is never closed\n";
        return 1;
    }

    std::ofstream file(target, std::ios::trunc);
    file << out.str();
    file.close();
    if (!file) {
        std::cerr << "make_skeleton: " << target << ": cannot write file\n";
        return 1;
    }
    return 0;
}
