// Instructors only: the golden values shipped with the sheet's tests (tests/sheet/data/) are
// what tools/make_sheet_data writes from the reference solution, byte for byte, and nothing
// else lies there.
#include "test_support.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

namespace {

// The files below `dir`, as paths relative to it.
std::set<std::string> files_below(const std::filesystem::path& dir)
{
    std::set<std::string> files;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(dir))
        if (entry.is_regular_file())
            files.insert(std::filesystem::relative(entry.path(), dir).generic_string());
    return files;
}

std::string bytes(const std::filesystem::path& path)
{
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

} // namespace

TEST(SheetData, RegeneratingGivesTheCommittedBytes)
{
    const auto dir = cglib_test::scratch_dir();
    const std::string command = std::string("'") + CGLIB_MAKE_SHEET_DATA_PATH + "' '" + dir.string() + "'";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    const std::filesystem::path committed = CGLIB_SHEET_DATA_DIR;
    const std::set<std::string> made = files_below(dir), shipped = files_below(committed);
    EXPECT_GT(made.size(), 50u);
    for (const std::string& name : made) {
        if (!shipped.count(name)) {
            ADD_FAILURE()
                << name
                << " is made but not committed: run build/<preset>/instructors/tools/make_sheet_data tests/sheet/data";
            continue;
        }
        EXPECT_TRUE(bytes(dir / name) == bytes(committed / name))
            << name
            << " differs from the committed file: run build/<preset>/instructors/tools/make_sheet_data "
               "tests/sheet/data";
    }
    for (const std::string& name : shipped)
        EXPECT_TRUE(made.count(name)) << name << " is committed but no longer made: remove it";
}
