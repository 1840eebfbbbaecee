// readScanFile / readScanBytes: the registry of built-in importers, for headless callers that
// load no plugins (tests, tools). The application reads through its plugin-filled registry; the
// choice of importer is ImporterRegistry's in both cases.
#include "core/io/ScanIO.h"

#include "core/io/ImporterRegistry.h"

namespace scantag::io {

namespace {
const ImporterRegistry& builtinRegistry() {
    static const ImporterRegistry registry = [] {
        ImporterRegistry r;
        for (auto& i : builtinImporters()) (void)r.add(std::move(i)); // ids are unique by construction
        return r;
    }();
    return registry;
}
} // namespace

Result<ReadOutcome> readScanBytes(std::string_view bytes, const std::filesystem::path& file, const TaskContext& ctx) {
    return builtinRegistry().readBytes(bytes, file, ctx);
}

Result<ReadOutcome> readScanFile(const std::filesystem::path& file, const TaskContext& ctx) {
    return builtinRegistry().readFile(file, ctx);
}

} // namespace scantag::io
