#pragma once
// Runs a program without a shell (so a crash shows as a signal, not as a shell exit code) and
// captures its exit status, stdout and stderr. Test-only.
#include <string>
#include <vector>

namespace scantag::testing {

struct ProcessResult {
    int exitCode = -1;   // valid when !signalled
    bool signalled = false;
    int signal = 0;
    std::string out;
    std::string err;
};

ProcessResult runProcess(const std::string& program, const std::vector<std::string>& args);

// Starts a program without waiting (stdout and stderr to `logFile`); returns its pid, or -1.
int startProcess(const std::string& program, const std::vector<std::string>& args, const std::string& logFile);
// Sends `signal` to a started process and reaps it; the result has no output.
ProcessResult killAndReap(int pid, int signal);

} // namespace scantag::testing
