#pragma once
// Whole-file reading and crash-safe writing for every layer of core, with the error vocabulary
// the readers and writers share ("PLY reader: room.ply: byte 120: <what>"). Reentrant.
#include "core/base/Result.h"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>

namespace scantag {

// A file's bytes, read with one fread into a buffer sized from the file size (NUL-terminated
// one past the end, for parsers that like a sentinel).
struct FileBytes {
    std::unique_ptr<char[]> data;
    std::size_t size = 0;
    std::string_view view() const { return {data.get(), size}; }
};

// NotFound when the path does not exist, IoError when it is a directory or the OS refuses the read.
// `reader` names the caller, e.g. "PLY reader".
Result<FileBytes> readWholeFile(const std::filesystem::path& file, std::string_view reader);

// The same checks without reading: NotFound (the message holds the full path), IoError.
Status checkReadableFile(const std::filesystem::path& file, std::string_view reader);

// "PLY reader: room.ply: byte 120: <what>" (position may be empty).
Error fileError(ErrorCode code, std::string_view reader, const std::filesystem::path& file, std::string_view position,
                std::string_view what);

// Writes to "<file>.partial" and renames it over `file` on commit(), so a failed or cancelled
// write never leaves a half-written file under the real name (the old file, if any, stays until
// the rename). Errors are IoError naming `writer` and the file. Not copyable.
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

} // namespace scantag
