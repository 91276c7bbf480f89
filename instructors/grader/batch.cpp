#include "batch.h"

#include "atomic_write.h"
#include "content_hash.h"
#include "report_json.h"

#include <fcntl.h>
#include <sched.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <exception>
#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace grade {
namespace fs = std::filesystem;

int default_jobs(std::size_t memory_per_job)
{
    cpu_set_t set;
    int cores = int(std::max(1u, std::thread::hardware_concurrency()));
    if (sched_getaffinity(0, sizeof set, &set) == 0)
        cores = std::max(1, CPU_COUNT(&set));
    const long pages = sysconf(_SC_PHYS_PAGES), page_size = sysconf(_SC_PAGESIZE);
    if (pages <= 0 || page_size <= 0 || memory_per_job == 0)
        return cores;
    const double fit = double(pages) * double(page_size) / double(memory_per_job);
    return std::max(1, std::min(cores, int(fit)));
}

namespace {

// What a result depends on besides the submission: the grader, the recipe and every file it
// links, and the limits.
std::string build_identity(const GradeSettings& settings, const BatchSettings& batch)
{
    std::ostringstream parts;
    parts << "grader " << sha256_of_file(batch.grader) << "\n";
    const Recipe& recipe = settings.recipe;
    parts << "compiler " << recipe.compiler << "\n";
    for (const std::string& flag : recipe.compile_flags)
        parts << "flag " << flag << "\n";
    for (const std::string& object : recipe.objects)
        parts << "object " << sha256_of_file(object) << "\n";
    for (const std::string& item : recipe.link_items) {
        std::error_code error;
        parts << "link " << (fs::is_regular_file(item, error) ? sha256_of_file(item) : item) << "\n";
    }
    const auto limits = [&](const char* name, const RunLimits& l) {
        parts << name << " " << l.cpu_seconds << " " << l.wall_seconds << " " << l.memory_bytes << " " << l.output_bytes
              << "\n";
    };
    limits("compile", settings.compile_limits);
    limits("test", settings.test_limits);
    parts << "build_seconds " << settings.build_seconds << "\n";
    return sha256_hex(parts.str());
}

std::string read_text(const fs::path& file)
{
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return in ? text.str() : std::string();
}

// User ids for the sandboxes of `count` jobs that no other job, and no other grader on this
// machine, uses now (a caller that is root runs each program as such a user). The limit on
// processes counts per user, so a fork storm in one job must not take the processes of
// another. Each id is claimed by a lock on a file of its own in the temporary folder, which
// the system releases when this process ends. The ids are `first` and the 63 below it (the
// sandbox's tests use ids further down).
std::vector<unsigned> claim_sandbox_ids(unsigned first, int count)
{
    std::vector<unsigned> ids;
    for (unsigned n = 0; int(ids.size()) < count && n < 64; ++n) {
        const unsigned id = first - n;
        const fs::path lock = fs::temp_directory_path() / ("cglib-grade-sandbox-" + std::to_string(id) + ".lock");
        const int fd = open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0600);
        if (fd < 0)
            continue;
        if (flock(fd, LOCK_EX | LOCK_NB) == 0)
            ids.push_back(id); // the descriptor stays open: the claim lasts as long as the process
        else
            close(fd);
    }
    if (int(ids.size()) < count)
        throw std::runtime_error(fs::temp_directory_path().string() + ": cannot claim a user id for each of "
            + std::to_string(count) + " sandboxes (cglib-grade-sandbox-*.lock)");
    return ids;
}

} // namespace

std::vector<SubmissionResult> grade_batch(const std::vector<std::string>& files, const GradeSettings& settings,
    const std::vector<Check>& checks, const BatchSettings& batch)
{
    std::string identity;
    if (!batch.cache_dir.empty()) {
        identity = build_identity(settings, batch);
        std::error_code error;
        fs::create_directories(batch.cache_dir, error);
        if (error)
            throw std::runtime_error(batch.cache_dir.string() + ": cannot make the cache folder: " + error.message());
    }

    const int jobs = std::max(1, std::min<int>(batch.jobs, int(files.size())));
    std::vector<GradeSettings> settings_of_job(size_t(jobs), settings);
    if (geteuid() == 0) {
        const std::vector<unsigned> ids = claim_sandbox_ids(settings.sandbox.sandbox_uid, jobs);
        for (int j = 0; j < jobs; ++j)
            settings_of_job[size_t(j)].sandbox.sandbox_uid = settings_of_job[size_t(j)].sandbox.sandbox_gid
                = ids[size_t(j)];
    }

    std::vector<SubmissionResult> results(files.size());
    std::atomic<size_t> next { 0 };
    std::mutex mutex; // for stderr and the first error
    std::exception_ptr failure;
    std::atomic<bool> failed { false };
    const auto work = [&](int job) {
        for (size_t i = next++; i < files.size() && !failed; i = next++) {
            try {
                fs::path cached;
                if (!identity.empty() && fs::is_regular_file(files[i])) {
                    cached = batch.cache_dir / (sha256_hex(identity + "\n" + sha256_of_file(files[i])) + ".json");
                    const std::string record = read_text(cached);
                    try {
                        if (!record.empty()) {
                            results[i] = read_cache_record(record, files[i]);
                            std::lock_guard<std::mutex> lock(mutex);
                            std::fprintf(stderr, "grade: %s (graded before, from the cache)\n", files[i].c_str());
                            continue;
                        }
                    } catch (const std::runtime_error&) {
                        // A record this grader cannot read is graded again and replaced.
                    }
                }
                {
                    std::lock_guard<std::mutex> lock(mutex);
                    std::fprintf(stderr, "grade: %s\n", files[i].c_str());
                }
                results[i] = grade_submission(files[i], settings_of_job[size_t(job)], checks);
                if (!cached.empty())
                    write_atomically(cached, cache_record(results[i]));
            } catch (const std::exception& error) {
                std::lock_guard<std::mutex> lock(mutex);
                if (!failure)
                    failure = std::make_exception_ptr(std::runtime_error(files[i] + ": " + error.what()));
                failed = true;
            }
        }
    };
    std::vector<std::thread> workers;
    for (int j = 1; j < jobs; ++j)
        workers.emplace_back(work, j);
    work(0);
    for (std::thread& worker : workers)
        worker.join();
    if (failure)
        std::rethrow_exception(failure);
    return results;
}

} // namespace grade
