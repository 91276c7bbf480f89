// make_handout: writes the students' package from this tree (instructors only): the
// framework without the instructors' parts, the skeleton as 04_bvh/exercise_04.cpp, the
// assets, the sheet's tests and the students' README. The target `handout` runs it and zips
// the result (tools/CMakeLists.txt).
//
//   make_handout SOURCE_DIR OUTPUT_DIR
//
// OUTPUT_DIR is made anew. What is shipped is listed below, explicitly: a new file of the
// tree is not shipped until it is named here (and the test Handout.* checks what is).
#include "source_filters.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

// Files and folders (with everything below them) of the package, as in this tree.
const std::vector<std::string> shipped = {
    ".clang-format",
    ".editorconfig",
    "CMakeLists.txt",
    "CMakePresets.json",
    "Kompilieren.txt",
    "vcpkg.json",
    "04_bvh/CMakeLists.txt",
    "04_bvh/main.cpp",
    "04_bvh/console_report.h",
    "04_bvh/console_report.cpp",
    "assets",
    "assignment_images/.gitkeep",
    "cglib",
    "cmake",
    "tests/sheet",
    "tools/setup.sh",
};

// Files below the shipped folders that only the instructors' tree has: the framework's own
// answers to tasks 2a (SAH builder), 2b (iterative traversal) and 3 (FFT), in another form,
// and cg --tradeoffs with its extremes, which compare them with the sheet's functions and
// hold references that answer tasks 1 and 3 (a double Gaussian, a long double DFT).
const std::set<std::string> instructors_only = {
    "cglib/include/cglib/core/fft.h", "cglib/src/fft.cpp", "cglib/include/cglib/rt/bvh_sah_builder.h",
    "cglib/src/bvh_sah_builder.cpp", "cglib/include/cglib/rt/bvh_traversal.h", "cglib/src/bvh_traversal.cpp",
    "cglib/include/cglib/jobs/tradeoffs_job.h", "cglib/include/cglib/jobs/extremes.h",
    "cglib/src/jobs/tradeoffs_bvh.cpp", "cglib/src/jobs/tradeoffs_fourier.cpp", "cglib/src/jobs/tradeoffs_gauss.cpp",
    "cglib/src/jobs/tradeoffs_job.cpp", "cglib/src/jobs/tradeoffs_report.cpp", "cglib/src/jobs/tradeoffs_mesh.h",
    "cglib/src/jobs/tradeoffs_support.h", "cglib/src/jobs/extremes.cpp", "cglib/src/jobs/extremes_bvh.cpp",
    "cglib/src/jobs/extremes_fourier.cpp", "cglib/src/jobs/extremes_gauss.cpp", "cglib/src/jobs/extremes_cases.h",
    "cglib/src/jobs/gauss_reference.h", "cglib/src/jobs/fourier_reference.h",
    "cmake/CglibEdition.cmake", // written below
};

std::string read(const fs::path& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw std::runtime_error(path.string() + ": cannot read");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

void write(const fs::path& path, const std::string& text)
{
    fs::create_directories(path.parent_path());
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (!out)
        throw std::runtime_error(path.string() + ": cannot write");
}

bool is_source(const fs::path& path)
{
    const std::string ext = path.extension().string();
    return ext == ".cpp" || ext == ".h" || ext == ".hpp";
}

// Copies one file, C++ sources without their instructors-only blocks.
void ship(const fs::path& source_root, const fs::path& relative, const fs::path& output)
{
    const std::string name = relative.generic_string();
    if (instructors_only.count(name) > 0)
        return;
    const fs::path from = source_root / relative;
    if (is_source(from))
        write(output / relative, cglib_tools::strip_instructor_blocks(read(from), name));
    else {
        fs::create_directories((output / relative).parent_path());
        fs::copy_file(from, output / relative, fs::copy_options::overwrite_existing);
    }
}

} // namespace

int main(int argc, char** argv)
{
    if (argc != 3) {
        std::cerr << "usage: make_handout SOURCE_DIR OUTPUT_DIR\n";
        return 2;
    }
    const fs::path source_root = argv[1], output = argv[2];
    try {
        fs::remove_all(output);
        for (const std::string& entry : shipped) {
            const fs::path from = source_root / entry;
            if (fs::is_directory(from)) {
                for (const fs::directory_entry& file : fs::recursive_directory_iterator(from))
                    if (file.is_regular_file())
                        ship(source_root, fs::relative(file.path(), source_root), output);
            } else if (fs::is_regular_file(from)) {
                ship(source_root, entry, output);
            } else {
                throw std::runtime_error(from.string() + ": missing, but listed to be shipped");
            }
        }
        const fs::path reference = source_root / "04_bvh/exercise_04.cpp";
        write(output / "04_bvh/exercise_04.cpp", cglib_tools::make_skeleton(read(reference), reference.string()));
        write(output / "cmake/CglibEdition.cmake",
            "# The students' package: the framework without the instructors' parts (the instructors'\n"
            "# tree says ON here).\n"
            "set(CGLIB_INSTRUCTOR_EDITION OFF)\n");
        write(output / "README.md", read(source_root / "tools/handout/README.md"));
    } catch (const std::exception& error) {
        std::cerr << "make_handout: " << error.what() << "\n";
        return 1;
    }
    std::cout << "wrote the students' package to " << output.string() << "\n";
    return 0;
}
