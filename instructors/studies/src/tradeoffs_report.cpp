// What cg --tradeoffs writes (see jobs/tradeoffs_job.h): the CSVs, the plots drawn by
// instructors/tools/plot_tradeoffs.py when a Python with matplotlib is found, and report.md.
#include <cglib/studies/tradeoffs_job.h>

#include <cglib/core/asset_paths.h>
#include <cglib/core/atomic_file.h>
#include <cglib/core/platform.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <thread>

namespace cglib::jobs {
namespace fs = std::filesystem;

namespace {

std::string csv_number(double value)
{
    if (std::isnan(value))
        return "nan";
    if (std::isinf(value))
        return value > 0 ? "inf" : "-inf";
    return format("%.9g", value);
}

std::string csv_word(const std::string& word)
{
    if (word.find_first_of(",\"\n") == std::string::npos)
        return word;
    std::string quoted = "\"";
    for (char c : word)
        quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
}

// A number as the report's tables show it: 4 significant digits, "-" for none.
std::string short_number(double value)
{
    if (std::isnan(value))
        return "-";
    if (std::isinf(value))
        return value > 0 ? "inf" : "-inf";
    return format("%.4g", value);
}

std::string markdown_cell(const Cell& cell)
{
    if (const double* v = std::get_if<double>(&cell))
        return short_number(*v);
    std::string text = std::get<std::string>(cell);
    for (std::size_t i = 0; (i = text.find('|', i)) != std::string::npos; i += 2)
        text.replace(i, 1, "\\|");
    return text;
}

std::string markdown_table(const Table& table)
{
    std::string text = "|";
    for (const std::string& c : table.columns)
        text += " " + c + " |";
    text += "\n|";
    for (std::size_t i = 0; i < table.columns.size(); ++i)
        text += " --- |";
    text += "\n";
    for (const auto& row : table.rows) {
        text += "|";
        for (const Cell& cell : row)
            text += " " + markdown_cell(cell) + " |";
        text += "\n";
    }
    return text;
}

void write_text(const fs::path& path, const std::string& text)
{
    write_atomically(path.string(), [&](const std::string& temporary) {
        std::ofstream file(temporary, std::ios::binary);
        file << text;
        file.close();
        if (!file)
            throw std::runtime_error(path.string() + ": cannot write");
    });
}

// Whether the plots were made, and with what (or why not).
struct PlotOutcome {
    bool made = false;
    std::string how; // "instructors/tools/plot_tradeoffs.py with /usr/bin/python3 (matplotlib 3.6.3)" or the reason
};

// The Pythons to try, in order: $CGLIB_PYTHON, python3 on PATH, then the system's, which
// Debian's python3-matplotlib serves even where PATH leads to another Python first.
std::vector<std::string> python_candidates()
{
    std::vector<std::string> candidates;
    if (const char* chosen = std::getenv("CGLIB_PYTHON"))
        candidates.push_back(chosen);
    candidates.push_back("python3");
#if defined(_WIN32)
    candidates.push_back("python");
#else
    candidates.push_back("/usr/bin/python3");
#endif
    return candidates;
}

std::string first_line(const std::string& text)
{
    std::string line = text.substr(0, text.find('\n'));
    // The last line of a Python traceback says what went wrong; the first says only that.
    const std::size_t last = text.find_last_not_of("\n");
    if (text.find("Traceback") == 0 && last != std::string::npos) {
        const std::size_t begin = text.rfind('\n', last);
        line = text.substr(
            begin == std::string::npos ? 0 : begin + 1, last + 1 - (begin == std::string::npos ? 0 : begin + 1));
    }
    return line;
}

PlotOutcome make_plots(const fs::path& folder)
{
    PlotOutcome outcome;
    fs::path script;
    try {
        script = fs::path(assets_dir()).parent_path() / "instructors" / "tools" / "plot_tradeoffs.py";
    } catch (const std::exception& e) {
        outcome.how = std::string("the plot script's folder is unknown: ") + e.what();
        return outcome;
    }
    std::error_code error;
    if (!fs::is_regular_file(script, error)) {
        outcome.how = script.string() + " is missing";
        return outcome;
    }
    std::vector<std::string> tried;
    for (const std::string& python : python_candidates()) {
        const platform::ProgramResult probe
            = platform::run_program(python, { "-c", "import matplotlib; print(matplotlib.__version__)" });
        if (!probe.started || probe.exit_code != 0) {
            tried.push_back(python + ": "
                + (probe.output.empty() ? "exit status " + std::to_string(probe.exit_code) : first_line(probe.output)));
            continue;
        }
        const platform::ProgramResult plot = platform::run_program(python, { script.string(), folder.string() });
        if (!plot.started || plot.exit_code != 0) {
            outcome.how = script.string() + " failed with " + python + ": " + first_line(plot.output);
            return outcome;
        }
        outcome.made = true;
        outcome.how
            = "instructors/tools/plot_tradeoffs.py with " + python + " (matplotlib " + first_line(probe.output) + ")";
        return outcome;
    }
    outcome.how = "no Python 3 with matplotlib was found (install Debian's python3-matplotlib, or set CGLIB_PYTHON); "
                  "tried ";
    for (std::size_t i = 0; i < tried.size(); ++i)
        outcome.how += (i ? "; " : "") + tried[i];
    return outcome;
}

std::string report_text(const TradeoffResults& results, const PlotOutcome& plots)
{
    std::ostringstream md;
    md << "# Speed and accuracy trade-offs of cglib\n\n"
       << "Written by `cg --tradeoffs" << (results.quick ? " --quick" : "") << "`. Every time is the median of "
       << "repeated runs; the CSVs hold the smallest and largest beside it (columns `_min`, `_max`), the plots "
       << "show them as error bars.\n\n"
       << "| | |\n| --- | --- |\n"
       << "| machine | " << results.machine << " |\n"
       << "| date | " << results.date << " |\n"
       << "| threads | " << results.threads << " (the renderer's study sets its own; the other timings run on one) |\n"
       << "| build | " << results.build << " |\n"
       << "| run | " << (results.quick ? "quick (fewer sizes and repetitions)" : "full") << ", "
       << format("%.0f s", results.seconds) << " |\n"
       << "| load average | "
       << (results.load_before < 0.0 ? std::string("unknown")
                                     : format("%.1f before, %.1f after", results.load_before, results.load_after)
                      + (std::max(results.load_before, results.load_after) > std::thread::hardware_concurrency()
                              ? format(" (above the %u hardware threads: other work slowed the timings)",
                                  std::thread::hardware_concurrency())
                              : std::string()))
       << " |\n"
       << "| plots | " << (plots.made ? "made by " : "**missing**: ") << plots.how << " |\n\n";

    std::string task;
    for (const Study& s : results.studies) {
        if (s.task != task) {
            task = s.task;
            md << "## " << (task == "Extremes" ? "Extremes: numerical stability where it breaks" : task) << "\n\n";
        }
        md << "### " << s.table.title << "\n\n";
        if (plots.made)
            md << "![" << s.table.title << "](" << s.table.name << ".png)\n\n";
        md << markdown_table(s.table) << "\n"
           << "Data: [" << s.table.name << ".csv](" << s.table.name << ".csv)\n\n";
    }

    md << "## Closing note: the main numbers and what to use\n\n";
    for (const Study& s : results.studies) {
        md << "**" << s.table.title << "**\n\n";
        for (const std::string& f : s.findings)
            md << "- " << f << "\n";
        if (!s.recommendation.empty())
            md << "- *Recommendation.* " << s.recommendation << "\n";
        md << "\n";
    }
    return md.str();
}

} // namespace

std::string to_csv(const Table& table)
{
    std::string text;
    for (std::size_t i = 0; i < table.columns.size(); ++i)
        text += (i ? "," : "") + csv_word(table.columns[i]);
    text += "\n";
    for (const auto& row : table.rows) {
        for (std::size_t i = 0; i < row.size(); ++i) {
            const Cell& cell = row[i];
            text += i ? "," : "";
            text += std::holds_alternative<double>(cell) ? csv_number(std::get<double>(cell))
                                                         : csv_word(std::get<std::string>(cell));
        }
        text += "\n";
    }
    return text;
}

void write_tradeoffs(const std::string& folder, const TradeoffResults& results, Report& report)
{
    const fs::path out = fs::path(folder) / "tradeoffs";
    std::error_code error;
    fs::create_directories(out, error);
    if (error || !fs::is_directory(out, error))
        throw std::runtime_error(out.string() + ": cannot create the folder" + (error ? ": " + error.message() : ""));
    // Plots of an earlier run would stand beside tables they do not show.
    for (const Study& s : results.studies)
        fs::remove(out / (s.table.name + ".png"), error);
    for (const Study& s : results.studies)
        write_text(out / (s.table.name + ".csv"), to_csv(s.table));
    const PlotOutcome plots = make_plots(out);
    if (!plots.made)
        report.line("  plots missing: " + plots.how);
    write_text(out / "report.md", report_text(results, plots));
    report.line(format("wrote report.md, %zu CSV%s%s to %s", results.studies.size(),
        plots.made ? " and PNG files" : " files", "", out.string().c_str()));
}

} // namespace cglib::jobs
