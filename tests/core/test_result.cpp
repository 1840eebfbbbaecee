#include "core/base/Result.h"
#include "core/tasks/TaskContext.h"

#include <gtest/gtest.h>

using namespace scantag;

TEST(Result, HoldsValueOrError) {
    Result<int> a = 42;
    ASSERT_TRUE(a.ok());
    EXPECT_EQ(*a, 42);
    EXPECT_THROW((void)a.error(), std::logic_error);

    Result<int> b = makeError(ErrorCode::MalformedFile, "PTX reader: a.ptx: line 3: expected 4 numbers");
    ASSERT_FALSE(b.ok());
    EXPECT_EQ(b.error().code, ErrorCode::MalformedFile);
    EXPECT_EQ(b.error().describe(), "malformed file: PTX reader: a.ptx: line 3: expected 4 numbers");
    EXPECT_THROW((void)b.value(), std::logic_error);
}

TEST(Result, VoidStatus) {
    Status ok;
    EXPECT_TRUE(ok.ok());
    Status bad = makeError(ErrorCode::Cancelled, "sim: cancelled");
    EXPECT_FALSE(bad);
    EXPECT_EQ(bad.error().code, ErrorCode::Cancelled);
}

TEST(TaskContext, SubRangeMapsProgressAndSharesStop) {
    std::stop_source src;
    std::vector<double> seen;
    TaskContext ctx{src.get_token(), [&](double f) { seen.push_back(f); }, {}};
    TaskContext child = ctx.sub(0.5, 1.0);
    child.report(0.0);
    child.report(0.5);
    child.report(2.0); // clamped
    ASSERT_EQ(seen.size(), 3u);
    EXPECT_DOUBLE_EQ(seen[0], 0.5);
    EXPECT_DOUBLE_EQ(seen[1], 0.75);
    EXPECT_DOUBLE_EQ(seen[2], 1.0);
    EXPECT_FALSE(child.cancelled());
    src.request_stop();
    EXPECT_TRUE(child.cancelled());
}
