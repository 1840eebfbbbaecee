#pragma once
// Private to core/io: memory-mapped reading and the helpers the readers and writers share. The
// file and number helpers everyone needs are public in core/base (FileIO.h, NumberText.h); io's
// own code names them through io::detail, as it always has.
#include "core/base/FileIO.h"
#include "core/base/NumberText.h"
#include "core/base/Result.h"
#include "core/io/ScanIO.h"

#include <Eigen/Core>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

namespace scantag::io::detail {

using scantag::appendFixed;
using scantag::appendInt;
using scantag::appendShortest;
using scantag::checkReadableFile;
using scantag::FileBytes;
using scantag::fileError;
using scantag::OutputFile;
using scantag::readWholeFile;
using scantag::writeWholeFile;

// A file's bytes for one parse, mapped read-only where the OS allows (else read whole, as readWholeFile does).
// Mapping instead of copying saves the copy and, above all, a fresh buffer the size of the file:
// first-touching new memory is the dominant cost of loading in our VMs (docs/benchmarks.md).
// releaseBefore() lets the parser's progress drop pages it has passed from the resident set; it
// is only a hint (pages read again come back from the page cache), so correctness never depends
// on it. Not copyable; movable.
//
// A file truncated by another process while it is mapped would raise SIGBUS on the first touch of
// a vanished page and kill the application. A process-wide SIGBUS handler (installed with the first
// mapping, chaining to any earlier handler for faults elsewhere) puts zero pages in their place
// and marks the mapping, so the parse runs on to its end over zeros (every parser is fuzzed, so
// zeros cannot crash or hang it) and changed() then says the result must be thrown away.
class MappedFile {
public:
    static Result<MappedFile> open(const std::filesystem::path& file, std::string_view reader);
    MappedFile(MappedFile&& o) noexcept;
    MappedFile& operator=(MappedFile&&) = delete;
    MappedFile(const MappedFile&) = delete;
    ~MappedFile();

    std::string_view view() const { return {data_, size_}; }
    // Hint: the parser is done with bytes [0, offset) for now. One caller thread.
    void releaseBefore(std::size_t offset);
    // Hint: the parser is done with bytes [begin, end) for now. Any thread.
    void releaseRange(std::size_t begin, std::size_t end);
    // True when the file shrank since open() (a page vanished under the mapping, or the size the
    // file has now is smaller): the bytes parsed were not the file's, so the parse is invalid.
    bool changed() const;

private:
    MappedFile() = default;
    const char* data_ = nullptr;
    std::size_t size_ = 0;
    bool mapped_ = false;
    int fd_ = -1;
    int guardSlot_ = -1;
    std::size_t released_ = 0;
    FileBytes fallback_;
};
// Parsers over bytes already in memory, so readScanFile reads a file only once.
Result<ReadOutcome> parsePly(std::string_view bytes, const std::filesystem::path& file, const TaskContext& ctx);
Result<ReadOutcome> parsePtx(std::string_view bytes, const std::filesystem::path& file, const TaskContext& ctx);

// The cloud origin offset for a cloud whose first point is `first` (metres): zero for local data,
// the point rounded to whole metres once coordinates are large enough that float positions would
// lose sub-millimetre precision.
Eigen::Vector3d chooseOrigin(const Eigen::Vector3d& first);

// Points [from, size()) whose position is not finite (no return, or past float range from the
// origin) leave the cloud; the others move down over the gaps, in order, with their attributes.
// With slotToPoint, entry i - from receives the new index of point i when it stays (the others are
// left as they are). Returns how many left. For readers that decode point i into slot i.
std::size_t dropNonFinitePoints(Cloud& cloud, std::size_t from, std::int32_t* slotToPoint = nullptr);

// How many points between progress reports and cancel checks.
inline constexpr std::size_t kProgressStride = 65536;

} // namespace scantag::io::detail
