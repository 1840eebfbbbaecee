#pragma once
// ImporterRegistry: the scan importers the application knows (a Registry<Importer>, see
// core/base/Registry.h), and reading a file through the one it chooses. Filling it is the plugin
// host's job (or builtinImporters() for headless tools and tests); reading through it is the same
// code path either way. Not thread-safe to modify; reading is reentrant.
#include "core/base/Registry.h"
#include "core/io/Importer.h"

#include <filesystem>
#include <memory>
#include <vector>

namespace scantag::io {

class ImporterRegistry : public Registry<Importer> {
public:
    ImporterRegistry() : Registry("importers", "importer") {}
    const std::vector<std::unique_ptr<Importer>>& importers() const { return entries(); }

    // Reads a file with the chosen importer and its default parameters, or with `params` when
    // given (they must belong to the chosen importer). Sets Scan::sourceFile and checks every
    // cloud with validate(). UnsupportedFormat names the file, its first bytes and what is known.
    Result<ReadOutcome> readFile(const std::filesystem::path& file, const TaskContext& ctx = {},
                                 const ParameterSet* params = nullptr) const;
    Result<ReadOutcome> readBytes(std::string_view bytes, const std::filesystem::path& file,
                                  const TaskContext& ctx = {}, const ParameterSet* params = nullptr) const;

    // "All scans (*.ply *.ptx ...);;PLY (*.ply);;..." for file dialogs.
    std::string fileDialogFilter() const { return Registry::fileDialogFilter("All scans"); }

private:
    Result<ReadOutcome> finish(Result<ReadOutcome> r, const std::filesystem::path& file) const;
};

// The formats scantag_core implements, one Importer each; plugins wrap these one by one.
std::vector<std::unique_ptr<Importer>> builtinImporters();
std::unique_ptr<Importer> makeBuiltinImporter(const std::string& id); // nullptr for an unknown id

} // namespace scantag::io
