#pragma once
// scantag-cli subcommands. Each returns the process exit code: 0 success, 1 failure (one line on
// stderr naming the file and the problem). Usage errors (exit 2) are CLI11's business in main.cpp.
#include "core/registration/Registration.h"

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace scantag {
struct Scan;
struct TaskContext;
namespace model { struct Model; }
namespace rfid { struct TagRecord; }
} // namespace scantag

namespace scantag::cli {

// Registration flags shared by `register` and `run` (RegisterCommand.cpp).
struct RegistrationFlags {
    bool icp = false, noSnap = false, noAdjust = false, excludeFlagged = false;
    std::optional<double> targetRadiusM;
    std::string targetKind = "sphere"; // sphere | disc | checkerboard
    std::vector<std::string> exclude, params;
    std::optional<std::string> reportDir;
};
void addRegistrationFlags(CLI::App& cmd, RegistrationFlags& flags);
// Reads the picks, registers, prints warnings to stderr, writes the report when asked.
Result<registration::RegistrationResult> runRegistration(const std::vector<Scan>& scans, const std::string& picksFile,
                                                         const RegistrationFlags& flags, const TaskContext& ctx);

struct RegisterOptions {
    std::vector<std::string> scans;
    std::optional<std::string> picks;
    std::optional<std::string> out; // poses.json
    bool propose = false;
    RegistrationFlags flags;
};
int runRegister(const RegisterOptions& options);

int runInfo(const std::vector<std::string>& files);

struct RunOptions {
    std::vector<std::string> scans;
    std::optional<std::string> picks;
    std::optional<std::string> tags;
    std::optional<std::string> project;
    std::string outDir;
    RegistrationFlags registration;
    bool detect = false;               // run the structure stage
};
int runPipeline(const RunOptions& options);

// `project info FILE`: a JSON summary (scans, points, element counts, schema version) on stdout.
int runProjectInfo(const std::string& file);

// `run --detect` (DetectStage.cpp): structure detection into model.structure, label PNGs into
// OUT/structure/. Returns 0, or 1 after printing the error.
int runDetectStage(std::vector<Scan>& scans, const std::vector<rfid::TagRecord>& tags,
                   const std::vector<std::string>& params, const std::string& outDir, model::Model& model,
                   const TaskContext& ctx);

// One line on stderr, the CLI's failure format.
void printError(const std::string& message);

// `tags encode|decode|epc|import` (TagsCommand.cpp; docs/formats/tag-payload.md, reader-csv.md):
// registers the subcommands on app; after parsing, runTags runs the one chosen.
class TagsCommand;
std::shared_ptr<TagsCommand> addTagsCommand(CLI::App& app);
bool tagsChosen(const TagsCommand& command);
int runTags(const TagsCommand& command);

} // namespace scantag::cli
