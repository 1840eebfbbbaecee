// kill -9 at random moments of a save: the project must always open with the last committed
// state (the generation the child last reported, or the one after if it died between commit and
// print), every point and row of that generation intact.
#include "project_crash_content.h"

#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <random>
#include <thread>

namespace fs = std::filesystem;
using namespace scantag;
using namespace scantag::project;
using namespace scantag::project::testing;

namespace {

const std::string kChild = std::string(SCANTAG_BIN_DIR) + "/project_crash_child";

struct ChildRun {
    std::string out;
    bool killed = false;
    int exitCode = -1;
};

// Runs the child; kills it with SIGKILL after `killAfter` unless it is negative (run to the end).
ChildRun runChild(const fs::path& file, std::chrono::microseconds killAfter, const std::string& count = "") {
    int pipeFd[2];
    if (pipe(pipeFd) != 0) throw std::runtime_error("pipe");
    const pid_t pid = fork();
    if (pid == 0) {
        dup2(pipeFd[1], 1);
        close(pipeFd[0]);
        close(pipeFd[1]);
        std::vector<char*> argv{const_cast<char*>(kChild.c_str()), const_cast<char*>(file.c_str())};
        if (!count.empty()) argv.push_back(const_cast<char*>(count.c_str()));
        argv.push_back(nullptr);
        execv(kChild.c_str(), argv.data());
        _exit(127);
    }
    close(pipeFd[1]);
    if (killAfter.count() >= 0) {
        std::this_thread::sleep_for(killAfter);
        kill(pid, SIGKILL);
    }
    ChildRun r;
    char buf[4096];
    for (ssize_t n; (n = read(pipeFd[0], buf, sizeof buf)) > 0;) r.out.append(buf, std::size_t(n));
    close(pipeFd[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    r.killed = WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
    if (WIFEXITED(status)) r.exitCode = WEXITSTATUS(status);
    return r;
}

long lastCommitted(const std::string& out) {
    const auto at = out.rfind("committed ");
    return at == std::string::npos ? -1 : std::stol(out.substr(at + 10));
}

} // namespace

TEST(ProjectCrash, KillNineFiftyTimesAlwaysLeavesTheLastCommittedState) {
    const fs::path dir = fs::path(SCANTAG_TEST_TMP) / "project-crash";
    fs::create_directories(dir);
    const fs::path file = dir / "crash.stproj";
    for (const char* s : {"", "-wal", "-shm", ".creating"}) fs::remove(file.string() + s);

    // Calibrate: how long do two saves take on this (shared, noisy) machine?
    const auto t0 = std::chrono::steady_clock::now();
    const auto calib = runChild(file, std::chrono::microseconds(-1), "2");
    ASSERT_EQ(calib.exitCode, 0) << calib.out;
    ASSERT_EQ(lastCommitted(calib.out), 2);
    const auto perSave = (std::chrono::steady_clock::now() - t0) / 2;
    const auto window = std::chrono::duration_cast<std::chrono::microseconds>(perSave * 2);

    std::mt19937_64 rng(7);
    long expectedAtLeast = 2;
    int killsWithFileOpen = 0, recreated = 0;
    for (int round = 0; round < 50; ++round) {
        if (round % 10 == 9) {
            // Also kill during creation: no file, or a complete one, never half a project.
            for (const char* s : {"", "-wal", "-shm"}) fs::remove(file.string() + s);
            expectedAtLeast = 0;
            ++recreated;
        }
        const auto delay = std::chrono::microseconds(std::int64_t(rng() % std::uint64_t(window.count() + 1)));
        const auto run = runChild(file, delay);
        ASSERT_TRUE(run.killed) << "round " << round << ": the child ended by itself: " << run.out;
        const long reported = lastCommitted(run.out);
        if (reported > expectedAtLeast) expectedAtLeast = reported;

        // Checked before anything else opens the file: a WAL left behind means the child died with
        // the project open (mid-save, or between saves), not after a clean close.
        if (fs::exists(file.string() + "-wal") && fs::file_size(file.string() + "-wal") > 0) ++killsWithFileOpen;
        if (!fs::exists(file)) {
            ASSERT_EQ(reported, -1) << "round " << round << ": a commit was reported but no file exists";
            continue;
        }
        auto content = loadProject(file);
        ASSERT_TRUE(content) << "round " << round << ": " << content.error().describe();
        const auto gen = content->metadata.count("generation") ? std::stol(content->metadata.at("generation")) : 0;
        // Reported commits are durable; at most one more committed before the child could say so.
        ASSERT_GE(gen, expectedAtLeast) << "round " << round;
        ASSERT_LE(gen, std::max(expectedAtLeast, reported) + 1) << "round " << round;
        if (gen == 0) {
            EXPECT_TRUE(content->scans.empty()) << "round " << round;
        } else {
            ASSERT_EQ(contentDifference(crashContent(std::uint64_t(gen)), *content), "") << "round " << round;
        }
        expectedAtLeast = gen;
    }
    EXPECT_EQ(recreated, 5);
    // Most kills hit the child while it held the file open.
    EXPECT_GT(killsWithFileOpen, 10);
}
