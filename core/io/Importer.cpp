#include "core/io/Importer.h"

#include "core/io/IoSupport.h"

#include <algorithm>

namespace scantag::io {

namespace fs = std::filesystem;

Result<ReadOutcome> Importer::read(const fs::path& file, const ParameterSet& params, const TaskContext& ctx) const {
    auto bytes = detail::readWholeFile(file, info().name + " reader");
    if (!bytes) return bytes.error();
    return parse(bytes->view(), file, params, ctx);
}

FunctionImporter::FunctionImporter(FormatInfo info, ConfidenceFn confidence, ParseFn parse, ParameterSet params)
    : info_(std::move(info)), confidence_(std::move(confidence)), parse_(std::move(parse)),
      params_(params.specs().empty() && params.name().empty() ? ParameterSet(info_.id, {}) : std::move(params)) {}

std::string lowerExtension(const fs::path& file) {
    std::string e = file.extension().string();
    if (!e.empty() && e[0] == '.') e.erase(0, 1);
    for (char& c : e)
        if (c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
    return e;
}

double extensionConfidence(const FormatInfo& info, const fs::path& file) {
    const std::string ext = lowerExtension(file);
    return std::find(info.extensions.begin(), info.extensions.end(), ext) != info.extensions.end() ? 0.5 : 0.0;
}

} // namespace scantag::io
