#pragma once
// The fingerprint a project keeps of each scan's source file, so the GUI can tell whether the
// original changed since import: XXH64 (seed 0) of the file's bytes, written "xxh64:<16 hex>".
// XXH64 rather than SHA-256: this detects change, it is not a security boundary, and it runs at
// memory speed on a 300 MB scan where a software SHA-256 would add seconds to every import.
#include "core/base/Result.h"
#include "core/tasks/TaskContext.h"

#include <cstdint>
#include <filesystem>
#include <string>

namespace scantag::project {

std::uint64_t xxh64(const void* data, std::size_t size, std::uint64_t seed = 0);

// Streams the file (bounded buffer); NotFound / IoError name the file; Cancelled on ctx.stop.
Result<std::string> checksumFile(const std::filesystem::path& file, const TaskContext& ctx = {});

} // namespace scantag::project
