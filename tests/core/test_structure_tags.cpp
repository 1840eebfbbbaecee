// The tag branches the room tests never reach (core/structure/TagRefinement.cpp): a wall tag whose
// opening count disagrees with what was found, a floor tag whose area disagrees with the room's
// polygon, and a second tag for a plane that already has one. One detection on the rectangular
// room with its own tags, three of them edited.
#include "test_structure_common.h"

#include <algorithm>
#include <cstdio>

namespace scantag::structure {
namespace {

using testing::room;
using sim::RoomLayout;

const TagOutcome* outcomeOf(const StructureResult& r, const std::string& epc) {
    for (const TagOutcome& t : r.tags)
        if (t.epc == epc) return &t;
    return nullptr;
}

struct Edited {
    std::vector<rfid::TagRecord> tags;
    std::string wallEpc, floorEpc, ceilingEpc, secondCeilingEpc;
    int wallOpenings = 0;    // what the wall's tag said before the edit
    double floorAreaM2 = 0;  // what the floor's tag said before the edit
};

Edited editedTags() {
    const auto& r = room(RoomLayout::Rectangular, 1);
    Edited e;
    e.tags = r.tags;
    rfid::TagRecord second;
    for (auto& t : e.tags) {
        if (t.element == rfid::Element::Wall && t.openings && *t.openings > 0 && e.wallEpc.empty()) {
            e.wallEpc = t.epc;
            e.wallOpenings = *t.openings;
            t.openings = *t.openings + 1;
        } else if (t.element == rfid::Element::Floor && t.areaM2) {
            e.floorEpc = t.epc;
            e.floorAreaM2 = *t.areaM2;
            t.areaM2 = *t.areaM2 * 1.10; // the check allows 5 %
        } else if (t.element == rfid::Element::Ceiling) {
            e.ceilingEpc = t.epc;
            second = t;
        }
    }
    second.epc = "3034000000000000000c0c0c";
    e.secondCeilingEpc = second.epc;
    e.tags.push_back(second); // after the room's own ceiling tag, which is matched first
    return e;
}

class StructureTagBranches : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        edited_ = new Edited(editedTags());
        auto res = detectStructure(room(RoomLayout::Rectangular, 1).scans, StructureParams{}, edited_->tags);
        if (res) result_ = new StructureResult(std::move(res).value());
    }
    static void TearDownTestSuite() {
        delete edited_;
        delete result_;
    }
    void SetUp() override {
        ASSERT_NE(result_, nullptr) << "detection failed";
        ASSERT_FALSE(edited_->wallEpc.empty()) << "the room has no wall tag with openings";
        ASSERT_FALSE(edited_->floorEpc.empty()) << "the room has no floor tag with an area";
        ASSERT_FALSE(edited_->ceilingEpc.empty()) << "the room has no ceiling tag";
    }
    static inline Edited* edited_ = nullptr;
    static inline StructureResult* result_ = nullptr;
};

TEST_F(StructureTagBranches, AWallTagStatingOneOpeningMoreIsACountMismatch) {
    const StructureResult& r = *result_;
    std::vector<const TagOutcome*> mine;
    for (const TagOutcome& t : r.tags)
        if (t.epc == edited_->wallEpc) mine.push_back(&t);
    // The wall still takes its tag (length and height agree); the count is reported beside it.
    ASSERT_EQ(mine.size(), 2u);
    EXPECT_EQ(mine[0]->status, "matched");
    EXPECT_EQ(mine[1]->status, "count-mismatch");
    EXPECT_EQ(mine[1]->matched, mine[0]->matched);
    const std::string wallId = mine[0]->matched;
    const auto found = std::count_if(r.openings.begin(), r.openings.end(), [&](const Opening& o) { return o.wall == wallId; });
    EXPECT_EQ(found, edited_->wallOpenings); // detection found what the unedited tag says
    EXPECT_EQ(mine[1]->change, "tag says " + std::to_string(edited_->wallOpenings + 1) + " openings, " + std::to_string(found) + " found");
    // No other tag of the room disagrees on its count.
    for (const TagOutcome& t : r.tags)
        if (t.epc != edited_->wallEpc) EXPECT_NE(t.status, "count-mismatch") << t.epc;
}

TEST_F(StructureTagBranches, AFloorTagTenPercentOffInAreaIsNotMatched) {
    const StructureResult& r = *result_;
    const TagOutcome* t = outcomeOf(r, edited_->floorEpc);
    ASSERT_NE(t, nullptr);
    EXPECT_EQ(t->status, "unmatched");
    EXPECT_TRUE(t->matched.empty());
    EXPECT_NE(t->change.find("tag says"), std::string::npos) << t->change;
    EXPECT_TRUE(r.floor.tag.empty()) << r.floor.tag;
    // The measured area in the message is the true one (the unedited tag's), to the 5 % check.
    double measured = 0;
    ASSERT_EQ(std::sscanf(t->change.c_str(), "area %lf m2", &measured), 1) << t->change;
    EXPECT_NEAR(measured, edited_->floorAreaM2, 0.05 * edited_->floorAreaM2) << t->change;
}

TEST_F(StructureTagBranches, ASecondCeilingTagIsReportedAndTheFirstKept) {
    const StructureResult& r = *result_;
    EXPECT_EQ(r.ceiling.tag, edited_->ceilingEpc);
    const TagOutcome* first = outcomeOf(r, edited_->ceilingEpc);
    ASSERT_NE(first, nullptr);
    EXPECT_EQ(first->status, "matched");
    EXPECT_EQ(first->matched, "CEILING");
    const TagOutcome* second = outcomeOf(r, edited_->secondCeilingEpc);
    ASSERT_NE(second, nullptr);
    EXPECT_EQ(second->status, "unmatched");
    EXPECT_TRUE(second->matched.empty());
    EXPECT_EQ(second->change, "a second tag for the same plane");
}

} // namespace
} // namespace scantag::structure
