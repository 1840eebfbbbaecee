#include "core/view/LevelOfDetail.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

using namespace scantag::view;

TEST(ViewLod, UnderBudgetKeepsEverything) {
    const auto all = stratifiedSubset(10, 100, 1);
    ASSERT_EQ(all.size(), 10u);
    for (std::uint32_t i = 0; i < 10; ++i) EXPECT_EQ(all[i], i);
}

TEST(ViewLod, SubsetIsSortedUniqueStratifiedAndDeterministic) {
    const std::size_t n = 1'000'003, budget = 1000;
    const auto s = stratifiedSubset(n, budget, 42);
    ASSERT_EQ(s.size(), budget);
    EXPECT_TRUE(std::is_sorted(s.begin(), s.end()));
    EXPECT_EQ(std::adjacent_find(s.begin(), s.end()), s.end());
    // Exactly one index per stratum: every window of n / budget points is represented.
    for (std::size_t k = 0; k < budget; ++k) {
        EXPECT_GE(s[k], k * n / budget);
        EXPECT_LT(s[k], (k + 1) * n / budget);
    }
    EXPECT_EQ(s, stratifiedSubset(n, budget, 42));
    EXPECT_NE(s, stratifiedSubset(n, budget, 43));
}

TEST(ViewLod, SubsetIsNotAFixedStride) {
    // A fixed stride would alias with a scanner's regular grid; the random offset per stratum
    // must actually vary.
    const auto s = stratifiedSubset(100'000, 1000, 7);
    std::vector<std::uint32_t> offsets;
    for (std::size_t k = 0; k < s.size(); ++k) offsets.push_back(s[k] - std::uint32_t(k * 100));
    std::sort(offsets.begin(), offsets.end());
    const auto distinct = std::unique(offsets.begin(), offsets.end()) - offsets.begin();
    EXPECT_GT(distinct, 50);
}

TEST(ViewLod, SplitBudgetIsProportionalAndExact) {
    const std::size_t sizes[] = {1000, 3000, 0, 6000};
    const auto share = splitBudget(sizes, 1000);
    ASSERT_EQ(share.size(), 4u);
    EXPECT_EQ(share[0], 100u);
    EXPECT_EQ(share[1], 300u);
    EXPECT_EQ(share[2], 0u);
    EXPECT_EQ(share[3], 600u);

    const std::size_t odd[] = {1, 1, 1};
    const auto oddShare = splitBudget(odd, 2);
    EXPECT_EQ(std::accumulate(oddShare.begin(), oddShare.end(), std::size_t(0)), 2u);
    EXPECT_EQ(oddShare[0], 1u);
    EXPECT_EQ(oddShare[1], 1u);
    EXPECT_EQ(oddShare[2], 0u);

    const std::size_t small[] = {5, 7};
    const auto all = splitBudget(small, 100);
    EXPECT_EQ(all[0], 5u);
    EXPECT_EQ(all[1], 7u);
}
