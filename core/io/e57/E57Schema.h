#pragma once
// Private to the E57 reader: what the XML section says, in typed form. Reads the E57 node types
// (Structure, Vector, CompressedVector, Integer, ScaledInteger, Float, String, Blob) as the
// standard defines them: an empty Integer/ScaledInteger/Float element has the value 0, a Float is
// double precision unless precision="single", a ScaledInteger's value is raw * scale + offset.
// Every number the reader later trusts (bit widths, record counts, offsets) is checked here.
#include "core/base/Result.h"
#include "core/io/e57/E57Xml.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace scantag::io::e57 {

enum class FieldType { Integer, ScaledInteger, Float32, Float64 };

// One bytestream of a CompressedVector: a leaf of the prototype, in depth-first order.
struct Field {
    std::string name; // path below the prototype, e.g. "cartesianX" or "nor:normalX"
    FieldType type = FieldType::Float64;
    std::int64_t minimum = 0, maximum = 0; // integer types: the raw range (sets the bit width)
    double scale = 1, offset = 0;          // ScaledInteger
    int bits = 0;                          // integer types: ceil(log2(maximum - minimum + 1)), 0..64
    std::optional<double> floatMinimum, floatMaximum; // Float: optional minimum/maximum attributes

    bool isInteger() const { return type == FieldType::Integer || type == FieldType::ScaledInteger; }
    // The value range the field can hold, in field units (scaled for ScaledInteger), if known.
    bool declaredRange(double& lo, double& hi) const;
};

struct Limits { // intensityLimits / colorLimits pairs
    bool present = false;
    double minimum = 0, maximum = 0;
};

struct IndexBounds {
    bool present = false;
    std::int64_t rowMin = 0, rowMax = 0, colMin = 0, colMax = 0;
};

struct ScanDesc {
    std::string name, guid, description;
    std::uint64_t sectionPhysicalOffset = 0;
    std::uint64_t recordCount = 0;
    std::vector<Field> fields;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    IndexBounds indexBounds;
    Limits intensity, red, green, blue;
    std::size_t xmlOffset = 0;

    int fieldIndex(std::string_view fieldName) const; // -1 when absent
};

struct ImageDesc {
    std::string name, guid, associatedData3DGuid;
    std::string representation; // "visualReferenceRepresentation", "pinholeRepresentation", ...
    std::string imageFormat;    // "jpegImage" or "pngImage" (empty if none)
    std::int64_t width = 0, height = 0;
    std::uint64_t blobBytes = 0;
};

struct Document {
    std::string guid, libraryVersion;
    std::int64_t versionMajor = 0, versionMinor = 0;
    std::vector<ScanDesc> scans;
    std::vector<ImageDesc> images;
};

// Errors name the file and the element's byte offset in the XML section ("XML byte 1234 (points)").
// UnsupportedFormat for legal E57 we do not decode (String/Blob prototype fields, non-default codecs).
Result<Document> interpretXml(const XmlElement& root, const std::filesystem::path& file);

} // namespace scantag::io::e57
