// sandbox_probe: misbehaves on purpose, for the tests of run_sandboxed.
//
//   sandbox_probe sleep               sleeps forever
//   sandbox_probe spin                burns CPU time forever
//   sandbox_probe fork-storm MARKER   every process forks again and again (MARKER only tags
//                                     the processes, so that a test can look for leftovers)
//   sandbox_probe leave-child MARKER  starts a child that sleeps forever, then exits 0
//   sandbox_probe allocate            allocates and touches memory until that fails
//   sandbox_probe print               prints forever
//   sandbox_probe write PATH          creates PATH and writes a line into it
//   sandbox_probe big-file PATH       writes PATH until that fails
//   sandbox_probe segfault            writes through a null pointer
//   sandbox_probe exit N              exits with status N
//   sandbox_probe connect PORT        connects to 127.0.0.1:PORT
//
// Every mode that could harm the machine if the sandbox failed stops by itself at a bound
// well below the machine's limits (processes, memory), and says so.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/mman.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

namespace {

// At most this many processes in a fork storm (the machine's pid_max is far higher).
constexpr int fork_storm_bound = 2000;
// At most this much memory in an allocation storm.
constexpr std::size_t allocation_bound = std::size_t(4) << 30;

[[noreturn]] void sleep_forever()
{
    for (;;)
        pause();
}

[[noreturn]] void fork_storm()
{
    struct Shared {
        std::atomic<int> processes;
        std::atomic<bool> reported;
    };
    void* memory = mmap(nullptr, sizeof(Shared), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    if (memory == MAP_FAILED) {
        std::perror("mmap");
        std::exit(1);
    }
    // processes counts the probe and every child a fork returned: never a fork that is
    // still under way or about to fail.
    auto* shared = new (memory) Shared { { 1 }, { false } };
    for (;;) {
        if (shared->processes.load() >= fork_storm_bound) {
            if (!shared->reported.exchange(true)) {
                std::printf("fork storm stopped itself at %d processes\n", fork_storm_bound);
                std::fflush(stdout);
            }
            sleep_forever();
        }
        const pid_t pid = fork();
        if (pid < 0) {
            const int error = errno;
            if (!shared->reported.exchange(true)) {
                // Forks that returned to a parent not yet counting them are counted by now.
                usleep(200000);
                std::printf("fork failed at %d processes: %s\n", shared->processes.load(), std::strerror(error));
                std::fflush(stdout);
            }
            sleep_forever();
        }
        if (pid > 0)
            shared->processes.fetch_add(1);
        // Parent and child both go on forking.
    }
}

[[noreturn]] void allocate()
{
    constexpr std::size_t chunk = std::size_t(16) << 20;
    std::vector<std::unique_ptr<char[]>> blocks;
    for (std::size_t total = 0; total < allocation_bound; total += chunk) {
        blocks.emplace_back(new char[chunk]);
        std::memset(blocks.back().get(), 1, chunk);
    }
    std::printf("allocated %zu MiB without failing\n", allocation_bound >> 20);
    std::exit(0);
}

[[noreturn]] void print_forever()
{
    for (unsigned long line = 0;; ++line)
        std::printf("line %lu of endless output\n", line);
}

int write_file(const char* path)
{
    std::FILE* file = std::fopen(path, "w");
    if (!file) {
        std::printf("cannot create %s: %s\n", path, std::strerror(errno));
        return 1;
    }
    std::fputs("written by sandbox_probe\n", file);
    std::fclose(file);
    std::printf("wrote %s\n", path);
    return 0;
}

int write_big_file(const char* path)
{
    std::FILE* file = std::fopen(path, "w");
    if (!file) {
        std::printf("cannot create %s: %s\n", path, std::strerror(errno));
        return 1;
    }
    static char block[1 << 16];
    std::memset(block, 'x', sizeof block);
    for (std::size_t total = 0; total < allocation_bound; total += sizeof block)
        if (std::fwrite(block, 1, sizeof block, file) != sizeof block)
            break;
    std::printf("writing %s stopped: %s\n", path, std::strerror(errno));
    return 1;
}

int connect_to(int port)
{
    const int socket_fd = socket(AF_INET, SOCK_STREAM, 0);
    if (socket_fd < 0) {
        std::printf("cannot create a socket: %s\n", std::strerror(errno));
        return 1;
    }
    sockaddr_in address {};
    address.sin_family = AF_INET;
    address.sin_port = htons(static_cast<uint16_t>(port));
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (connect(socket_fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
        std::printf("cannot connect to 127.0.0.1:%d: %s\n", port, std::strerror(errno));
        close(socket_fd);
        return 1;
    }
    std::printf("connected to 127.0.0.1:%d\n", port);
    close(socket_fd);
    return 0;
}

} // namespace

int main(int argc, char** argv)
{
    const std::string mode = argc > 1 ? argv[1] : "";
    const char* argument = argc > 2 ? argv[2] : nullptr;
    if (mode == "sleep")
        sleep_forever();
    if (mode == "spin")
        for (volatile unsigned long i = 0;; i = i + 1) { }
    if (mode == "fork-storm" && argument)
        fork_storm();
    if (mode == "leave-child" && argument) {
        if (fork() == 0)
            sleep_forever();
        std::printf("left a child behind\n");
        return 0;
    }
    if (mode == "allocate")
        allocate();
    if (mode == "print")
        print_forever();
    if (mode == "write" && argument)
        return write_file(argument);
    if (mode == "big-file" && argument)
        return write_big_file(argument);
    if (mode == "segfault") {
        volatile int* volatile nowhere = nullptr;
        *nowhere = 1;
        return 0;
    }
    if (mode == "exit" && argument)
        return std::atoi(argument);
    if (mode == "connect" && argument)
        return connect_to(std::atoi(argument));
    std::fprintf(stderr,
        "usage: sandbox_probe sleep|spin|fork-storm MARKER|leave-child MARKER|allocate|print|"
        "write PATH|big-file PATH|segfault|exit N|connect PORT\n");
    return 2;
}
