#include "test_support.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <sys/wait.h>

namespace cglib_test {

CommandResult run_cg(const std::string& arguments)
{
    return run_command(std::string("'") + CGLIB_CG_PATH + "' " + arguments);
}

CommandResult run_command(const std::string& shell_command)
{
    CommandResult result;
    const std::string command = shell_command + " 2>&1";
    FILE* pipe = ::popen(command.c_str(), "r");
    if (!pipe)
        return result;
    std::array<char, 4096> buffer;
    size_t n;
    while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
        result.output.append(buffer.data(), n);
    const int status = ::pclose(pipe);
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return result;
}

std::vector<std::string> files_in(const std::filesystem::path& dir)
{
    std::vector<std::string> names;
    if (std::filesystem::is_directory(dir))
        for (const auto& entry : std::filesystem::directory_iterator(dir))
            names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

} // namespace cglib_test
