#pragma once
// scantag-cli subcommands. Each returns the process exit code: 0 success, 1 failure (one line on
// stderr naming the file and the problem). Usage errors (exit 2) are CLI11's business in main.cpp.
#include "core/model/Corrections.h"
#include "core/params/ParameterSet.h"
#include "core/registration/Registration.h"

#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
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

// `--param SET.NAME=VALUE`, one option for every stage (main.cpp owns it); each stage takes the
// assignments of its own sets (StageParams.cpp).
struct StageParams {
    std::vector<std::string> assignments;
    // "NAME=VALUE" of the assignments to `set`.
    std::vector<std::string> of(std::string_view set) const;
    // The assignments to every set but `set`, whole.
    std::vector<std::string> without(std::string_view set) const;
};
void addStageParams(CLI::App& cmd, StageParams& params, const std::string& sets);

// Registration flags shared by `register` and `run` (RegisterCommand.cpp).
struct RegistrationFlags {
    bool icp = false, noSnap = false, noAdjust = false, excludeFlagged = false;
    std::optional<double> targetRadiusM;
    std::string targetKind = "sphere"; // sphere | disc | checkerboard
    std::vector<std::string> exclude;
    std::optional<std::string> reportDir;
};
void addRegistrationFlags(CLI::App& cmd, RegistrationFlags& flags);
// Registers from parsed picks with the registration sets of `params` (target_fit,
// network_adjustment, target_qa, icp); prints warnings to stderr, writes the report when asked.
// `used` receives those sets with the values the run was made with (for the project).
Result<registration::RegistrationResult> runRegistration(const std::vector<Scan>& scans,
                                                         const std::vector<registration::Pick>& picks,
                                                         const RegistrationFlags& flags, const std::vector<std::string>& params,
                                                         const TaskContext& ctx, std::vector<ParameterSet>* used = nullptr);
// Imports every file through the application's importers; scan names must be unique.
// `command` names the caller in errors ("run", "register", "detect").
Result<std::vector<Scan>> importScans(const std::vector<std::string>& files, const std::string& command, const TaskContext& ctx);

struct RegisterOptions {
    std::vector<std::string> scans;
    std::optional<std::string> picks;
    std::optional<std::string> out; // poses.json
    bool propose = false;
    RegistrationFlags flags;
};
int runRegister(const RegisterOptions& options, const StageParams& params);

int runInfo(const std::vector<std::string>& files);

// `run` (RunCommand.cpp): every stage by default (import, register when picks are given, detect),
// or those --stages names. A stage that cannot run prints one line naming it and why, and the
// others still write model.json. Exit 1 when a stage named by --stages (or by --detect) did not
// run, or when nothing could be written.
struct RunOptions {
    std::vector<std::string> scans;
    std::optional<std::string> picks;
    std::optional<std::string> tags;
    std::optional<std::string> project;
    std::optional<std::string> corrections; // corrections.json replayed onto the detected structure
    std::string outDir;
    RegistrationFlags registration;
    std::vector<std::string> stages;   // empty: every stage, each where its input is given
    bool detect = false;               // older spelling of "detect must run"
};
inline constexpr const char* kRunStages[] = {"import", "register", "detect"};
int runPipeline(const RunOptions& options, const StageParams& params);

// `detect SCAN... [--poses poses.json] [--tags tags.csv] --out model.json` (DetectCommand.cpp):
// the structure stage alone, on scans placed by poses.json (or by their own file poses).
struct DetectOptions {
    std::vector<std::string> scans;
    std::optional<std::string> poses;
    std::optional<std::string> tags;
    std::optional<std::string> corrections; // corrections.json replayed onto the detected structure
    std::string out; // model.json; label PNGs go to its folder's structure/
};
int runDetect(const DetectOptions& options, const StageParams& params);

// `edit MODEL --apply corrections.json [--out MODEL2]` (EditCommand.cpp): replays the corrections
// onto model.json's structure, all or nothing, and writes the result (in place without --out).
struct EditOptions {
    std::string model;
    std::string apply;
    std::optional<std::string> out;
};
int runEdit(const EditOptions& options);

// `project info FILE`: a JSON summary (scans, points, element counts, schema version) on stdout.
int runProjectInfo(const std::string& file);

// A corrections.json as read (empty list: none given).
struct CorrectionsInput {
    std::string file;
    std::vector<model::Correction> list;
};
// Reads `file` whole, before any stage runs, so a malformed file costs nothing (DetectStage.cpp):
// a corrections.json, or a project (.stproj) whose corrections table the GUI wrote.
Result<CorrectionsInput> readCorrectionsInput(const std::optional<std::string>& file);
// The structure set with `params` ("NAME=VALUE") assigned; errors name "scantag-cli COMMAND: --param".
Result<ParameterSet> structureParameterSet(const std::vector<std::string>& params, const std::string& command);
// The structure stage of `run` and `detect` (DetectStage.cpp): detection on scans already placed,
// the corrections replayed (all or nothing), into model.structure; label PNGs of the corrected walls
// into OUT/structure/. On error `model` is unchanged and the message is the line to print.
Status runDetectStage(std::span<const Scan> scans, const std::vector<rfid::TagRecord>& tags, const ParameterSet& params,
                      const CorrectionsInput& corrections, const std::string& outDir, model::Model& model, const TaskContext& ctx,
                      const std::string& command);

// file as model.json records it: relative to dir where possible, else absolute (RunCommand.cpp).
std::string relativeTo(const std::filesystem::path& file, const std::filesystem::path& dir);

// One line on stderr, the CLI's failure format.
void printError(const std::string& message);

// `tags encode|decode|epc|import` (TagsCommand.cpp; docs/formats/tag-payload.md, reader-csv.md):
// registers the subcommands on app; after parsing, runTags runs the one chosen.
class TagsCommand;
std::shared_ptr<TagsCommand> addTagsCommand(CLI::App& app);
bool tagsChosen(const TagsCommand& command);
int runTags(const TagsCommand& command);

} // namespace scantag::cli
