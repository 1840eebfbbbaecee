#pragma once
// The oracle tests compare our readers with outside ones (web-e57, @loaders.gl/las, node-epc,
// Open3D). On a developer's machine a missing reader skips its test; under CI (CI=true, as GitHub
// Actions, GitLab and most runners set it) the set-up installs them all, so a missing one means the
// set-up broke and the comparison would silently stop running: the test fails instead.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string_view>

namespace scantag::testing {

inline bool oraclesRequired() {
    const char* ci = std::getenv("CI");
    if (!ci) return false;
    const std::string_view v(ci);
    return v == "true" || v == "1" || v == "yes";
}

} // namespace scantag::testing

// In a TEST body: skip, or fail under CI, because the outside reader is missing.
#define SCANTAG_ORACLE_MISSING(why)                                                                      \
    do {                                                                                                  \
        if (::scantag::testing::oraclesRequired())                                                         \
            GTEST_FAIL() << "outside reader missing under CI=true (run installer/oracles.sh): " << why;    \
        else                                                                                              \
            GTEST_SKIP() << why;                                                                          \
    } while (0)
