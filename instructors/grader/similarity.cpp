#include "similarity.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace grade {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> read_lines(const fs::path& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw std::runtime_error(path.string() + ": cannot read the file");
    std::vector<std::string> lines;
    std::string line;
    while (std::getline(in, line))
        lines.push_back(line);
    return lines;
}

void write_lines(const fs::path& path, const std::vector<std::string>& lines)
{
    std::ofstream out(path, std::ios::binary);
    for (const std::string& line : lines)
        out << line << '\n';
    if (!out)
        throw std::runtime_error(path.string() + ": cannot write the file");
}

// The copies carry plain names: sim reads '/' and '|' as separators, and its output is
// parsed by file name.
std::string copy_name(const char* prefix, std::size_t index)
{
    return prefix + std::to_string(index) + ".cpp";
}

// A working folder: the given one, or a temporary one removed at the end.
struct WorkFolder {
    fs::path path;
    bool temporary = false;
    explicit WorkFolder(const fs::path& given)
    {
        if (!given.empty()) {
            if (!fs::is_directory(given))
                throw std::runtime_error(given.string() + ": the work folder for the similarity check does not exist");
            path = given;
            return;
        }
        std::string pattern = (fs::temp_directory_path() / "grade-similarity-XXXXXX").string();
        if (!mkdtemp(pattern.data()))
            throw std::runtime_error(pattern + ": cannot create a temporary folder");
        path = pattern;
        temporary = true;
    }
    ~WorkFolder()
    {
        std::error_code ignored;
        if (temporary)
            fs::remove_all(path, ignored);
    }
    WorkFolder(const WorkFolder&) = delete;
    WorkFolder& operator=(const WorkFolder&) = delete;
};

// Runs sim with `arguments`; on failure returns false and says why in `why`.
bool run_sim(const std::string& program, std::vector<std::string> arguments, const fs::path& work_dir,
    const SimilaritySettings& settings, std::string* output, std::string* why)
{
    arguments.insert(arguments.begin(), program);
    SandboxSettings sandbox = settings.sandbox;
    sandbox.scratch_dir = work_dir;
    const RunResult result = run_sandboxed(arguments, sandbox, settings.limits);
    if (result.outcome != RunResult::Outcome::Exited || result.exit_code != 0) {
        const std::string first_line = result.output.substr(0, result.output.find('\n'));
        *why = program + " " + result.describe() + (first_line.empty() ? "" : ": " + first_line);
        return false;
    }
    *output = result.output;
    return true;
}

// Whether `a` and `b` name the same file; false when either does not exist.
bool same_file(const fs::path& a, const fs::path& b)
{
    std::error_code error;
    return fs::equivalent(a, b, error) && !error;
}

// The runs of sim's text form, e.g.
// "o3.cpp: line 14-68                     |o7.cpp: line 20-70                 [547]"
std::vector<SharedRun> parse_runs(const std::string& output)
{
    std::vector<SharedRun> runs;
    std::istringstream lines(output);
    std::string line;
    while (std::getline(lines, line)) {
        SharedRun run;
        std::size_t a = 0, b = 0;
        if (std::sscanf(line.c_str(), "o%zu.cpp: line %zu-%zu |o%zu.cpp: line %zu-%zu [%zu]", &a, &run.first_a,
                &run.last_a, &b, &run.first_b, &run.last_b, &run.tokens)
            == 7)
            runs.push_back(run);
    }
    std::stable_sort(runs.begin(), runs.end(), [](const SharedRun& x, const SharedRun& y) {
        return std::pair(x.first_a, x.last_a) < std::pair(y.first_a, y.last_a);
    });
    return runs;
}

} // namespace

std::vector<fs::path> archive_files(const fs::path& folder)
{
    std::error_code error;
    if (!fs::is_directory(folder, error))
        throw std::runtime_error(folder.string() + ": the archive folder does not exist");
    std::vector<fs::path> files;
    fs::recursive_directory_iterator entry(folder, fs::directory_options::follow_directory_symlink, error);
    for (; !error && entry != fs::recursive_directory_iterator(); entry.increment(error))
        if (entry->path().extension() == ".cpp" && entry->is_regular_file())
            files.push_back(entry->path());
    if (error)
        throw std::runtime_error(folder.string() + ": cannot read the archive folder: " + error.message());
    std::sort(files.begin(), files.end());
    return files;
}

