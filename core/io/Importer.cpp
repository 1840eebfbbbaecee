#include "core/io/Importer.h"

#include "core/io/IoSupport.h"

namespace scantag::io {

namespace fs = std::filesystem;

Result<ReadOutcome> Importer::read(const fs::path& file, const ParameterSet& params, const TaskContext& ctx) const {
    auto mapped = detail::MappedFile::open(file, info().name + " reader");
    if (!mapped) return mapped.error();
    detail::MappedFile& m = mapped.value();
    // Parsers report progress as the fraction of the bytes they have consumed (roughly; readers
    // that jump about or run a second thread ahead only make the hint less useful). Pages well
    // behind that point leave the resident set, so a load holds about the cloud, not cloud + file.
    constexpr double kSlackBytes = double(std::size_t(2) << 20);
    const double size = double(m.view().size());
    TaskContext child{ctx.stop,
                      [&ctx, &m, size](double f) {
                          ctx.report(f);
                          if (f * size > kSlackBytes) m.releaseBefore(std::size_t(f * size - kSlackBytes));
                      },
                      ctx.log};
    auto out = parse(m.view(), file, params, child);
    // Whatever the parse made of it, bytes that vanished under the mapping were not the file's.
    if (m.changed())
        return detail::fileError(ErrorCode::IoError, info().name + " reader", file, {},
                                 "the file was truncated (or became unreadable) while it was being read; nothing was loaded");
    return out;
}

FunctionImporter::FunctionImporter(FormatInfo info, ConfidenceFn confidence, ParseFn parse, ParameterSet params)
    : info_(std::move(info)), confidence_(std::move(confidence)), parse_(std::move(parse)),
      params_(params.specs().empty() && params.name().empty() ? ParameterSet(info_.id, {}) : std::move(params)) {}

} // namespace scantag::io
