// XYZ point exporter: one scan as plain text, "x y z" per line (scan frame, metres, shortest text
// that reads back exactly), with a fourth column for intensity (0..1) when the cloud has it. The
// ASCII point importer (core/io/AsciiIO.h) reads it back without a header. A whole plugin in one
// file: its declaration is the scantag_add_exporter_plugin(ID points-xyz ...) line in
// plugins/CMakeLists.txt, which generates the Qt plugin class around createXyzExporterPlugin().
#include "core/base/FileIO.h"
#include "core/base/NumberText.h"
#include "core/export/Exporter.h"

#include <memory>

namespace {

using namespace scantag;

class XyzExporter final : public exports::Exporter {
public:
    const FormatInfo& info() const override { return info_; }

    Status write(const exports::ExportData& data, const std::filesystem::path& path, const ParameterSet&,
                 const TaskContext& ctx) const override {
        if (!data.scans || data.scans->size() != 1) return exports::missingData(info_, path, "exactly one scan");
        const Cloud& cloud = data.scans->front().cloud;
        auto out = OutputFile::open(path, "XYZ points writer");
        if (!out) return out.error();
        std::string& b = (*out)->buffer;
        const bool withIntensity = cloud.hasIntensity();
        constexpr std::size_t kStride = 65536; // points between progress reports and cancel checks
        for (std::size_t i = 0; i < cloud.size(); ++i) {
            if (i % kStride == 0) {
                if (ctx.cancelled()) return makeError(ErrorCode::Cancelled, "XYZ points writer: " + path.filename().string() + ": cancelled");
                ctx.report(double(i) / double(cloud.size()));
                if (auto st = (*out)->flushIfLarge(); !st) return st;
            }
            const Eigen::Vector3d p = cloud.pointD(i);
            for (int k = 0; k < 3; ++k) {
                appendShortest(b, p[k]);
                b += k < 2 ? ' ' : '\n';
            }
            if (withIntensity) {
                b.back() = ' ';
                appendShortest(b, cloud.intensity[i]);
                b += '\n';
            }
        }
        return (*out)->commit();
    }

private:
    FormatInfo info_{"points-xyz", "XYZ points", "1.0", {"xyz"}};
};

} // namespace

std::unique_ptr<scantag::exports::Exporter> createXyzExporterPlugin() { return std::make_unique<XyzExporter>(); }
