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

} // namespace grade
