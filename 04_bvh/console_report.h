// cg's report on the terminal: what the batch jobs say, on stdout, and a render's progress,
// on stderr.
#pragma once

#include <cglib/jobs/batch.h>

#include <exception>
#include <mutex>
#include <string>

/// Tells the user on stderr, in one line, why a run failed, and returns cg's exit status:
/// "cg: interrupted" and 130 for Ctrl-C (`cglib::jobs::Interrupted`), otherwise
/// "cg: error: ..." and 1.
int report_failure(const std::exception& error);

/// Report lines go to stdout. A render's progress goes to stderr: on a terminal a bar
/// redrawn in place (at most ten times a second), otherwise one summary line when it ends.
class ConsoleReport final : public cglib::jobs::Report
{
public:
    explicit ConsoleReport(bool stderr_is_terminal)
        : m_terminal(stderr_is_terminal)
    {
    }

    void line(const std::string& text) override;
    void progress(const std::string& what, const cglib::ProgressReporter& progress) override;
    void step_done(const std::string& what, const cglib::ProgressReporter& progress) override;

private:
    bool m_terminal;
    std::mutex m_mutex;
    double m_next_draw = 0.0;
};
