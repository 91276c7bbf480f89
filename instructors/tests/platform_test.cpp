// platform: the calls that differ between operating systems, where a test can tell.
#include <cglib/core/platform.h>

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

TEST(Platform, ProcessIsRunningWhileItRuns)
{
    EXPECT_TRUE(cglib::platform::process_is_running(cglib::platform::process_id()));
    EXPECT_EQ(cglib::platform::process_id(), static_cast<unsigned long>(::getpid()));
}

TEST(Platform, ProcessIsNotRunningOnceItHasEnded)
{
    const pid_t child = ::fork();
    if (child == 0)
        ::_exit(0);
    ASSERT_GT(child, 0);
    ASSERT_EQ(::waitpid(child, nullptr, 0), child);
    EXPECT_FALSE(cglib::platform::process_is_running(static_cast<unsigned long>(child)));
}

TEST(Platform, IdsThatNameNoSingleProcessCountAsRunning)
{
    // kill() would address process groups with these; the caller must never take them as ended.
    EXPECT_TRUE(cglib::platform::process_is_running(0));
    EXPECT_TRUE(cglib::platform::process_is_running(static_cast<unsigned long>(-1)));
    EXPECT_TRUE(cglib::platform::process_is_running(1ul << 40));
}
