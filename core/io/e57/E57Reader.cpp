// Public E57 entry points: header and pages, XML, then one Scan per data3D entry.
#include "core/io/E57IO.h"

#include "core/io/IoSupport.h"
#include "core/io/e57/E57PagedFile.h"
#include "core/io/e57/E57ScanBuilder.h"
#include "core/io/e57/E57Schema.h"
#include "core/io/e57/E57Xml.h"

#include <cstdio>

namespace scantag::io {

namespace fs = std::filesystem;
using namespace e57;

namespace {

struct Opened {
    PagedFile file;
    Document doc;
};

Result<Opened> openDocument(std::string_view bytes, const fs::path& name) {
    auto pf = PagedFile::open(bytes, name);
    if (!pf) return pf.error();
    PagedFile& f = pf.value();
    std::uint64_t xmlLogical = 0;
    (void)f.toLogical(f.header().xmlPhysicalOffset, xmlLogical); // checked by open()
    // open() checked the XML length against the file, so this allocation is bounded by its size.
    std::string xml(std::size_t(f.header().xmlLogicalLength), '\0');
    if (auto s = f.read(xmlLogical, xml.size(), xml.data(), "XML section"); !s) return s.error();
    XmlElement root;
    XmlFailure failure;
    if (!parseXml(xml, root, failure))
        return f.error("XML byte " + std::to_string(failure.offset), failure.what);
    auto doc = interpretXml(root, name);
    if (!doc) return doc.error();
    return Opened{std::move(f), std::move(doc.value())};
}

std::string describeType(const Field& f) {
    char buf[96];
    switch (f.type) {
    case FieldType::Float32: return "Float(single)";
    case FieldType::Float64: return "Float(double)";
    case FieldType::Integer:
        std::snprintf(buf, sizeof buf, "Integer(%lld..%lld)", static_cast<long long>(f.minimum), static_cast<long long>(f.maximum));
        return buf;
    case FieldType::ScaledInteger:
        std::snprintf(buf, sizeof buf, "ScaledInteger(%d bit, scale %g, offset %g)", f.bits, f.scale, f.offset);
        return buf;
    }
    return {};
}

} // namespace

bool looksLikeE57(std::string_view firstBytes) { return firstBytes.substr(0, 8) == "ASTM-E57"; }

Result<ReadOutcome> parseE57Bytes(std::string_view bytes, const fs::path& name, const TaskContext& ctx) {
    auto opened = openDocument(bytes, name);
    if (!opened) return opened.error();
    Opened& o = opened.value();
    ReadOutcome out;
    out.format = "e57";
    const std::size_t n = o.doc.scans.size();
    for (std::size_t i = 0; i < n; ++i) {
        const ScanDesc& d = o.doc.scans[i];
        std::string scanName = !d.name.empty() ? d.name : n == 1 ? name.stem().string() : name.stem().string() + "_" + std::to_string(i + 1);
        auto scan = buildScan(o.file, d, std::move(scanName), ctx.sub(double(i) / double(n), double(i + 1) / double(n)));
        if (!scan) return scan.error();
        out.scans.push_back(std::move(scan.value()));
    }
    ctx.report(1.0);
    return out;
}

Result<ReadOutcome> readE57(const fs::path& file, const TaskContext& ctx) {
    auto bytes = detail::readWholeFile(file, kReader);
    if (!bytes) return bytes.error();
    return parseE57Bytes(bytes->view(), file, ctx);
}

Result<E57Summary> inspectE57Bytes(std::string_view bytes, const fs::path& name) {
    auto opened = openDocument(bytes, name);
    if (!opened) return opened.error();
    const Opened& o = opened.value();
    E57Summary s;
    s.versionMajor = o.file.header().versionMajor;
    s.versionMinor = o.file.header().versionMinor;
    s.guid = o.doc.guid;
    s.libraryVersion = o.doc.libraryVersion;
    for (const ScanDesc& d : o.doc.scans) {
        E57ScanSummary ss;
        ss.name = d.name;
        ss.guid = d.guid;
        ss.description = d.description;
        ss.recordCount = d.recordCount;
        for (const Field& f : d.fields) {
            ss.fields.push_back(f.name);
            ss.fieldTypes.push_back(describeType(f));
        }
        ss.spherical = d.fieldIndex("cartesianX") < 0 && d.fieldIndex("sphericalRange") >= 0;
        if (d.indexBounds.present) {
            ss.gridRows = int(d.indexBounds.rowMax - d.indexBounds.rowMin + 1);
            ss.gridCols = int(d.indexBounds.colMax - d.indexBounds.colMin + 1);
        }
        ss.worldFromScan = d.pose;
        s.scans.push_back(std::move(ss));
    }
    for (const ImageDesc& d : o.doc.images)
        s.images.push_back({d.name, d.guid, d.associatedData3DGuid, d.representation, d.imageFormat, d.width, d.height, d.blobBytes});
    return s;
}

Result<E57Summary> inspectE57(const fs::path& file) {
    // The whole file is read because pages are checked in memory; only the XML pages are checksummed.
    auto bytes = detail::readWholeFile(file, kReader);
    if (!bytes) return bytes.error();
    return inspectE57Bytes(bytes->view(), file);
}

} // namespace scantag::io
