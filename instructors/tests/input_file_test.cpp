// Input files: the checks every reader makes before it opens a file (regular files only,
// decoded sizes against the memory, byte counts), and each reader refusing a named pipe,
// a folder and a device by name instead of blocking or reading forever.
//
// Sections: helpers · the checks · every reader refuses what is not a regular file
#include "test_support.h"

#include <cglib/core/image.h>
#include <cglib/core/input_file.h>
#include <cglib/core/pfm.h>
#include <cglib/rt/scene_file.h>

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <future>
#include <sstream>
#include <string>

namespace {

using cglib_test::scratch_dir;

// =========================================================================================
// Helpers
// =========================================================================================

/// Sets an environment variable for the lifetime of the guard.
class ScopedEnvironment
{
public:
    ScopedEnvironment(const char* name, const std::string& value)
        : m_name(name)
    {
        if (const char* old = std::getenv(name))
            m_old = old;
        ::setenv(name, value.c_str(), 1);
    }
    ~ScopedEnvironment()
    {
        if (m_old.empty())
            ::unsetenv(m_name);
        else
            ::setenv(m_name, m_old.c_str(), 1);
    }
    ScopedEnvironment(const ScopedEnvironment&) = delete;
    ScopedEnvironment& operator=(const ScopedEnvironment&) = delete;

private:
    const char* m_name;
    std::string m_old;
};

std::string make_fifo(const std::filesystem::path& path)
{
    EXPECT_EQ(::mkfifo(path.c_str(), 0600), 0) << "mkfifo " << path;
    return path.string();
}

/// Runs `load`, which must throw std::runtime_error whose message starts with `subject` and
/// contains `problem`. A load that blocks on the named pipe `fifo` fails the test after
/// 20 seconds instead of hanging it: a writer then opens the pipe, which lets the blocked
/// reader go on.
void expect_refused_at_once(
    const std::function<void()>& load, const std::string& fifo, const std::string& subject, const std::string& problem)
{
    auto result = std::async(std::launch::async, [&]() -> std::string {
        try {
            load();
        } catch (const std::runtime_error& e) {
            return e.what();
        }
        return "(no exception)";
    });
    if (result.wait_for(std::chrono::seconds(20)) != std::future_status::ready) {
        ADD_FAILURE() << "the load blocked on the named pipe " << fifo;
        const int writer = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
        if (writer >= 0)
            ::close(writer);
    }
    const std::string message = result.get();
    EXPECT_EQ(message.rfind(subject + ": ", 0), 0u) << "the message does not start with " << subject << ": " << message;
    EXPECT_NE(message.find(problem), std::string::npos) << "expected '" << problem << "' in: " << message;
}

std::uint64_t meminfo_total_bytes()
{
    std::ifstream meminfo("/proc/meminfo");
    std::string key;
    std::uint64_t kib = 0;
    std::string unit;
    while (meminfo >> key >> kib >> unit)
        if (key == "MemTotal:")
            return kib * 1024;
    return 0;
}

std::string write_file(const std::filesystem::path& path, const std::string& content)
{
    std::ofstream(path, std::ios::binary) << content;
    return path.string();
}

} // namespace

// =========================================================================================
// The checks
// =========================================================================================

TEST(InputFile, RegularFileIsAccepted)
{
    const auto dir = scratch_dir();
    const std::string path = write_file(dir / "a.txt", "text");
    EXPECT_EQ(cglib::regular_file_problem(path), "");
    EXPECT_EQ(cglib::regular_file_size(path), 4u);
    const auto link = dir / "link";
    std::filesystem::create_symlink(path, link);
    EXPECT_EQ(cglib::regular_file_problem(link.string()), "") << "a symbolic link to a regular file";
}

