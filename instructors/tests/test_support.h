// Internal to the tests: scratch folders, running cg, small comparisons.
#pragma once

#include <cglib/core/image.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace cglib_test {

/// A fresh, empty folder inside the build tree for the calling test.
inline std::filesystem::path scratch_dir()
{
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::filesystem::path dir
        = std::filesystem::path(CGLIB_TEST_SCRATCH_DIR) / (std::string(info->test_suite_name()) + "." + info->name());
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

/// The result of running the cg program.
struct CommandResult {
    int exit_code = -1;
    std::string output; ///< standard output and standard error together
};

/// Runs `cg` with the given arguments (already shell-quoted where needed).
CommandResult run_cg(const std::string& arguments);
/// Runs a shell command, collecting standard output and standard error together.
CommandResult run_command(const std::string& shell_command);

/// The files in a folder, sorted by name.
std::vector<std::string> files_in(const std::filesystem::path& dir);

/// Sets the environment variable `name` to `value` for its scope, and unsets it after.
class ScopedEnvironment
{
public:
    ScopedEnvironment(const char* name, const std::string& value)
        : m_name(name)
    {
        ::setenv(name, value.c_str(), 1);
    }
    ~ScopedEnvironment() { ::unsetenv(m_name); }
    ScopedEnvironment(const ScopedEnvironment&) = delete;
    ScopedEnvironment& operator=(const ScopedEnvironment&) = delete;

private:
    const char* m_name;
};

} // namespace cglib_test
