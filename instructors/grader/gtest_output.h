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

/// What a failure message says about the code under test, in one line of at most 300
/// characters: the check's own words (an AssertionResult's message, after the context the
/// test streamed, as "context: message"), with an equality's or a plain condition's values
/// in words ("context: x is 2, y is 0"; "EXPR is false, expected true"). A comparison's or a
/// nearness check's values only when the test has no words of its own: they may be
/// measurements, which would make the same file's report differ from run to run.
std::string failure_reason(const std::string& message);

} // namespace grade
