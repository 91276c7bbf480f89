#include "console_report.h"

#include <cstdio>
#include <new>

int report_failure(const std::exception& error)
{
    if (dynamic_cast<const cglib::jobs::Interrupted*>(&error)) {
        std::fprintf(stderr, "cg: interrupted\n");
        return cglib::jobs::interrupted_exit_status;
    }
    // The jobs check their memory before they allocate; this is for what they cannot foresee.
    if (dynamic_cast<const std::bad_alloc*>(&error)) {
        std::fprintf(stderr, "cg: error: out of memory; try a smaller input or --resolution\n");
        return 1;
    }
    std::fprintf(stderr, "cg: error: %s\n", error.what());
    return 1;
}

void ConsoleReport::line(const std::string& text)
{
    std::printf("%s\n", text.c_str());
    std::fflush(stdout); // before any progress on stderr
}

void ConsoleReport::progress(const std::string& what, const cglib::ProgressReporter& progress)
{
    std::unique_lock<std::mutex> lock(m_mutex, std::try_to_lock);
    if (!m_terminal || !lock || progress.elapsed_seconds() < m_next_draw)
        return;
    m_next_draw = progress.elapsed_seconds() + 0.1;
    std::fprintf(stderr, "\r%-24s %s", what.c_str(), cglib::progress_bar(progress).c_str());
}

void ConsoleReport::step_done(const std::string& what, const cglib::ProgressReporter& progress)
{
    std::lock_guard<std::mutex> lock(m_mutex);
    m_next_draw = 0.0;
    if (m_terminal)
        std::fprintf(stderr, "\r\033[K");
    else
        std::fprintf(stderr, "%s: %lld of %lld tiles in %.2f s\n", what.c_str(),
            static_cast<long long>(progress.done()), static_cast<long long>(progress.total()),
            progress.elapsed_seconds());
}
