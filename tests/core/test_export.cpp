// The one Registry<T> and the exporters: the registry's rules (shared by the importer and tag-read
// registries), and every built-in exporter writing byte for byte what its writer function writes.
#include "core/base/FileIO.h"
#include "core/base/Registry.h"
#include "core/export/ExporterRegistry.h"
#include "core/io/ScanIO.h"
#include "core/model/Model.h"
#include "core/registration/Registration.h"
#include "core/registration/RegistrationReport.h"
#include "core/rfid/TagTableCsv.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

using namespace scantag;
namespace fs = std::filesystem;

namespace {

struct Entry {
    FormatInfo i;
    double c = 0;
    const FormatInfo& info() const { return i; }
    double confidence(const fs::path&, std::string_view) const { return c; }
};

std::unique_ptr<Entry> entry(std::string id, std::vector<std::string> exts, double c = 0) {
    return std::make_unique<Entry>(Entry{{id, "Name " + id, "1", std::move(exts)}, c});
}

std::string bytesOf(const fs::path& file) {
    auto b = readWholeFile(file, "test");
    return b ? std::string(b->view()) : "<" + b.error().message + ">";
}

fs::path tmp(const std::string& name) {
    const fs::path dir = fs::path(SCANTAG_TEST_TMP) / "export";
    fs::create_directories(dir);
    return dir / name;
}

Scan smallScan() {
    Scan s;
    s.name = "s";
    for (int i = 0; i < 5; ++i) s.cloud.positions.emplace_back(0.1f * i, 1.5f, -0.25f * i);
    s.cloud.intensity = {0.1f, 0.2f, 0.3f, 0.4f, 0.5f};
    return s;
}

} // namespace

TEST(Registry, RefusesNullAndSecondIdsAndFindsById) {
    Registry<Entry> reg("things", "thing");
    EXPECT_NE(reg.add(nullptr).error().message.find("things: null thing"), std::string::npos);
    ASSERT_TRUE(reg.add(entry("a", {"x"})).ok());
    auto again = reg.add(entry("a", {"y"}));
    ASSERT_FALSE(again.ok());
    EXPECT_EQ(again.error().code, ErrorCode::InvalidArgument);
    EXPECT_EQ(again.error().message, "things: a second thing with id 'a'");
    EXPECT_EQ(reg.entries().size(), 1u);
    EXPECT_NE(reg.find("a"), nullptr);
    EXPECT_EQ(reg.find("b"), nullptr);
}

TEST(Registry, ChoosesTheMostConfidentAndTheFirstOnATie) {
    Registry<Entry> reg("things", "thing");
    EXPECT_EQ(reg.choose("f.x", ""), nullptr);
    ASSERT_TRUE(reg.add(entry("zero", {"x"}, 0.0)).ok());
    EXPECT_EQ(reg.choose("f.x", ""), nullptr); // 0 never reads a file
    ASSERT_TRUE(reg.add(entry("half", {"x"}, 0.5)).ok());
    ASSERT_TRUE(reg.add(entry("half-too", {"x"}, 0.5)).ok());
    ASSERT_TRUE(reg.add(entry("low", {"x"}, 0.3)).ok());
    ASSERT_NE(reg.choose("f.x", ""), nullptr);
    EXPECT_EQ(reg.choose("f.x", "")->info().id, "half");
}

TEST(Registry, FileDialogFilterListsEachExtensionOnceAndSkipsFolders) {
    Registry<Entry> reg("things", "thing");
    EXPECT_EQ(reg.knownNames(), "none loaded");
    ASSERT_TRUE(reg.add(entry("a", {"csv", "txt"})).ok());
    ASSERT_TRUE(reg.add(entry("b", {"csv", "log"})).ok());
    ASSERT_TRUE(reg.add(entry("folder", {})).ok());
    EXPECT_EQ(reg.fileDialogFilter("All"),
              "All (*.csv *.txt *.log);;Name a (*.csv *.txt);;Name b (*.csv *.log);;All files (*)");
    EXPECT_EQ(reg.knownNames(), "Name a, Name b, Name folder");
}

TEST(Exporters, BuiltinsAreTheFiveCoreWriters) {
    exports::ExporterRegistry reg;
    for (auto& e : exports::builtinExporters()) ASSERT_TRUE(reg.add(std::move(e)).ok());
    std::vector<std::string> ids;
    for (const auto& e : reg.entries()) ids.push_back(e->info().id);
    EXPECT_EQ(ids, (std::vector<std::string>{"model-json", "ply", "tag-csv", "registration-report", "registration-poses"}));
    EXPECT_EQ(exports::makeBuiltinExporter("nope"), nullptr);
    ASSERT_NE(reg.forFile("out/A.PLY"), nullptr);
    EXPECT_EQ(reg.forFile("out/A.PLY")->info().id, "ply");
    EXPECT_EQ(reg.forFile("out/model.json")->info().id, "model-json"); // the first json exporter
    EXPECT_EQ(reg.forFile("out/report"), nullptr);
}

