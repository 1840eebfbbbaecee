// ParamTable: one declaration per parameter gives the set, the struct defaults and the read-back.
#include "core/params/ParamTable.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace scantag {
namespace {

struct Fit {
    Fit();
    double bandM;
    int minPoints;
    bool robust;
    std::string method;
    double notAParameter = 7.5;
};
struct Plate {
    Plate();
    double bandM;
    std::size_t minPoints;
};

const ParamTable& table() {
    static const ParamTable t = ParamTable("toy")
        .add(ParamSpec::real("band_m", "Band", "m", 0.02, 0.001, 0.5, "Inlier half-band"), &Fit::bandM, &Plate::bandM)
        .add(ParamSpec::integer("min_points", "Minimum points", "", 25, 3, 1000), &Fit::minPoints)
        .add(ParamSpec::integer("plate_min_points", "Plate minimum points", "", 60, 3, 1000), &Plate::minPoints)
        .add(ParamSpec::boolean("robust", "Robust", true), &Fit::robust)
        .add(ParamSpec::choice("method", "Method", {"ransac", "lsq"}, "ransac"), &Fit::method);
    return t;
}
Fit::Fit() { table().defaults(*this); }
Plate::Plate() { table().defaults(*this); }

TEST(ParamTable, TheSetTheDefaultsAndTheReadComeFromTheRows) {
    const ParameterSet set = table().parameters();
    EXPECT_EQ(set.name(), "toy");
    ASSERT_EQ(set.specs().size(), 5u);
    EXPECT_EQ(set.specs()[0].name, "band_m");
    EXPECT_EQ(set.specs()[0].unit, "m");
    EXPECT_EQ(set.specs()[0].help, "Inlier half-band");
    EXPECT_EQ(set.getDouble("band_m"), 0.02);

    const Fit fit;
    EXPECT_EQ(fit.bandM, 0.02);
    EXPECT_EQ(fit.minPoints, 25);
    EXPECT_TRUE(fit.robust);
    EXPECT_EQ(fit.method, "ransac");
    EXPECT_EQ(fit.notAParameter, 7.5);
    const Plate plate;
    EXPECT_EQ(plate.bandM, 0.02); // one row, two structs
    EXPECT_EQ(plate.minPoints, 60u);

    ParameterSet edited = set;
    ASSERT_TRUE(edited.assign("band_m=0.03").ok());
    ASSERT_TRUE(edited.assign("min_points=40").ok());
    ASSERT_TRUE(edited.assign("robust=false").ok());
    ASSERT_TRUE(edited.assign("method=lsq").ok());
    const Fit read = table().read<Fit>(edited);
    EXPECT_EQ(read.bandM, 0.03);
    EXPECT_EQ(read.minPoints, 40);
    EXPECT_FALSE(read.robust);
    EXPECT_EQ(read.method, "lsq");
    EXPECT_EQ(table().read<Plate>(edited).bandM, 0.03);
    EXPECT_EQ(table().read<Plate>(edited).minPoints, 60u);
}

TEST(ParamTable, ASetWithoutTheRowsNamesIsRefusedOnRead) {
    EXPECT_THROW(table().read<Fit>(ParameterSet("other", {})), std::out_of_range);
}

TEST(ParamTable, DeclarationMistakesAreCaughtWhenTheTableIsBuilt) {
    auto build = [](auto&& f) { ParamTable t("bad"); f(t); };
    EXPECT_THROW(build([](ParamTable& t) { t.add(ParamSpec::real("band_m", "Band", "m", 0.9, 0.001, 0.5), &Fit::bandM); }),
                 std::logic_error); // default outside the range
    EXPECT_THROW(build([](ParamTable& t) {
                     t.add(ParamSpec::real("band_m", "Band", "m", 0.02, 0.001, 0.5), &Fit::bandM);
                     t.add(ParamSpec::real("band_m", "Band again", "m", 0.02, 0.001, 0.5), &Plate::bandM);
                 }),
                 std::logic_error); // a name twice
    EXPECT_THROW(build([](ParamTable& t) { t.add(ParamSpec::integer("band_m", "Band", "m", 2, 1, 5), &Fit::bandM); }),
                 std::logic_error); // an integer parameter into a double
    EXPECT_THROW(build([](ParamTable& t) { t.add(ParamSpec::real("min_points", "Minimum", "", 2, 1, 5), &Fit::minPoints); }),
                 std::logic_error); // a real parameter into an int
    EXPECT_THROW(build([](ParamTable& t) { t.add(ParamSpec::text("robust", "Robust", "yes"), &Fit::robust); }),
                 std::logic_error);
}

} // namespace
} // namespace scantag
