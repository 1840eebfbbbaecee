#include "core/rfid/TagImport.h"

#include <algorithm>
#include <limits>
#include <unordered_map>

namespace scantag::rfid {

namespace {

struct Merged {
    TagRecord record;
    bool havePayload = false;
    std::optional<double> bestRssi;
    long long count = 0;
};

void addRead(Merged& m, const TagRead& r) {
    TagRecord& t = m.record;
    m.count = std::min<long long>(m.count + r.count, std::numeric_limits<int>::max());
    if (r.rssiDbm && (!m.bestRssi || *r.rssiDbm > *m.bestRssi)) {
        m.bestRssi = r.rssiDbm;
        t.rssiDbm = r.rssiDbm;
        // The strongest read's antenna, even when that read has none: a weaker read's antenna
        // would be reported for a reading it did not make.
        t.antenna = r.antenna;
    } else if (!m.bestRssi && !t.antenna && r.antenna) {
        t.antenna = r.antenna;
    }
    const std::optional<std::int64_t> last = r.lastUs ? r.lastUs : r.firstUs;
    if (r.firstUs && (!t.firstSeenUs || *r.firstUs < *t.firstSeenUs)) t.firstSeenUs = r.firstUs;
    if (last && (!t.lastSeenUs || *last > *t.lastSeenUs)) t.lastSeenUs = last;
    if (!t.firstSeenUs && last) t.firstSeenUs = last;
}

} // namespace

std::vector<TagRecord> mergeReads(const std::vector<ReadLog>& logs, const std::vector<std::string>& files,
                                  std::vector<ReadProblem>& problems) {
    std::vector<Merged> merged;
    std::unordered_map<std::string, std::size_t> index;
    for (std::size_t li = 0; li < logs.size(); ++li) {
        const std::string& file = li < files.size() ? files[li] : std::string();
        for (const TagRead& r : logs[li].reads) {
            auto [it, fresh] = index.try_emplace(r.epc, merged.size());
            if (fresh) {
                merged.emplace_back();
                merged.back().record.epc = r.epc;
                merged.back().record.element = Element::Unknown;
            }
            Merged& m = merged[it->second];
            if (r.payload) {
                if (!m.havePayload) {
                    // The payload is the element; the read metadata merged so far stays.
                    TagRecord t = *r.payload;
                    t.epc = r.epc;
                    t.rssiDbm = m.record.rssiDbm;
                    t.antenna = m.record.antenna;
                    t.firstSeenUs = m.record.firstSeenUs;
                    t.lastSeenUs = m.record.lastSeenUs;
                    m.record = std::move(t);
                    m.havePayload = true;
                } else {
                    TagRecord kept = m.record;
                    kept.epc.clear();
                    kept.rssiDbm.reset();
                    kept.antenna.reset();
                    kept.readCount.reset();
                    kept.firstSeenUs.reset();
                    kept.lastSeenUs.reset();
                    if (!(kept == *r.payload))
                        problems.push_back(ReadProblem{file, r.line, r.byte,
                                                       "EPC " + r.epc + ": user memory differs from an earlier read of "
                                                       "the same tag; the earlier one is kept"});
                }
            }
            addRead(m, r);
        }
    }
    std::vector<TagRecord> out;
    out.reserve(merged.size());
    for (Merged& m : merged) {
        m.record.readCount = int(std::max<long long>(1, m.count));
        out.push_back(std::move(m.record));
    }
    return out;
}

Result<TagImport> importReads(const std::vector<std::filesystem::path>& paths, const TagReadImporterRegistry& registry,
                              const TaskContext& ctx, const ImportOptions& options) {
    TagImport out;
    std::vector<ReadLog> logs;
    std::vector<std::string> names;
    const double n = double(std::max<std::size_t>(1, paths.size()));
    for (std::size_t i = 0; i < paths.size(); ++i) {
        if (ctx.cancelled()) return makeError(ErrorCode::Cancelled, "tag import: cancelled");
        const TagReadImporter* used = nullptr;
        auto log = registry.readFile(paths[i], ctx.sub(double(i) / n, double(i + 1) / n), &used);
        if (!log) return log.error();
        FileImportSummary s;
        s.file = paths[i];
        s.importerId = used ? used->info().id : std::string();
        s.reads = log->reads.size();
        s.skipped = log->skipped.size();
        s.notes = log->notes;
        out.files.push_back(std::move(s));
        out.problems.insert(out.problems.end(), log->skipped.begin(), log->skipped.end());
        names.push_back(paths[i].string());
        logs.push_back(std::move(*log));
    }
    out.tags = mergeReads(logs, names, out.problems);
    if (options.track) {
        std::vector<TagRead> all;
        for (const ReadLog& l : logs) all.insert(all.end(), l.reads.begin(), l.reads.end());
        auto est = estimatePositions(all, *options.track);
        if (!est) return est.error();
        for (TagRecord& t : out.tags) {
            const auto it = est->byEpc.find(t.epc);
            if (it != est->byEpc.end() && !t.position) t.position = it->second.position;
        }
        out.positionProblems = std::move(est->problems);
    }
    ctx.report(1.0);
    return out;
}

} // namespace scantag::rfid