TEST(InputFile, EachKindOfSpecialFileIsNamed)
{
    const auto dir = scratch_dir();
    EXPECT_EQ(cglib::regular_file_problem(make_fifo(dir / "pipe")), "is a named pipe, not a regular file");
    EXPECT_EQ(cglib::regular_file_problem(dir.string()), "is a folder, not a regular file");
    EXPECT_EQ(cglib::regular_file_problem("/dev/zero"), "is a character device, not a regular file");
    EXPECT_EQ(cglib::regular_file_problem((dir / "missing").string()), "no such file");
    EXPECT_EQ(cglib::regular_file_problem((dir / "missing" / "deeper").string()), "no such file");
    EXPECT_EQ(cglib::regular_file_problem(""), "no such file (the name is empty)");
    std::filesystem::create_symlink(dir / "nowhere", dir / "dangling");
    EXPECT_EQ(cglib::regular_file_problem((dir / "dangling").string()), "no such file");
}

TEST(InputFile, RequireRegularFileNamesThePathFirst)
{
    const std::string fifo = make_fifo(scratch_dir() / "pipe");
    try {
        cglib::require_regular_file(fifo);
        FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()), fifo + ": is a named pipe, not a regular file");
    }
}

TEST(InputFile, PhysicalMemoryIsWhatTheKernelReports)
{
    // sysconf counts pages, /proc/meminfo kibibytes: they agree to within a page.
    const std::uint64_t reference = meminfo_total_bytes();
    ASSERT_GT(reference, 0u) << "/proc/meminfo has no MemTotal";
    const std::uint64_t memory = cglib::physical_memory_bytes();
    EXPECT_LE(memory > reference ? memory - reference : reference - memory, 4096u)
        << "physical_memory_bytes() = " << memory << ", MemTotal = " << reference;
}

TEST(InputFile, ImageMemoryLimitIsThePhysicalMemoryUnlessLowered)
{
    ::unsetenv("CGLIB_MAX_IMAGE_BYTES");
    EXPECT_EQ(cglib::image_memory_limit(), cglib::physical_memory_bytes());
    const std::uint64_t memory = cglib::physical_memory_bytes();
    EXPECT_EQ(cglib::image_memory_problem("x", memory), "");
    EXPECT_NE(cglib::image_memory_problem("x", memory + 1).find("of memory this machine has"), std::string::npos);
    {
        const ScopedEnvironment lowered("CGLIB_MAX_IMAGE_BYTES", "1M");
        EXPECT_EQ(cglib::image_memory_limit(), 1u << 20);
        EXPECT_EQ(cglib::image_memory_problem("x", 1u << 20), "");
        EXPECT_EQ(cglib::image_memory_problem("a 1x1 image", (1u << 20) + 1),
            "decoding a 1x1 image needs 1.0 MiB, more than the 1.0 MiB that CGLIB_MAX_IMAGE_BYTES allows");
    }
    {
        // The variable can only lower the limit.
        const ScopedEnvironment raised("CGLIB_MAX_IMAGE_BYTES", std::to_string(memory) + "0");
        EXPECT_EQ(cglib::image_memory_limit(), memory);
    }
    const ScopedEnvironment malformed("CGLIB_MAX_IMAGE_BYTES", "lots");
    EXPECT_THROW(cglib::image_memory_limit(), std::runtime_error);
}

TEST(InputFile, ByteCountsTakeBinaryUnits)
{
    EXPECT_EQ(cglib::parse_byte_count("N", "0"), 0u);
    EXPECT_EQ(cglib::parse_byte_count("N", "2147483648"), 2147483648u);
    EXPECT_EQ(cglib::parse_byte_count("N", "64K"), 64u << 10);
    EXPECT_EQ(cglib::parse_byte_count("N", "3m"), 3u << 20);
    EXPECT_EQ(cglib::parse_byte_count("N", "2GiB"), std::uint64_t(2) << 30);
    EXPECT_EQ(cglib::parse_byte_count("N", "5GB"), std::uint64_t(5) << 30);
    EXPECT_EQ(cglib::parse_byte_count("N", "1T"), std::uint64_t(1) << 40);
    EXPECT_EQ(cglib::parse_byte_count("N", "18446744073709551615"), UINT64_MAX);
    for (const char* bad : { "", "G", "-1", "1.5G", "1 G", "1X", "1GG", "18446744073709551616", "17179869184G" }) {
        SCOPED_TRACE(bad);
        try {
            cglib::parse_byte_count("CGLIB_X", bad);
            ADD_FAILURE() << "accepted";
        } catch (const std::runtime_error& e) {
            EXPECT_EQ(std::string(e.what()).rfind(std::string("CGLIB_X: '") + bad + "'", 0), 0u) << e.what();
        }
    }
}

