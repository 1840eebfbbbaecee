#pragma once
// gtest helpers shared by the project-file tests (core and GUI): a Result that prints its error
// when it fails, and a file's exact bytes (to show a refused file was never modified).
#include "core/base/Result.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace scantag::project::testing {

template <typename T>
::testing::AssertionResult isOk(const Result<T>& r) {
    if (r) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << r.error().describe();
}

inline std::string readAll(const std::filesystem::path& f) {
    std::ifstream in(f, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

} // namespace scantag::project::testing
