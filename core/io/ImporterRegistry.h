#pragma once
// ImporterRegistry: the importers the application knows, and the choice of one per file.
// Filling it is the plugin host's job (or builtinImporters() for headless tools and tests); reading
// through it is the same code path either way. Not thread-safe to modify; reading is reentrant.
#include "core/io/Importer.h"

#include <filesystem>
#include <memory>
#include <vector>

namespace scantag::io {

class ImporterRegistry {
public:
    // Refuses a second importer with the same id (InvalidArgument naming it).
    Status add(std::unique_ptr<Importer> importer);
    const std::vector<std::unique_ptr<Importer>>& importers() const { return importers_; }
    const Importer* find(const std::string& id) const;

    // The most confident importer for a file and its first bytes, or nullptr if none is above 0.
    const Importer* choose(const std::filesystem::path& file, std::string_view head) const;

    // Reads a file with the chosen importer and its default parameters, or with `params` when
    // given (they must belong to the chosen importer). Sets Scan::sourceFile and checks every
    // cloud with validate(). UnsupportedFormat names the file, its first bytes and what is known.
    Result<ReadOutcome> readFile(const std::filesystem::path& file, const TaskContext& ctx = {},
                                 const ParameterSet* params = nullptr) const;
    Result<ReadOutcome> readBytes(std::string_view bytes, const std::filesystem::path& file,
                                  const TaskContext& ctx = {}, const ParameterSet* params = nullptr) const;

    // "PLY (*.ply);;PTX (*.ptx)"-style filter text for file dialogs, all formats first.
    std::string fileDialogFilter() const;

private:
    Result<ReadOutcome> finish(Result<ReadOutcome> r, const std::filesystem::path& file) const;
    std::vector<std::unique_ptr<Importer>> importers_;
};

// The formats scantag_core implements, one Importer each; plugins wrap these one by one.
std::vector<std::unique_ptr<Importer>> builtinImporters();
std::unique_ptr<Importer> makeBuiltinImporter(const std::string& id); // nullptr for an unknown id

} // namespace scantag::io
