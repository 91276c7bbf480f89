// The text filter that makes the students' exercise file, the skeleton, from the reference
// solution.
#pragma once

#include <stdexcept>
#include <string>

namespace cglib_tools {

/// A malformed marker, with the file and line in the message.
struct FilterError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// The students' exercise file from the reference solution `text` (named `name` in errors):
/// lines from "// BEGIN SOLUTION" to "// END SOLUTION" are dropped, except that a line
/// "// SKELETON: text" inside such a block becomes "text" at the same indentation, after a
/// "// TODO" line. An indented block (inside a function) always leaves the TODO line; a
/// block at the left margin without such lines (helper functions, instructors' notes)
/// leaves nothing. Throws `FilterError` for unbalanced markers.
std::string make_skeleton(const std::string& text, const std::string& name);

} // namespace cglib_tools