TEST(Exporters, WriteTheSameBytesAsTheirWriters) {
    exports::ExporterRegistry reg;
    for (auto& e : exports::builtinExporters()) ASSERT_TRUE(reg.add(std::move(e)).ok());

    model::Model m;
    m.scans.push_back({"a", "a.ply", 5, Eigen::Isometry3d::Identity()});
    ASSERT_TRUE(model::writeModelFile(tmp("direct.json"), m).ok());
    ASSERT_TRUE(reg.write("model-json", {.model = &m}, tmp("exported.json")).ok());
    EXPECT_EQ(bytesOf(tmp("exported.json")), bytesOf(tmp("direct.json")));

    const std::vector<Scan> scans{smallScan()};
    ASSERT_TRUE(io::writePly(tmp("direct.ply"), scans[0]).ok());
    ASSERT_TRUE(reg.write("ply", {.scans = &scans}, tmp("exported.ply")).ok());
    EXPECT_EQ(bytesOf(tmp("exported.ply")), bytesOf(tmp("direct.ply")));
    // The binary/ASCII choice is the exporter's parameter.
    ParameterSet ascii = reg.find("ply")->parameters();
    ASSERT_TRUE(ascii.set("binary", false).ok());
    ASSERT_TRUE(io::writePly(tmp("direct_ascii.ply"), scans[0], false).ok());
    ASSERT_TRUE(reg.write("ply", {.scans = &scans}, tmp("exported_ascii.ply"), {}, &ascii).ok());
    EXPECT_EQ(bytesOf(tmp("exported_ascii.ply")), bytesOf(tmp("direct_ascii.ply")));
    EXPECT_NE(bytesOf(tmp("exported_ascii.ply")), bytesOf(tmp("exported.ply")));

    std::vector<rfid::TagRecord> tags(1);
    tags[0].epc = "3034257bf400004000000001";
    tags[0].element = rfid::Element::Wall;
    tags[0].lengthM = 4.2;
    tags[0].heightM = 2.7;
    auto text = rfid::formatTagTable(tags);
    ASSERT_TRUE(text.ok()) << text.error().describe();
    ASSERT_TRUE(reg.write("tag-csv", {.tags = &tags}, tmp("tags.csv")).ok());
    EXPECT_EQ(bytesOf(tmp("tags.csv")), *text);
    EXPECT_FALSE(fs::exists(tmp("tags.csv").string() + ".partial"));

    registration::RegistrationResult r;
    ASSERT_TRUE(reg.write("registration-poses", {.registration = &r}, tmp("poses.json")).ok());
    EXPECT_EQ(bytesOf(tmp("poses.json")), registration::posesJson(r));
}

TEST(Exporters, MissingDataNamesTheExporterAndTheFileAndWritesNothing) {
    exports::ExporterRegistry reg;
    for (auto& e : exports::builtinExporters()) ASSERT_TRUE(reg.add(std::move(e)).ok());
    for (const char* id : {"model-json", "ply", "tag-csv", "registration-report", "registration-poses"}) {
        const fs::path out = tmp(std::string("missing-") + id);
        auto st = reg.write(id, {}, out);
        ASSERT_FALSE(st.ok()) << id;
        EXPECT_EQ(st.error().code, ErrorCode::InvalidArgument) << id;
        EXPECT_NE(st.error().message.find(" exporter: missing-" + std::string(id) + ": nothing to export: needs "),
                  std::string::npos)
            << st.error().message;
        EXPECT_FALSE(fs::exists(out)) << id;
    }
    auto unknown = reg.write("dxf", {}, tmp("x.dxf"));
    ASSERT_FALSE(unknown.ok());
    EXPECT_EQ(unknown.error().code, ErrorCode::NotFound);
    EXPECT_NE(unknown.error().message.find("no exporter 'dxf' (loaded: model.json, PLY"), std::string::npos)
        << unknown.error().message;
}

TEST(Exporters, AnExceptionInAnExporterBecomesAnInternalError) {
    exports::ExporterRegistry reg;
    ASSERT_TRUE(reg.add(std::make_unique<exports::FunctionExporter>(
                            FormatInfo{"boom", "Boom", "1", {"b"}},
                            [](const exports::ExportData&, const fs::path&, const ParameterSet&, const TaskContext&) -> Status {
                                throw std::runtime_error("bug");
                            }))
                    .ok());
    auto st = reg.write("boom", {}, tmp("x.b"));
    ASSERT_FALSE(st.ok());
    EXPECT_EQ(st.error().code, ErrorCode::Internal);
    EXPECT_EQ(st.error().message, "Boom exporter: x.b: bug");
}

TEST(Exporters, AFailedWriteNamesTheFile) {
    exports::ExporterRegistry reg;
    for (auto& e : exports::builtinExporters()) ASSERT_TRUE(reg.add(std::move(e)).ok());
    model::Model m;
    auto st = reg.write("model-json", {.model = &m}, tmp("no-such-folder") / "model.json");
    ASSERT_FALSE(st.ok());
    EXPECT_EQ(st.error().code, ErrorCode::IoError);
    EXPECT_NE(st.error().message.find("model.json writer: model.json: cannot create"), std::string::npos)
        << st.error().message;
}
