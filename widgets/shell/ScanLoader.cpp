#include "widgets/shell/ScanLoader.h"

#include "core/model/Model.h"
#include "core/rfid/TagTableCsv.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <optional>
#include <set>

namespace scantag::widgets {

namespace fs = std::filesystem;

namespace {

// One file to read, and the model.json entry it came from (if any).
struct FileJob {
    fs::path file;
    std::optional<model::ScanEntry> entry;
    std::size_t inputIndex = 0;
};

bool isScanExtension(const fs::path& p, const io::ImporterRegistry& importers) {
    const std::string ext = io::lowerExtension(p);
    for (const auto& imp : importers.importers())
        for (const auto& e : imp->info().extensions)
            if (e == ext) return true;
    return false;
}

bool isManifest(const fs::path& p) {
    std::string ext = p.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext == ".json";
}

void addManifest(const fs::path& path, std::size_t inputIndex, std::vector<FileJob>& jobs, LoadedScans& out,
                 const TaskContext& ctx) {
    const fs::path modelFile = model::modelFileFor(path);
    auto manifest = model::readModelFile(modelFile);
    if (!manifest) {
        out.problems.push_back(manifest.error());
        return;
    }
    for (auto& p : manifest->problems) out.problems.push_back(std::move(p));
    if (manifest->scans.empty())
        out.problems.push_back(makeError(ErrorCode::Degenerate,
                                         "model.json reader: " + modelFile.string() + ": lists no usable scans"));
    ctx.info("Project " + modelFile.string() + ": " + std::to_string(manifest->scans.size()) + " scans listed");
    for (auto& e : manifest->scans) jobs.push_back({model::resolveScanFile(modelFile, e), e, inputIndex});
    if (manifest->structure) out.structures.push_back({modelFile, std::move(*manifest->structure)});
    if (manifest->tags) {
        const fs::path tagFile = model::resolveModelPath(modelFile, manifest->tags->file);
        auto tags = rfid::readTagTable(tagFile);
        if (!tags) {
            out.problems.push_back(tags.error());
            return;
        }
        if (manifest->tags->count && *manifest->tags->count != tags->size())
            ctx.warn(tagFile.filename().string() + ": model.json records " + std::to_string(*manifest->tags->count) +
                     " tags, the file has " + std::to_string(tags->size()));
        ctx.info("Project " + modelFile.string() + ": " + std::to_string(tags->size()) + " tags from " + tagFile.string());
        out.tagTables.push_back({tagFile, std::move(*tags)});
    }
}

std::vector<FileJob> planJobs(const std::vector<fs::path>& inputs, const io::ImporterRegistry& importers, LoadedScans& out,
                             const TaskContext& ctx) {
    std::vector<FileJob> jobs;
    for (std::size_t i = 0; i < inputs.size(); ++i) {
        const fs::path& in = inputs[i];
        std::error_code ec;
        if (fs::is_directory(in, ec)) {
            if (fs::exists(in / "model.json", ec)) {
                addManifest(in / "model.json", i, jobs, out, ctx);
                continue;
            }
            std::vector<fs::path> files;
            for (const auto& de : fs::directory_iterator(in, ec))
                if (de.is_regular_file(ec) && isScanExtension(de.path(), importers)) files.push_back(de.path());
            std::sort(files.begin(), files.end());
            if (files.empty())
                out.problems.push_back(makeError(ErrorCode::NotFound, in.string() + ": folder has no model.json and no scan files"));
            for (auto& f : files) jobs.push_back({f, std::nullopt, i});
        } else if (isManifest(in)) {
            addManifest(in, i, jobs, out, ctx);
        } else {
            jobs.push_back({in, std::nullopt, i});
        }
    }
    return jobs;
}

// Fills what readers may leave empty and applies the project's entry.
void finishScans(std::vector<Scan>& scans, const FileJob& job, LoadedScans& out, const TaskContext& ctx) {
    const std::string fileName = job.file.filename().string();
    if (job.entry && scans.size() > 1) {
        ctx.warn(fileName + ": model.json lists it as one scan but it holds " + std::to_string(scans.size()) +
                 "; using the first");
        scans.resize(1);
    }
    for (std::size_t k = 0; k < scans.size(); ++k) {
        Scan& s = scans[k];
        if (s.sourceFile.empty()) s.sourceFile = job.file;
        if (job.entry) {
            s.name = job.entry->name;
            if (job.entry->worldFromScan) s.worldFromScan = *job.entry->worldFromScan;
            if (job.entry->points && *job.entry->points != s.cloud.size())
                ctx.warn(fileName + ": model.json records " + std::to_string(*job.entry->points) + " points, the file has " +
                         std::to_string(s.cloud.size()));
        } else if (s.name.empty()) {
            s.name = job.file.stem().string() + (scans.size() > 1 ? " #" + std::to_string(k + 1) : std::string());
        }
        out.scans.push_back(std::make_shared<const Scan>(std::move(s)));
    }
}

// The set among `sets` that belongs to the importer that will read `file`, or nullptr (defaults).
// The registry chooses by the first bytes, so this looks at them the same way.
const ParameterSet* paramsFor(const fs::path& file, const io::ImporterRegistry& importers, const std::vector<ParameterSet>& sets) {
    if (sets.empty()) return nullptr;
    std::ifstream in(file, std::ios::binary);
    std::string head(4096, '\0');
    in.read(head.data(), std::streamsize(head.size()));
    head.resize(std::size_t(in.gcount()));
    const io::Importer* imp = importers.choose(file, head);
    if (!imp) return nullptr;
    const std::string name = imp->parameters().name();
    for (const auto& s : sets)
        if (s.name() == name) return &s;
    return nullptr;
}
} // namespace

Result<LoadedScans> loadScanInputs(const std::vector<fs::path>& inputs, const io::ImporterRegistry& importers,
                                   const TaskContext& ctx, const std::vector<ParameterSet>& importParams) {
    const auto cancelled = [] { return makeError(ErrorCode::Cancelled, "open scans: cancelled"); };
    LoadedScans out;
    const std::vector<FileJob> jobs = planJobs(inputs, importers, out, ctx);
    std::set<std::size_t> openedInputs;
    for (std::size_t j = 0; j < jobs.size(); ++j) {
        if (ctx.cancelled()) return cancelled();
        const FileJob& job = jobs[j];
        const TaskContext sub = ctx.sub(double(j) / double(jobs.size()), double(j + 1) / double(jobs.size()));
        Result<io::ReadOutcome> read = makeError(ErrorCode::Internal, job.file.string() + ": not read");
        try {
            read = importers.readFile(job.file, sub, paramsFor(job.file, importers, importParams));
        } catch (const std::exception& e) {
            read = makeError(ErrorCode::Internal, job.file.string() + ": reader threw: " + e.what());
        }
        if (!read) {
            if (read.error().code == ErrorCode::Cancelled && ctx.cancelled()) return cancelled();
            Error e = read.error();
            // The user must be able to tell which file failed, whatever the reader wrote.
            if (e.message.find(job.file.filename().string()) == std::string::npos) e.message = job.file.string() + ": " + e.message;
            out.problems.push_back(std::move(e));
            continue;
        }
        std::size_t points = 0;
        for (const auto& s : read->scans) points += s.cloud.size();
        ctx.info(job.file.filename().string() + ": " + read->format + ", " + std::to_string(read->scans.size()) +
                 " scan(s), " + std::to_string(points) + " points");
        if (read->scans.empty()) {
            out.problems.push_back(makeError(ErrorCode::Degenerate, job.file.string() + ": file holds no scans"));
            continue;
        }
        finishScans(read->scans, job, out, ctx);
        openedInputs.insert(job.inputIndex);
    }
    if (ctx.cancelled()) return cancelled();
    ctx.report(1.0);
    for (std::size_t i : openedInputs) out.openedInputs.push_back(inputs[i]);
    return out;
}

} // namespace scantag::widgets
