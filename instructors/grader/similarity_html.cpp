#include "similarity_html.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace grade {
namespace {

namespace fs = std::filesystem;

// Runs take these colours in turn; the same run has the same colour in both columns.
constexpr std::size_t colour_count = 6;

const char* const style = R"(body { font-family: sans-serif; margin: 0 1em; }
h1 { font-size: 1.2em; }
table.runs { border-collapse: collapse; margin-bottom: 1em; }
table.runs td, table.runs th { border: 1px solid #ccc; padding: 0.1em 0.5em; text-align: left; }
.columns { display: flex; gap: 0.5em; height: 85vh; }
.column { flex: 1; min-width: 0; overflow: auto; border: 1px solid #ccc; }
.column h2 { position: sticky; top: 0; margin: 0; padding: 0.3em; font-size: 1em; background: #eee; }
.l { font-family: monospace; white-space: pre; tab-size: 4; }
.n { display: inline-block; width: 4em; padding-right: 0.5em; text-align: right; color: #888; }
.m { display: inline-block; width: 2.5em; }
a.m { font-weight: bold; color: #000; }
a.m:target { background: #c00; color: #fff; }
.x { box-shadow: inset 4px 0 #c00; }
.r0 { background: #ffe58f; }
.r1 { background: #b7eb8f; }
.r2 { background: #91d5ff; }
.r3 { background: #ffadd2; }
.r4 { background: #d3adf7; }
.r5 { background: #ffd591; }
)";

std::string escape(const std::string& text)
{
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        switch (c) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            out += "&quot;";
            break;
        case '\'':
            out += "&#39;";
            break;
        case '\r':
            break;
        default:
            out += c;
        }
    }
    return out;
}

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

void write_file(const fs::path& path, const std::string& text)
{
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out)
        throw std::runtime_error(path.string() + ": cannot write the file");
}

std::string head(const std::string& title)
{
    return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + escape(title)
        + "</title>\n<style>\n" + style + "</style>\n</head>\n<body>\n";
}

// One side of a run: its lines in file a or in file b.
struct Side {
    char name; // 'a' or 'b', also the prefix of the anchors on this side
    char other;
    std::size_t first(const SharedRun& run) const { return name == 'a' ? run.first_a : run.first_b; }
    std::size_t last(const SharedRun& run) const { return name == 'a' ? run.last_a : run.last_b; }
};

// A file's lines, each run highlighted in its colour and its first line marked with the
// run's number, which links to the run's first line in the other column.
std::string column(const fs::path& file, const std::vector<SharedRun>& runs, const Side& side)
{
    const std::vector<std::string> lines = read_lines(file);
    // For each line: the runs that cover it and the runs that begin on it.
    std::vector<std::vector<std::size_t>> covering(lines.size() + 1), beginning(lines.size() + 1);
    for (std::size_t k = 0; k < runs.size(); ++k) {
        const std::size_t first = std::max<std::size_t>(side.first(runs[k]), 1);
        const std::size_t last = std::min(side.last(runs[k]), lines.size());
        if (first > last)
            continue;
        beginning[first].push_back(k);
        for (std::size_t number = first; number <= last; ++number)
            covering[number].push_back(k);
    }
    std::ostringstream out;
    out << "<div class=\"column\">\n<h2>" << escape(file.string()) << "</h2>\n";
    for (std::size_t number = 1; number <= lines.size(); ++number) {
        const std::vector<std::size_t>& runs_here = covering[number];
        out << "<div class=\"l";
        if (!runs_here.empty()) {
            out << " r" << runs_here.front() % colour_count << (runs_here.size() > 1 ? " x" : "") << "\" title=\"run"
                << (runs_here.size() > 1 ? "s " : " ");
            for (std::size_t i = 0; i < runs_here.size(); ++i)
                out << (i ? ", " : "") << runs_here[i] + 1;
        }
        out << "\"><span class=\"n\">" << number << "</span>";
        if (beginning[number].empty())
            out << "<span class=\"m\"></span>";
        for (const std::size_t k : beginning[number])
            out << "<a class=\"m\" id=\"" << side.name << k + 1 << "\" href=\"#" << side.other << k + 1 << "\">"
                << k + 1 << "</a>";
        out << escape(lines[number - 1]) << "</div>\n";
    }
    out << "</div>\n";
    return out.str();
}

std::string page(const SimilarPair& pair)
{
    const std::string a = escape(pair.file_a.string()), b = escape(pair.file_b.string());
    std::ostringstream out;
    out << head(pair.file_a.filename().string() + " and " + pair.file_b.filename().string());
    out << "<p><a href=\"index.html\">All pairs</a></p>\n";
    out << "<h1>" << a << " and " << b << ": " << pair.percent << " %</h1>\n";
    out << "<p>" << pair.percent << " % of the code of " << a << " beyond the skeleton (" << pair.tokens_a
        << " tokens) is also in " << b << " (" << pair.tokens_b << " tokens beyond the skeleton"
        << (pair.archived ? "; from the archive" : "")
        << "). The shared runs are highlighted in both, each in its colour; the number at the start of a run "
           "leads to its other side. A red edge marks lines of more than one run.</p>\n";
    out << "<table class=\"runs\">\n<tr><th>run</th><th>lines in " << a << "</th><th>lines in " << b
        << "</th><th>tokens</th></tr>\n";
    for (std::size_t k = 0; k < pair.runs.size(); ++k) {
        const SharedRun& run = pair.runs[k];
        out << "<tr class=\"r" << k % colour_count << "\"><td>" << k + 1 << "</td><td><a href=\"#a" << k + 1 << "\">"
            << run.first_a << "-" << run.last_a << "</a></td><td><a href=\"#b" << k + 1 << "\">" << run.first_b << "-"
            << run.last_b << "</a></td><td>" << run.tokens << "</td></tr>\n";
    }
    out << "</table>\n<div class=\"columns\">\n"
        << column(pair.file_a, pair.runs, { 'a', 'b' }) << column(pair.file_b, pair.runs, { 'b', 'a' })
        << "</div>\n</body>\n</html>\n";
    return out.str();
}

std::string index_page(const SimilarityReport& report)
{
    std::ostringstream out;
    out << head("Similar submissions") << "<h1>Similar submissions</h1>\n<p>" << (report.checked ? "" : "Not checked: ")
        << escape(report.note) << "</p>\n";
    if (report.checked && report.pairs.empty())
        out << "<p>No pair shares more than the threshold beyond the skeleton.</p>\n";
    if (!report.pairs.empty()) {
        out << "<table class=\"runs\">\n<tr><th>percent</th><th>file a</th><th>file b</th><th>b from</th>"
               "<th>shared runs</th><th>page</th></tr>\n";
        for (std::size_t p = 0; p < report.pairs.size(); ++p) {
            const SimilarPair& pair = report.pairs[p];
            const std::string name = similarity_page_name(p);
            out << "<tr><td>" << pair.percent << " %</td><td>" << escape(pair.file_a.string()) << "</td><td>"
                << escape(pair.file_b.string()) << "</td><td>" << (pair.archived ? "the archive" : "this batch")
                << "</td><td>" << pair.runs.size() << "</td><td><a href=\"" << name << "\">" << name
                << "</a></td></tr>\n";
        }
        out << "</table>\n";
    }
    out << "</body>\n</html>\n";
    return out.str();
}

} // namespace

std::string similarity_page_name(std::size_t index)
{
    char name[32];
    std::snprintf(name, sizeof name, "pair_%03zu.html", index + 1);
    return name;
}

std::vector<fs::path> write_similarity_pages(const SimilarityReport& report, const fs::path& folder)
{
    std::error_code error;
    fs::create_directories(folder, error);
    if (!fs::is_directory(folder))
        throw std::runtime_error(folder.string() + ": cannot create the folder for the pages");
    for (const fs::directory_entry& entry : fs::directory_iterator(folder)) {
        const std::string name = entry.path().filename().string();
        if (entry.is_regular_file() && name.rfind("pair_", 0) == 0 && entry.path().extension() == ".html")
            fs::remove(entry.path());
    }
    std::vector<fs::path> pages;
    for (std::size_t p = 0; p < report.pairs.size(); ++p) {
        pages.push_back(folder / similarity_page_name(p));
        write_file(pages.back(), page(report.pairs[p]));
    }
    write_file(folder / "index.html", index_page(report));
    return pages;
}

} // namespace grade
