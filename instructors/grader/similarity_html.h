// Side-by-side pages of the pairs the plagiarism check reports (similarity.h), for the
// person who decides whether a pair is a copy: a percentage alone does not show what was
// shared. Each page puts the two files in two columns and highlights the runs sim found in
// both, each run linked to its other side; index.html lists the pairs. The pages are plain
// HTML with inline CSS and no scripts, so that they open from a folder or an archive of the
// course without a server, and stay readable when mailed to a colleague.
#pragma once

#include "similarity.h"

#include <filesystem>
#include <string>
#include <vector>

namespace grade {

/// The name of the page of report.pairs[index] in the folder: "pair_001.html", ...
std::string similarity_page_name(std::size_t index);

/// Writes `folder`/index.html and one page per pair of report.pairs (similarity_page_name),
/// reading both files of each pair again; the folder is created when missing, and pages of an
/// earlier run (pair_*.html) are removed so that none outlives its pair. A report that was not
/// checked gets an index saying why. Returns the pages in the order of report.pairs. Throws
/// std::runtime_error naming the file when a file cannot be read or a page not written.
std::vector<std::filesystem::path> write_similarity_pages(
    const SimilarityReport& report, const std::filesystem::path& folder);

} // namespace grade
