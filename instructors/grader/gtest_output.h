// What a GoogleTest program printed, read back (instructors only, for the grader): which
// tests passed, which failed and why, and which one was running when the program ended.
#pragma once

#include <string>
#include <vector>

namespace grade {

/// One test of a run.
struct TestOutcome {
    std::string name; ///< "Suite.Test"
    bool passed = false;
    std::string message; ///< for a failure: its first lines (file:line: Failure, the values)
};

/// A program's output, parsed.
struct TestRun {
    std::vector<TestOutcome> tests; ///< the tests that finished, in order
    std::string running; ///< the test started but not finished, if any
    bool finished = false; ///< the summary line came: the program ran to its end
};

/// Parses the text output of a GoogleTest program run with --gtest_color=no.
TestRun parse_test_output(const std::string& output);

} // namespace grade
