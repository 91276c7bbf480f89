#include "gtest_output.h"

#include <sstream>

namespace grade {
namespace {

bool starts_with(const std::string& text, const std::string& prefix)
{
    return text.compare(0, prefix.size(), prefix) == 0;
}

// The test name after a "[ RUN      ] " style tag, without a trailing " (12 ms)".
std::string name_after(const std::string& line, const std::string& tag)
{
    std::string name = line.substr(tag.size());
    const size_t space = name.find(' ');
    return space == std::string::npos ? name : name.substr(0, space);
}

} // namespace

TestRun parse_test_output(const std::string& output)
{
    // Failures print their messages between "[ RUN      ]" and "[  FAILED  ]"; the first
    // lines of those are kept for the student, and at most this many.
    constexpr size_t kept_lines = 8;
    TestRun run;
    std::istringstream in(output);
    std::string line, message;
    size_t lines = 0;
    bool in_test = false;
    while (std::getline(in, line)) {
        if (!line.empty() && line.back() == '\r')
            line.pop_back();
        if (starts_with(line, "[ RUN      ] ")) {
            run.running = name_after(line, "[ RUN      ] ");
            message.clear();
            lines = 0;
            in_test = true;
        } else if (in_test && starts_with(line, "[       OK ] ")) {
            run.tests.push_back({ name_after(line, "[       OK ] "), true, {} });
            run.running.clear();
            in_test = false;
        } else if (in_test && starts_with(line, "[  FAILED  ] ")) {
            run.tests.push_back({ name_after(line, "[  FAILED  ] "), false, message });
            run.running.clear();
            in_test = false;
        } else if (in_test && starts_with(line, "[  SKIPPED ] ")) {
            run.tests.push_back({ name_after(line, "[  SKIPPED ] "), false, "skipped: " + message });
            run.running.clear();
            in_test = false;
        } else if (in_test) {
            if (lines < kept_lines && !line.empty()) {
                message += (message.empty() ? "" : "\n") + line;
                ++lines;
            }
        } else if (starts_with(line, "[==========] ") && line.find(" ran.") != std::string::npos) {
            run.finished = true;
        }
    }
    return run;
}

std::string failure_reason(const std::string& message)
{
    const auto starts = [](const std::string& line, const char* prefix) { return line.rfind(prefix, 0) == 0; };
    const auto add = [](std::string& to, const std::string& text, const char* separator) {
        to += (to.empty() ? "" : separator) + text;
    };
    std::istringstream in(message);
    std::string line, context, assertion, values, expression, compared;
    // Whether `values` are worth showing beside the test's words: an equality's values and a
    // plain condition's are; a comparison's may be measurements, and its words say them.
    bool values_in_words = false;
    enum class In { Nothing, Assertion, Equality, Near } in_block = In::Nothing;
    while (std::getline(in, line)) {
        if (line.find(": Failure") != std::string::npos || line.empty() || line == "Failed")
            continue;
        if (in_block == In::Near && line.find(" evaluates to ") != std::string::npos) {
            add(values, line, " ");
            continue;
        }
        if (in_block == In::Assertion) {
            if (starts(line, "Expected: true")) {
                in_block = In::Nothing;
                if (!assertion.empty() && assertion.back() == ')')
                    assertion.pop_back();
            } else {
                add(assertion, line, " ");
            }
            continue;
        }
        if (in_block == In::Equality && starts(line, "  ")) {
            // The compared expressions, two spaces in, each followed by its value, four in.
            if (starts(line, "    Which is: "))
                compared = line.substr(14);
            else {
                if (!expression.empty())
                    add(values, expression + " is " + (compared.empty() ? expression : compared), ", ");
                expression = line.substr(2);
                compared.clear();
            }
            continue;
        }
        if (in_block == In::Equality && !expression.empty())
            add(values, expression + " is " + (compared.empty() ? expression : compared), ", ");
        in_block = In::Nothing;
        if (starts(line, "Value of: ")) {
            expression = line.substr(10);
        } else if (starts(line, "  Actual: false (")) {
            in_block = In::Assertion;
            add(assertion, line.substr(17), " ");
        } else if (starts(line, "  Actual: ")) {
            add(values, expression + " is " + line.substr(10), ", ");
            values_in_words = true;
        } else if (starts(line, "Expected equality of these values:")) {
            in_block = In::Equality;
            expression.clear();
            values_in_words = true;
        } else if (starts(line, "Expected: ") || starts(line, "Which is: ") || starts(line, "The difference between")) {
            if (starts(line, "The difference between"))
                in_block = In::Near;
            if (starts(line, "Expected: ") && !starts(line, "Expected: ("))
                add(values, "expected " + line.substr(10), ", ");
            else
                add(values, line, " ");
        } else {
            add(context, line, " ");
        }
    }
    if (in_block == In::Equality && !expression.empty())
        add(values, expression + " is " + (compared.empty() ? expression : compared), ", ");
    std::string reason;
    if (!assertion.empty())
        reason = context.empty() ? assertion : context + ": " + assertion;
    else if (!context.empty() && !values_in_words)
        reason = context;
    else
        reason = context.empty() ? values : context + ": " + values;
    if (reason.size() > 300)
        reason = reason.substr(0, 297) + "...";
    return reason.empty() ? "failed" : reason;
}

} // namespace grade
