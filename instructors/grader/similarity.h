// Finds submissions that share much code beyond the skeleton (the sheet gives 0 points for
// plagiarism), with Debian's similarity-tester (sim_c++).
//
// sim compares token sequences, so renamed identifiers, changed comments and layout, and
// functions in another order do not hide a copy. Its "old files" (after a '/') do not take
// the skeleton out of the comparison: each stretch of a file is credited to one other file,
// whichever sim meets first, so two files that share only the skeleton score 3 % or 63 %
// depending on their order on the command line. Hence two steps: `sim_c++ -S -n` finds the
// runs each submission shares with the skeleton (-S: new files against old files only), and
// those lines are blanked in a copy of each submission; then `sim_c++ -p -a -e` compares the
// copies pair by pair (-e: each pair in isolation, -a: both directions), so a percentage is
// a share of what a student added to the skeleton.
//
// Copies also cross years: a submission may be last year's, or the published reference,
// disguised. The archive (earlier years' submissions and the reference) takes part as sim's
// old files: each submission is compared with each archived file, the archived files never
// with each other, which would report nothing new and grows with every year. Archived files
// lose their skeleton lines too. For each reported pair a third run (`sim_c++ -S -n`, the
// two files alone) lists the shared runs' line numbers, for a side-by-side view
// (similarity_html.h).
#pragma once

#include "sandboxed_run.h"

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace grade {

/// A stretch of code two files share, as sim reports it: lines first_a to last_a of file_a
/// match lines first_b to last_b of file_b (1-based, both ends included). sim counts tokens,
/// so a run may begin or end inside a line.
struct SharedRun {
    std::size_t first_a = 0;
    std::size_t last_a = 0;
    std::size_t first_b = 0;
    std::size_t last_b = 0;
    /// Its length in sim's tokens.
    std::size_t tokens = 0;
};

/// A submission with much code in common beyond the skeleton with another one, or with a file
/// of the archive.
struct SimilarPair {
    std::filesystem::path file_a;
    std::filesystem::path file_b;
    /// The share of file_a's own code (what it adds to the skeleton) that sim also finds in
    /// file_b, in percent; file_a is the one of the two for which the share is larger.
    int percent = 0;
    /// Size of each file's own code, in sim's tokens: 90 % of 40 tokens is weaker evidence
    /// than 90 % of 800.
    std::size_t tokens_a = 0;
    std::size_t tokens_b = 0;
    /// file_b is from the archive. file_a is then always the submission and percent its
    /// share: what an archived file owes to this year's is not asked.
    bool archived = false;
    /// The runs behind percent, in file_a's order: what of file_a's own code sim finds in
    /// file_b. They never overlap in file_a; in file_b they may, when a passage there matches
    /// two of file_a.
    std::vector<SharedRun> runs;
};

/// How the comparison runs.
struct SimilaritySettings {
    /// Pairs at or above this percentage are reported. sim's manual: 30 % or more is usually
    /// significant, below 20 % probably coincidence.
    int threshold_percent = 30;
    /// Shortest common run that counts, in tokens (sim's -r; its default is 24).
    int min_run_tokens = 24;
    /// The tester for C++ (Debian package similarity-tester); a name is looked up in PATH.
    std::string sim_program = "sim_c++";
    /// Where the copies of the submissions go. Empty: a temporary folder, removed afterwards;
    /// a given folder must exist and keeps the copies, for a closer look.
    std::filesystem::path work_dir;
    /// How sim runs (its scratch folder is work_dir) and for how long at most.
    SandboxSettings sandbox;
    RunLimits limits = [] {
        RunLimits limits;
        limits.cpu_seconds = 600;
        limits.wall_seconds = 900;
        limits.memory_bytes = std::size_t(4) << 30;
        limits.output_bytes = std::size_t(64) << 20;
        return limits;
    }();
};

/// The outcome of a comparison.
struct SimilarityReport {
    /// Whether the comparison ran; when not (sim is not installed or failed), note says why.
    bool checked = false;
    std::string note;
    /// The pairs at or above the threshold, by percent, largest first.
    std::vector<SimilarPair> pairs;
};

/// Compares every submission with every other one and with every file of `archive` (earlier
/// years' submissions and the published reference, e.g. from archive_files; empty for
/// none), leaving out what `skeleton` (the students' starting file; empty for none) already
/// contains. Archived files are not compared with each other, and an archived file that is
/// one of the submissions (the same file) is left out. Throws std::runtime_error naming the
/// file when a submission, an archived file or the skeleton cannot be read; a missing or
/// failing sim is reported in the result instead.
SimilarityReport find_similar_submissions(const std::vector<std::filesystem::path>& submissions,
    const std::filesystem::path& skeleton, const SimilaritySettings& settings = {},
    const std::vector<std::filesystem::path>& archive = {});

/// The archive in a folder: every *.cpp under it, at any depth (one folder per year, the
/// reference in another), sorted by path so that reports come in the same order each time.
/// Throws std::runtime_error when the folder does not exist or cannot be read.
std::vector<std::filesystem::path> archive_files(const std::filesystem::path& folder);

} // namespace grade