SimilarityReport find_similar_submissions(const std::vector<fs::path>& submissions, const fs::path& skeleton,
    const SimilaritySettings& settings, const std::vector<fs::path>& archive)
{
    SimilarityReport report;
    const std::string sim = find_program(settings.sim_program);
    if (sim.empty()) {
        report.note
            = settings.sim_program + " is not installed (Debian package similarity-tester): no plagiarism check";
        return report;
    }

    // The submissions, then the archived files: an index of `files` at or past `batch` is
    // from the archive.
    std::vector<fs::path> files = submissions;
    const std::size_t batch = files.size();
    for (const fs::path& archived : archive)
        if (std::none_of(submissions.begin(), submissions.end(),
                [&](const fs::path& submission) { return same_file(submission, archived); }))
            files.push_back(archived);
    std::vector<std::vector<std::string>> sources;
    for (const fs::path& file : files)
        sources.push_back(read_lines(file));
    const std::vector<std::string> skeleton_lines
        = skeleton.empty() ? std::vector<std::string>() : read_lines(skeleton);
    if (files.size() < 2 || batch == 0) {
        report.checked = true;
        report.note
            = batch == 0 ? "no submissions: nothing to compare" : "one submission and no archive: nothing to compare";
        return report;
    }

    const WorkFolder work(settings.work_dir);
    const std::string r = std::to_string(settings.min_run_tokens);
    std::string output, why;

    // Step 1: the lines each file shares with the skeleton ...
    if (!skeleton.empty()) {
        std::vector<std::string> arguments = { "-S", "-n", "-T", "-r", r };
        for (std::size_t i = 0; i < sources.size(); ++i) {
            write_lines(work.path / copy_name("s", i), sources[i]);
            arguments.push_back(copy_name("s", i));
        }
        write_lines(work.path / "skeleton.cpp", skeleton_lines);
        arguments.insert(arguments.end(), { "/", "skeleton.cpp" });
        if (!run_sim(sim, arguments, work.path, settings, &output, &why)) {
            report.note = why;
            return report;
        }
        // "s3.cpp: line 14-68   |skeleton.cpp: line 14-68   [547]"
        std::istringstream lines(output);
        std::string line;
        while (std::getline(lines, line)) {
            std::size_t index = 0, first = 0, last = 0;
            if (std::sscanf(line.c_str(), "s%zu.cpp: line %zu-%zu", &index, &first, &last) != 3
                || index >= sources.size())
                continue;
            // ... are blanked; the others keep their numbers.
            std::vector<std::string>& source = sources[index];
            for (std::size_t number = std::max<std::size_t>(first, 1); number <= last && number <= source.size();
                 ++number)
                source[number - 1].clear();
        }
    }

    // Step 2: every pair of what remains, in both directions; the archive as old files, which
    // sim compares with the new ones only, in one direction.
    std::vector<std::string> arguments
        = { "-p", "-a", "-e", "-r", r, "-t", std::to_string(settings.threshold_percent) };
    for (std::size_t i = 0; i < sources.size(); ++i) {
        write_lines(work.path / copy_name("o", i), sources[i]);
        if (i == batch)
            arguments.push_back("/");
        arguments.push_back(copy_name("o", i));
    }
    if (!run_sim(sim, arguments, work.path, settings, &output, &why)) {
        report.note = why;
        return report;
    }
    // "File o2.cpp: 571 tokens, 120 lines" and "o0.cpp consists for 100 % of o2.cpp material"
    std::vector<std::size_t> tokens(sources.size(), 0);
    // For each pair (by its indices in order): the direction with the larger share.
    struct Direction {
        std::size_t from = 0, to = 0;
        int percent = -1;
    };
    std::map<std::pair<std::size_t, std::size_t>, Direction> pairs;
    std::istringstream lines(output);
    std::string line;
    while (std::getline(lines, line)) {
        std::size_t a = 0, b = 0, count = 0;
        int percent = 0;
        if (std::sscanf(line.c_str(), "File o%zu.cpp: %zu token", &a, &count) == 2 && a < sources.size()) {
            tokens[a] = count;
        } else if (std::sscanf(line.c_str(), "o%zu.cpp consists for %d %% of o%zu.cpp material", &a, &percent, &b) == 3
            && a < batch && b < sources.size()) {
            Direction& larger = pairs[std::minmax(a, b)];
            if (percent > larger.percent)
                larger = { a, b, percent };
        }
    }

    // Step 3: the runs of each reported pair, the one file against the other alone.
    for (const auto& [indices, larger] : pairs) {
        if (larger.percent < settings.threshold_percent)
            continue;
        if (!run_sim(sim, { "-S", "-n", "-T", "-r", r, copy_name("o", larger.from), "/", copy_name("o", larger.to) },
                work.path, settings, &output, &why)) {
            report.note = why;
            return report;
        }
        report.pairs.push_back({ files[larger.from], files[larger.to], larger.percent, tokens[larger.from],
            tokens[larger.to], larger.to >= batch, parse_runs(output) });
    }
    std::stable_sort(report.pairs.begin(), report.pairs.end(),
        [](const SimilarPair& x, const SimilarPair& y) { return x.percent > y.percent; });
    report.checked = true;
    const std::size_t archived = files.size() - batch;
    report.note = "compared " + std::to_string(batch) + " submissions"
        + (archived ? " and " + std::to_string(archived) + " archived files" : "") + " with " + sim
        + (skeleton.empty() ? "" : ", leaving out " + skeleton.filename().string());
    return report;
}

} // namespace grade
