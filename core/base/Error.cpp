#include "core/base/Error.h"

namespace scantag {

std::string_view toString(ErrorCode code) {
    switch (code) {
    case ErrorCode::Ok: return "ok";
    case ErrorCode::InvalidArgument: return "invalid argument";
    case ErrorCode::NotFound: return "not found";
    case ErrorCode::IoError: return "I/O error";
    case ErrorCode::MalformedFile: return "malformed file";
    case ErrorCode::UnsupportedFormat: return "unsupported format";
    case ErrorCode::Cancelled: return "cancelled";
    case ErrorCode::Degenerate: return "degenerate input";
    case ErrorCode::Internal: return "internal error";
    }
    return "unknown error";
}

std::string Error::describe() const { return std::string(toString(code)) + ": " + message; }

} // namespace scantag
