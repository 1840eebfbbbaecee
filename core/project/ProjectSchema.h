#pragma once
// Private to core/project: the schema this build writes and the forward migrations from older
// ones. A migration step takes a file from `fromVersion` to fromVersion + 1; open() runs the
// steps in one transaction, so a failing step leaves the file at its old version.
#include "core/base/Result.h"

#include <span>
#include <string>

namespace scantag::project::detail {

class Db;

struct Migration {
    int fromVersion;
    const char* sql;
};

// The tables of schema kSchemaVersion (docs/formats/project.md), without the pragmas.
const char* schemaSql();
// The built-in steps; empty while v1 is the only schema ever released.
std::span<const Migration> builtinMigrations();
// Runs steps fromVersion -> toVersion inside the caller's transaction and sets user_version.
// UnsupportedFormat when a step is missing.
Status migrate(Db& db, int fromVersion, int toVersion, std::span<const Migration> steps);

} // namespace scantag::project::detail
