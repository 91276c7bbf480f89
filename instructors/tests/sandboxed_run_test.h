// Internal to sandboxed_run_test (sandboxed_run_test.cpp, sandboxed_run_processes_test.cpp):
// the probe, each test's scratch folder and sandbox user, small limits, and a run's summary.
#pragma once

#include "sandboxed_run.h"

#include <cstddef>
#include <filesystem>
#include <sstream>
#include <string>

namespace grade_test {

namespace fs = std::filesystem;
using grade::RunLimits;
using grade::RunResult;
using grade::SandboxSettings;

inline const std::string probe = SANDBOX_PROBE_PATH;

// A fresh scratch folder per test, and a sandbox user of its own, so that tests running at
// the same time neither share a process budget nor kill each other's processes.
inline SandboxSettings settings_for(const std::string& test, unsigned user)
{
    const fs::path scratch = fs::path(GRADE_TEST_SCRATCH_DIR) / "sandboxed_run" / test;
    fs::remove_all(scratch);
    fs::create_directories(scratch);
    SandboxSettings settings;
    settings.scratch_dir = scratch;
    settings.sandbox_uid = settings.sandbox_gid = 99900 + user;
    // The probe's folder stays readable also where the build lies under /tmp (which the
    // sandbox replaces by an empty one) and a shell, not the probe, is the program run.
    settings.readable_paths = { fs::path(probe).parent_path() };
    return settings;
}

// Small limits, so that each run that hits one ends within a few seconds.
inline RunLimits small_limits()
{
    RunLimits limits;
    limits.cpu_seconds = 5;
    limits.wall_seconds = 5;
    limits.memory_bytes = std::size_t(256) << 20;
    limits.output_bytes = std::size_t(64) << 10;
    limits.file_bytes = std::size_t(1) << 20;
    limits.max_processes = 32;
    return limits;
}

inline std::string summary(const RunResult& result)
{
    std::ostringstream out;
    out << "run " << result.describe() << " after " << result.wall_seconds << " s (cpu " << result.cpu_seconds
        << " s, peak " << result.peak_memory_bytes << " bytes, " << result.isolation_note << "); output:\n"
        << result.output.substr(0, 2000);
    return out.str();
}

} // namespace grade_test
