#pragma once
// Errors are values: a code for programs, a message for people. The message always names the
// subject (file, object or stage) and the problem, e.g. "PTX reader: room.ptx: line 12: expected 4 numbers".
#include <string>
#include <string_view>

namespace scantag {

enum class ErrorCode {
    Ok = 0,
    InvalidArgument,   // a caller passed something out of range or inconsistent
    NotFound,          // file or object does not exist
    IoError,           // the OS refused a read or write
    MalformedFile,     // the file exists but its content breaks the format
    UnsupportedFormat, // we recognise the format but not this variant (e.g. LAZ)
    Cancelled,         // the user or a stop_token cancelled the task
    Degenerate,        // the input is well formed but admits no meaningful answer
    Internal,          // a bug: an exception caught at a task or plugin boundary
};

std::string_view toString(ErrorCode code);

struct Error {
    ErrorCode code = ErrorCode::Internal;
    std::string message;

    // "malformed file: PTX reader: a.ptx: line 3: ..." — what the CLI prints on failure.
    std::string describe() const;
};

inline Error makeError(ErrorCode code, std::string message) { return Error{code, std::move(message)}; }

} // namespace scantag
