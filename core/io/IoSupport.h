#pragma once
// Private to core/io: whole-file reading, crash-safe writing, number formatting and the error
// vocabulary shared by the PLY and PTX readers and writers.
#include "core/base/Result.h"
#include "core/io/ScanIO.h"

#include <Eigen/Core>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

namespace scantag::io::detail {

// A file's bytes, read with one fread into a buffer sized from the file size.
struct FileBytes {
    std::unique_ptr<char[]> data;
    std::size_t size = 0;
    std::string_view view() const { return {data.get(), size}; }
};

// NotFound when the path does not exist, IoError when it is a directory or the OS refuses the read.
// `reader` names the caller, e.g. "PLY reader".
Result<FileBytes> readWholeFile(const std::filesystem::path& file, std::string_view reader);

// A file's bytes for one parse, mapped read-only where the OS allows (else read whole, as above).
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
// The same checks without reading: NotFound (the message holds the full path), IoError.
Status checkReadableFile(const std::filesystem::path& file, std::string_view reader);

// "PLY reader: room.ply: byte 120: <what>" (position may be empty).
Error fileError(ErrorCode code, std::string_view reader, const std::filesystem::path& file, std::string_view position,
                std::string_view what);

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

// Shortest text that parses back to exactly the same value (std::to_chars, locale-free).
void appendShortest(std::string& out, double v);
void appendShortest(std::string& out, float v);
void appendFixed(std::string& out, double v, int decimals);
void appendInt(std::string& out, long long v);

// Writes to "<file>.partial" and renames it over `file` on commit(), so a failed or cancelled
// write never leaves a half-written file under the real name. Not copyable.
class OutputFile {
public:
    static Result<std::unique_ptr<OutputFile>> open(const std::filesystem::path& file, std::string_view writer);
    ~OutputFile();
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    // Callers append here and call flushIfLarge() now and then.
    std::string buffer;
    Status flushIfLarge();
    Status commit();

private:
    OutputFile(std::filesystem::path file, std::filesystem::path temp, std::FILE* f, std::string_view writer);
    Status flush();
    std::filesystem::path file_, temp_;
    std::FILE* f_ = nullptr;
    std::string writer_;
    bool committed_ = false;
};

// The whole of `bytes` as `file`, through an OutputFile (all or nothing).
Status writeWholeFile(const std::filesystem::path& file, std::string_view bytes, std::string_view writer);

// How many points between progress reports and cancel checks.
inline constexpr std::size_t kProgressStride = 65536;

} // namespace scantag::io::detail
