#pragma once
// TagReadImporter: one reader-export format (a reader CSV, a user-memory log, an LLRP capture).
// The counterpart of io::Importer for tag reads: every format, built in or from a plugin
// (plugins/sdk/PluginInterfaces.h), reaches the application through a
// TagReadImporterRegistry that picks one per file by confidence. Importers are stateless and
// reentrant: one instance serves several threads at once.
//
// Contract of parse(): a file that is not this format at all (no header, no message) is an Error
// (MalformedFile naming the file); a malformed row or message inside an otherwise good file is
// skipped and reported in ReadLog::skipped with its line or byte offset, never half-parsed.
// Cancelled when ctx asks.
#include "core/base/Registry.h"
#include "core/base/Result.h"
#include "core/rfid/TagReads.h"
#include "core/tasks/TaskContext.h"

#include <filesystem>
#include <functional>
#include <memory>
#include <string_view>
#include <vector>

namespace scantag::rfid {

class TagReadImporter {
public:
    virtual ~TagReadImporter() = default;
    virtual const FormatInfo& info() const = 0;
    // 0 = not this format, ~0.3 = extension only, ~0.9 = the header or magic bytes match; from the
    // name and the first bytes (up to 4 KiB).
    virtual double confidence(const std::filesystem::path& file, std::string_view head) const = 0;
    virtual Result<ReadLog> parse(std::string_view bytes, const std::filesystem::path& file,
                                  const TaskContext& ctx) const = 0;
};

// A TagReadImporter made of two functions, so each built-in format is a table row.
class FunctionTagReadImporter final : public TagReadImporter {
public:
    using ConfidenceFn = std::function<double(const std::filesystem::path&, std::string_view)>;
    using ParseFn = std::function<Result<ReadLog>(std::string_view, const std::filesystem::path&, const TaskContext&)>;
    FunctionTagReadImporter(FormatInfo info, ConfidenceFn confidence, ParseFn parse)
        : info_(std::move(info)), confidence_(std::move(confidence)), parse_(std::move(parse)) {}
    const FormatInfo& info() const override { return info_; }
    double confidence(const std::filesystem::path& f, std::string_view head) const override { return confidence_(f, head); }
    Result<ReadLog> parse(std::string_view bytes, const std::filesystem::path& f, const TaskContext& ctx) const override {
        return parse_(bytes, f, ctx);
    }

private:
    FormatInfo info_;
    ConfidenceFn confidence_;
    ParseFn parse_;
};

// The tag-read importers the application knows: a Registry<TagReadImporter> (core/base/Registry.h)
// that reads a file through the one it chooses. Not thread-safe to modify; reading is reentrant.
class TagReadImporterRegistry : public Registry<TagReadImporter> {
public:
    TagReadImporterRegistry() : Registry("tag-read importers", "importer") {}
    const std::vector<std::unique_ptr<TagReadImporter>>& importers() const { return entries(); }

    // Reads the file whole and parses it with the most confident importer. NotFound / IoError for
    // the file, UnsupportedFormat (naming the file and the formats known) when none is above 0.
    // `chosen` receives the importer used.
    Result<ReadLog> readFile(const std::filesystem::path& file, const TaskContext& ctx = {},
                             const TagReadImporter** chosen = nullptr) const;
    Result<ReadLog> readBytes(std::string_view bytes, const std::filesystem::path& file, const TaskContext& ctx = {},
                              const TagReadImporter** chosen = nullptr) const;

    // "Reader exports (*.csv *.bin);;Reader CSV (*.csv)"-style filter text for file dialogs.
    std::string fileDialogFilter() const { return Registry::fileDialogFilter("Reader exports"); }
};

// The formats scantag_core implements: "rfid-reader-csv", "rfid-user-memory-log", "rfid-llrp".
// Plugins wrap these one by one; headless tools and tests may use them directly.
std::vector<std::unique_ptr<TagReadImporter>> builtinTagReadImporters();
std::unique_ptr<TagReadImporter> makeBuiltinTagReadImporter(const std::string& id); // nullptr if unknown

} // namespace scantag::rfid
