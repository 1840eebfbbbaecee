#pragma once
// Importer: one scan-file format. Every format, built in or third-party, reaches the application as
// an Importer, and an ImporterRegistry picks one per file by confidence. Importers are stateless
// and reentrant: one instance serves several threads at once.
#include "core/base/FormatInfo.h"
#include "core/base/Result.h"
#include "core/io/ScanIO.h"
#include "core/params/ParameterSet.h"
#include "core/tasks/TaskContext.h"

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace scantag::io {

using scantag::extensionConfidence;
using scantag::FormatInfo;
using scantag::lowerExtension;

class Importer {
public:
    virtual ~Importer() = default;
    virtual const FormatInfo& info() const = 0;

    // How sure this importer is that it reads `file`, from its name and its first bytes (up to 4 KiB;
    // fewer for short files): 0 = not this format, ~0.5 = extension matches, ~1 = magic bytes match.
    virtual double confidence(const std::filesystem::path& file, std::string_view head) const = 0;

    // The importer's options (e.g. a rig's filter variances), with their defaults.
    virtual ParameterSet parameters() const { return ParameterSet(info().id, {}); }

    // Parses a file already in memory; `file` names the scans and the messages. Errors as the
    // readers document them; Cancelled when ctx asks.
    virtual Result<ReadOutcome> parse(std::string_view bytes, const std::filesystem::path& file,
                                      const ParameterSet& params, const TaskContext& ctx) const = 0;

    // Reads the file. The default reads it whole and parses it.
    virtual Result<ReadOutcome> read(const std::filesystem::path& file, const ParameterSet& params,
                                     const TaskContext& ctx) const;
};

// An Importer made of functions, so each built-in format is a table row rather than a class.
class FunctionImporter final : public Importer {
public:
    using ConfidenceFn = std::function<double(const std::filesystem::path&, std::string_view)>;
    using ParseFn = std::function<Result<ReadOutcome>(std::string_view, const std::filesystem::path&,
                                                      const ParameterSet&, const TaskContext&)>;
    FunctionImporter(FormatInfo info, ConfidenceFn confidence, ParseFn parse, ParameterSet params = {});

    const FormatInfo& info() const override { return info_; }
    double confidence(const std::filesystem::path& file, std::string_view head) const override {
        return confidence_(file, head);
    }
    ParameterSet parameters() const override { return params_; }
    Result<ReadOutcome> parse(std::string_view bytes, const std::filesystem::path& file, const ParameterSet& params,
                              const TaskContext& ctx) const override {
        return parse_(bytes, file, params, ctx);
    }

private:
    FormatInfo info_;
    ConfidenceFn confidence_;
    ParseFn parse_;
    ParameterSet params_;
};

} // namespace scantag::io
