#include "core/params/ParameterSet.h"

#include <gtest/gtest.h>

using namespace scantag;

static ParameterSet makeSet() {
    return ParameterSet("detect", {
        ParamSpec::real("voxel_size_m", "Voxel size", "m", 0.015, 0.001, 0.5),
        ParamSpec::integer("max_walls", "Max walls", "", 32, 1, 1000),
        ParamSpec::boolean("remove_outliers", "Remove outliers", true),
        ParamSpec::choice("colour_by", "Colour by", {"intensity", "rgb", "scan", "height"}, "intensity"),
    });
}

TEST(ParameterSet, DefaultsTypesAndRanges) {
    auto p = makeSet();
    EXPECT_DOUBLE_EQ(p.getDouble("voxel_size_m"), 0.015);
    EXPECT_TRUE(p.assign("voxel_size_m=0.02").ok());
    EXPECT_DOUBLE_EQ(p.getDouble("voxel_size_m"), 0.02);
    auto bad = p.assign("voxel_size_m=2");
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().message.find("voxel_size_m"), std::string::npos);
    EXPECT_NE(bad.error().message.find("outside"), std::string::npos);
    EXPECT_DOUBLE_EQ(p.getDouble("voxel_size_m"), 0.02); // unchanged by the failed set
    EXPECT_FALSE(p.assign("max_walls=3.5").ok());
    EXPECT_FALSE(p.assign("colour_by=rainbow").ok());
    EXPECT_FALSE(p.assign("nonsense=1").ok());
    EXPECT_FALSE(p.assign("no-equals-sign").ok());
    EXPECT_TRUE(p.assign("remove_outliers=off").ok());
    EXPECT_FALSE(p.getBool("remove_outliers"));
}

TEST(ParameterSet, JsonRoundTripIsAllOrNothing) {
    auto p = makeSet();
    ASSERT_TRUE(p.assign("max_walls=7").ok());
    ASSERT_TRUE(p.assign("colour_by=height").ok());
    auto q = makeSet();
    ASSERT_TRUE(q.fromJson(p.toJson()).ok());
    EXPECT_EQ(q.getInt("max_walls"), 7);
    EXPECT_EQ(q.getString("colour_by"), "height");
    EXPECT_FALSE(q.fromJson(R"({"name":"detect","values":{"max_walls":3,"voxel_size_m":99}})").ok());
    EXPECT_EQ(q.getInt("max_walls"), 7); // rejected as a whole
    EXPECT_FALSE(q.fromJson("not json").ok());
}