TEST(InputFile, BytesAreDescribedInBinaryUnits)
{
    EXPECT_EQ(cglib::describe_bytes(0), "0 bytes");
    EXPECT_EQ(cglib::describe_bytes(1023), "1023 bytes");
    EXPECT_EQ(cglib::describe_bytes(1024), "1.0 KiB");
    EXPECT_EQ(cglib::describe_bytes(300u << 20), "300.0 MiB");
    EXPECT_EQ(cglib::describe_bytes(std::uint64_t(3) << 29), "1.5 GiB");
}

// =========================================================================================
// Every reader refuses what is not a regular file
// =========================================================================================

TEST(InputFile, ImageLoadRefusesANamedPipeAtOnce)
{
    for (const char* name : { "pipe.png", "pipe.pfm", "pipe.jpg", "pipe" }) {
        SCOPED_TRACE(name);
        const std::string fifo = make_fifo(scratch_dir() / name);
        expect_refused_at_once([&] { Image::load(fifo); }, fifo, fifo, "is a named pipe, not a regular file");
    }
}

TEST(InputFile, ReadPfmRefusesANamedPipeAtOnce)
{
    const std::string fifo = make_fifo(scratch_dir() / "pipe.pfm");
    expect_refused_at_once([&] { cglib::read_pfm(fifo); }, fifo, fifo, "is a named pipe, not a regular file");
}

TEST(InputFile, ImageLoadRefusesFoldersAndDevices)
{
    const std::string dir = (scratch_dir() / "folder.png").string();
    std::filesystem::create_directories(dir);
    expect_refused_at_once([&] { Image::load(dir); }, "", dir, "is a folder, not a regular file");
    expect_refused_at_once([&] { Image::load("/dev/zero"); }, "", "/dev/zero", "is a character device");
    expect_refused_at_once([&] { cglib::read_pfm("/dev/zero"); }, "", "/dev/zero", "is a character device");
}

TEST(InputFile, SceneLoaderRefusesANamedPipeAtOnce)
{
    for (const char* name : { "pipe.gltf", "pipe.glb" }) {
        SCOPED_TRACE(name);
        const std::string fifo = make_fifo(scratch_dir() / name);
        expect_refused_at_once([&] { cglib::load_scene(fifo); }, fifo, fifo, "is a named pipe, not a regular file");
    }
    expect_refused_at_once([] { cglib::load_scene("/dev/zero"); }, "", "/dev/zero", "is a character device");
}

TEST(InputFile, SceneLoaderRefusesABufferThatIsNotARegularFile)
{
    const auto dir = scratch_dir();
    const std::string fifo = make_fifo(dir / "pipe.bin");
    std::filesystem::create_directories(dir / "folder.bin");
    for (const auto& [uri, problem] :
        { std::pair<std::string, std::string> { "pipe.bin", "it is a named pipe, not a regular file" },
            { "folder.bin", "it is a folder, not a regular file" } }) {
        SCOPED_TRACE(uri);
        const std::string scene = write_file(dir / "scene.gltf",
            R"({"asset": {"version": "2.0"},
          "buffers": [{"byteLength": 72, "uri": ")"
                + uri + R"("}]})");
        expect_refused_at_once(
            [&] { cglib::load_scene(scene); }, fifo, scene, "refused the external URI '" + uri + "': " + problem);
    }
}
