#include "RunProcess.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>

namespace scantag::testing {

namespace {
std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// In the forked child: becomes `program`, or exits 127 as a shell would.
[[noreturn]] void execOrExit(const std::string& program, const std::vector<std::string>& args) {
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(program.c_str()));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(program.c_str(), argv.data());
    _exit(127);
}
} // namespace

ProcessResult runProcess(const std::string& program, const std::vector<std::string>& args) {
    char outName[] = "/tmp/scantag-test-out-XXXXXX";
    char errName[] = "/tmp/scantag-test-err-XXXXXX";
    const int outFd = mkstemp(outName);
    const int errFd = mkstemp(errName);
    ProcessResult r;
    const pid_t pid = fork();
    if (pid == 0) {
        dup2(outFd, 1);
        dup2(errFd, 2);
        execOrExit(program, args);
    }
    int status = 0;
    waitpid(pid, &status, 0);
    close(outFd);
    close(errFd);
    if (WIFSIGNALED(status)) {
        r.signalled = true;
        r.signal = WTERMSIG(status);
    } else {
        r.exitCode = WEXITSTATUS(status);
    }
    r.out = slurp(outName);
    r.err = slurp(errName);
    std::remove(outName);
    std::remove(errName);
    return r;
}

int startProcess(const std::string& program, const std::vector<std::string>& args, const std::string& logFile) {
    const pid_t pid = fork();
    if (pid == 0) {
        const int fd = open(logFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd >= 0) {
            dup2(fd, 1);
            dup2(fd, 2);
        }
        execOrExit(program, args);
    }
    return pid;
}

ProcessResult killAndReap(int pid, int signal) {
    ProcessResult r;
    if (pid <= 0) return r;
    kill(pid, signal);
    int status = 0;
    waitpid(pid, &status, 0);
    if (WIFSIGNALED(status)) {
        r.signalled = true;
        r.signal = WTERMSIG(status);
    } else {
        r.exitCode = WEXITSTATUS(status);
    }
    return r;
}

} // namespace scantag::testing
