#pragma once
// Reader exports -> the tag table. THE ENTRY POINT FOR THE GUI AND THE CLI:
//
//   auto r = rfid::importReads(paths, plugins::applicationTagReadImporters(), ctx, options);
//   r->tags      merged records, one per EPC, in first-read order; ready for writeTagTable
//   r->problems  every skipped row/message and merge conflict, with file and line/byte
//   r->files     per file: the importer used, reads kept, rows skipped, notes
//
// Run it on a worker thread (it reads files; progress and cancel through ctx). Errors (the whole
// import fails): a file that cannot be read, is of no known format or is not its format at all
// (no header, not LLRP), or Cancelled. Everything smaller is a problem, never a silent drop.
//
// Merging reads of one EPC: rssiDbm = the strongest read, antenna = the antenna of that read (of
// the first read with an antenna when no read has RSSI), readCount = the sum of the reads' counts
// (saturating), firstSeenUs / lastSeenUs = the earliest and latest time seen (a read's last-seen
// time when given, else its time). The element fields come from the first read whose user memory
// was decoded; a different payload for the same EPC later is a problem and is ignored. Without
// any payload the record's element is Element::Unknown. With a RobotTrack, a record without a
// position from its payload gets the estimate of estimatePositions.
//
// The canonical CSV has no first/last-seen columns: those times live in TagRecord::firstSeenUs /
// lastSeenUs in memory only (docs/formats/tags-csv.md).
#include "core/base/Result.h"
#include "core/rfid/InventoryPositions.h"
#include "core/rfid/TagReadImporter.h"
#include "core/rfid/TagReads.h"
#include "core/rfid/TagRecord.h"
#include "core/tasks/TaskContext.h"

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace scantag::rfid {

struct FileImportSummary {
    std::filesystem::path file;
    std::string importerId;
    std::size_t reads = 0;   // reads kept
    std::size_t skipped = 0; // rows or messages skipped
    std::vector<std::string> notes;
};

struct ImportOptions {
    std::optional<RobotTrack> track; // set: estimate inventory positions from the robot's poses
};

struct TagImport {
    std::vector<TagRecord> tags;
    std::vector<ReadProblem> problems;
    std::vector<FileImportSummary> files;
    std::vector<std::string> positionProblems; // tags read but not placeable (with a track)
};

// Merges the reads of several logs (logs[i] read from files[i]) into one record per EPC, as
// described above; payload conflicts go to `problems` with the file and line/byte of the ignored read.
std::vector<TagRecord> mergeReads(const std::vector<ReadLog>& logs, const std::vector<std::string>& files,
                                  std::vector<ReadProblem>& problems);

Result<TagImport> importReads(const std::vector<std::filesystem::path>& paths, const TagReadImporterRegistry& registry,
                              const TaskContext& ctx = {}, const ImportOptions& options = {});

} // namespace scantag::rfid
