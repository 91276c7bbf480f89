// The text filters that make the students' files from the instructors' ones (instructors
// only): the skeleton of the reference solution, and framework sources without their
// instructors-only blocks.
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

/// `text` without what only the instructors' tree compiles: for every
/// "#if CGLIB_INSTRUCTOR_EDITION" block, its lines up to the matching "#else" or "#endif" are
/// dropped and the "#else" part is kept (nested conditionals are followed). Throws
/// `FilterError` for an unterminated block.
std::string strip_instructor_blocks(const std::string& text, const std::string& name);

} // namespace cglib_tools
