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

} // namespace scantag::testing
