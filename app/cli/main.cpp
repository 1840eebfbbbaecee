// scantag-cli: the headless front end. It only parses arguments and dispatches; the work is in core.
#include "Commands.h"

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>

int main(int argc, char** argv) {
    CLI::App app{"ScanTag Studio command line: the same pipeline as the GUI, for batch work and tests"};
    app.set_version_flag("--version", std::string("scantag-cli ") + SCANTAG_VERSION);
    app.require_subcommand(1);

    std::vector<std::string> infoFiles;
    auto* info = app.add_subcommand("info", "Print a JSON summary of scan files, one object per line");
    info->add_option("files", infoFiles,
                     "Scan files (any format an importer reads: PLY, PTX, E57, LAS, PCD, PTS/XYZ/TXT/CSV, rig logs)")
        ->required();

    scantag::cli::StageParams params; // --param SET.NAME=VALUE of every subcommand that runs stages
    const std::string registrationSets = "target_fit, network_adjustment, target_qa, icp (docs/formats/registration-report.md)";
    const std::string structureSet = "structure (docs/formats/model-json.md)";

    scantag::cli::RunOptions run;
    auto* runCmd = app.add_subcommand("run", "Run the pipeline (import, register, detect) and write DIR/model.json");
    runCmd->add_option("scans", run.scans, "Scan files; the first is the reference (UCS)")->required();
    runCmd->add_option("--picks", run.picks, "Target picks CSV (target,scan,x_m,y_m,z_m)");
    runCmd->add_option("--tags", run.tags, "RFID tag table CSV (canonical header)");
    runCmd->add_option("--project", run.project, "Project file to create or update (.stproj)");
    runCmd->add_option("--out", run.outDir, "Output folder")->required();
    scantag::cli::addRegistrationFlags(*runCmd, run.registration);
    scantag::cli::addStageParams(*runCmd, params, registrationSets + " and " + structureSet);
    runCmd->add_option("--stages", run.stages,
                       "Stages to run, comma-separated: import, register (needs --picks), detect (refined by --tags). "
                       "Default: every stage whose input is given")
        ->delimiter(',');
    runCmd->add_option("--corrections", run.corrections, "corrections.json to replay onto the detected structure (docs/formats/corrections.md)");
    runCmd->add_flag("--detect", run.detect, "The detect stage must run (it runs by default; kept for older scripts)");

    scantag::cli::RegisterOptions reg;
    auto* regCmd = app.add_subcommand("register", "Register scans from target picks; write poses.json (and a report)");
    regCmd->add_option("scans", reg.scans, "Scan files; the first is the reference (UCS)")->required();
    regCmd->add_option("--picks", reg.picks, "Picks CSV: scan,target,x,y,z | scan,target,row,col | target,scan,x_m,y_m,z_m");
    regCmd->add_option("--out", reg.out, "poses.json to write (schema scantag.poses/1)");
    regCmd->add_flag("--propose", reg.propose, "Print RANSAC sphere candidates per scan (proposal,scan,x,y,z,score,support)");
    scantag::cli::addRegistrationFlags(*regCmd, reg.flags);
    scantag::cli::addStageParams(*regCmd, params, registrationSets);

    scantag::cli::DetectOptions det;
    auto* detCmd = app.add_subcommand("detect", "Detect floor, ceiling, walls, openings and columns; write model.json");
    detCmd->add_option("scans", det.scans, "Scan files")->required();
    detCmd->add_option("--poses", det.poses, "poses.json from `register --out` (default: each file's own pose)");
    detCmd->add_option("--tags", det.tags, "RFID tag table CSV (canonical header): refines the elements");
    detCmd->add_option("--corrections", det.corrections, "corrections.json to replay onto the detected structure (docs/formats/corrections.md)");
    detCmd->add_option("--out", det.out, "model.json to write; wall label PNGs go to structure/ beside it")->required();
    scantag::cli::addStageParams(*detCmd, params, structureSet);

    scantag::cli::EditOptions edit;
    auto* editCmd = app.add_subcommand("edit", "Replay corrections onto a model.json's structure (all or nothing)");
    editCmd->add_option("model", edit.model, "model.json, or a folder holding one")->required();
    editCmd->add_option("--apply", edit.apply, "corrections.json (schema scantag.corrections/1, docs/formats/corrections.md), or a project (.stproj) whose corrections the GUI saved")->required();
    editCmd->add_option("--out", edit.out, "model.json to write (default: the input, replaced atomically)");

    const auto tagsCmd = scantag::cli::addTagsCommand(app); // tags encode|decode|epc|import

    std::string projectFile;
    auto* project = app.add_subcommand("project", "Inspect a project file (.stproj)");
    project->require_subcommand(1);
    auto* projectInfo = project->add_subcommand("info", "Print a JSON summary of a project");
    projectInfo->add_option("file", projectFile, "Project file (.stproj)")->required();

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        app.exit(e);
        return 2;
    }

    try {
        if (*info) return scantag::cli::runInfo(infoFiles);
        if (*runCmd) return scantag::cli::runPipeline(run, params);
        if (*regCmd) return scantag::cli::runRegister(reg, params);
        if (*detCmd) return scantag::cli::runDetect(det, params);
        if (*editCmd) return scantag::cli::runEdit(edit);
        if (*projectInfo) return scantag::cli::runProjectInfo(projectFile);
        if (scantag::cli::tagsChosen(*tagsCmd)) return scantag::cli::runTags(*tagsCmd);
    } catch (const std::bad_alloc&) {
        scantag::cli::printError("scantag-cli: out of memory");
        return 1;
    } catch (const std::exception& e) {
        scantag::cli::printError(std::string("scantag-cli: internal error: ") + e.what());
        return 1;
    }
    return 2;
}
