#pragma once
// Exporter: one output format, the counterpart of io::Importer. Every format, built in
// (BuiltinExporters.cpp) or from a plugin (scantag_add_exporter_plugin() in plugins/), reaches the
// application as an Exporter in an ExporterRegistry. Exporters are stateless and reentrant: one
// instance serves several threads at once.
//
// Contract of write(): it takes what it needs from ExportData and returns InvalidArgument naming
// the exporter and the file when that is missing; it writes atomically (FILE.partial, then a
// rename: core/base/FileIO.h), so a failed or cancelled export leaves no half file; IoError names
// the file; Cancelled when ctx asks. Exporters with empty info().extensions write a folder.
// ("exports", not "export": that is a C++ keyword.)
#include "core/base/FormatInfo.h"
#include "core/base/Result.h"
#include "core/geometry/Scan.h"
#include "core/params/ParameterSet.h"
#include "core/tasks/TaskContext.h"

#include <filesystem>
#include <functional>
#include <string_view>
#include <vector>

namespace scantag::model {
struct Model;
}
namespace scantag::rfid {
struct TagRecord;
}
namespace scantag::registration {
struct RegistrationResult;
}

namespace scantag::exports {

// What an export may draw from; the pointers are borrowed for the call and null when absent.
struct ExportData {
    const model::Model* model = nullptr;
    const std::vector<Scan>* scans = nullptr;
    const std::vector<rfid::TagRecord>* tags = nullptr;
    const registration::RegistrationResult* registration = nullptr;
};

class Exporter {
public:
    virtual ~Exporter() = default;
    virtual const FormatInfo& info() const = 0;
    // The exporter's options (e.g. PLY's binary/ASCII), with their defaults.
    virtual ParameterSet parameters() const { return ParameterSet(info().id, {}); }
    virtual Status write(const ExportData& data, const std::filesystem::path& path, const ParameterSet& params,
                         const TaskContext& ctx) const = 0;
};

// An Exporter made of a function, so each built-in format is a table row rather than a class.
class FunctionExporter final : public Exporter {
public:
    using WriteFn = std::function<Status(const ExportData&, const std::filesystem::path&, const ParameterSet&,
                                         const TaskContext&)>;
    FunctionExporter(FormatInfo info, WriteFn write, ParameterSet params = {});
    const FormatInfo& info() const override { return info_; }
    ParameterSet parameters() const override { return params_; }
    Status write(const ExportData& data, const std::filesystem::path& path, const ParameterSet& params,
                 const TaskContext& ctx) const override {
        return write_(data, path, params, ctx);
    }

private:
    FormatInfo info_;
    WriteFn write_;
    ParameterSet params_;
};

// "<info.name> exporter: <file>: nothing to export: needs <what>": the InvalidArgument an exporter
// returns when ExportData lacks what it writes.
Error missingData(const FormatInfo& info, const std::filesystem::path& path, std::string_view what);

} // namespace scantag::exports
