#pragma once
// E57 (ASTM E2807) reading, with our own parser: no libE57Format, no Xerces.
// All functions are reentrant (no shared state). Errors are values whose message names the reader,
// the file, the position (page, byte or XML byte) and the problem, e.g.
// "E57 reader: hall.e57: page 37: CRC mismatch (stored 0x..., computed 0x...): the file is damaged".
// NotFound / IoError for a missing or unreadable path, MalformedFile for broken content (bad CRC,
// truncation, counts that do not fit the file), UnsupportedFormat for legal E57 we do not decode
// (non-default codecs, String prototype fields, page sizes other than 1024), Cancelled when
// ctx.stop is requested (checked every 64k records).
#include "core/base/Result.h"
#include "core/io/ScanIO.h"
#include "core/tasks/TaskContext.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace scantag::io {

// True when the bytes start with the 8-byte "ASTM-E57" signature.
bool looksLikeE57(std::string_view firstBytes);

// Reads every data3D entry as one Scan, in file order. ReadOutcome.format is "e57".
// - Scan::name is the E57 name, else "<stem>" (one scan) or "<stem>_<n>" (n from 1).
// - Scan::worldFromScan is the E57 pose (quaternion normalised; identity when absent); points stay
//   in the scan's frame. Scan::scannerOrigin is zero: E57 points are relative to the sensor.
// - Cartesian or spherical coordinates; Integer, ScaledInteger (raw * scale + offset) and Float
//   fields; intensity normalised to 0..1, colour to 0..255, normals from the nor: extension;
//   records flagged by cartesian/sphericalInvalidState != 0 are skipped; rowIndex/columnIndex
//   become the grid with rows = rowIndex span and cols = columnIndex span (the pump scan:
//   1074 x 345), cell (rowIndex - rowMinimum, columnIndex - columnMinimum).
// - Coordinates far from zero use the cloud origin (as the PLY reader: the first point rounded to
//   metres once beyond 1 km).
// - A file without data3D gives zero scans; a scan with recordCount 0 gives a Scan with an empty
//   cloud. Neither is an error. images2D are not read here (see inspectE57).
Result<ReadOutcome> readE57(const std::filesystem::path& file, const TaskContext& ctx = {});

// The same for bytes already in memory (also the fuzzing entry point); `nameForMessages` names the
// scans and appears in errors.
Result<ReadOutcome> parseE57Bytes(std::string_view bytes, const std::filesystem::path& nameForMessages, const TaskContext& ctx = {});

struct E57ScanSummary {
    std::string name, guid, description;
    std::uint64_t recordCount = 0;      // as declared; invalid records are still counted
    std::vector<std::string> fields;    // prototype fields in stream order, e.g. "cartesianX"
    std::vector<std::string> fieldTypes; // "Integer(0..255)", "ScaledInteger(24 bit, scale 1e-06)", "Float(single)"
    bool spherical = false;             // coordinates are sphericalRange/Azimuth/Elevation
    int gridRows = 0, gridCols = 0;     // from indexBounds; 0 when absent
    Eigen::Isometry3d worldFromScan = Eigen::Isometry3d::Identity();
};

struct E57ImageSummary {
    std::string name, guid, associatedData3DGuid;
    std::string representation;   // "visualReferenceRepresentation", "pinholeRepresentation", ...
    std::string imageFormat;      // "jpegImage", "pngImage" or empty
    std::int64_t width = 0, height = 0;
    std::uint64_t blobBytes = 0;
};

struct E57Summary {
    std::uint32_t versionMajor = 0, versionMinor = 0; // from the file header
    std::string guid, libraryVersion;
    std::vector<E57ScanSummary> scans;
    std::vector<E57ImageSummary> images;
};

// Lists what the file holds without decoding points: checks the header and the CRC of the pages
// holding the XML section, parses the XML. Fast even for large files.
Result<E57Summary> inspectE57(const std::filesystem::path& file);
Result<E57Summary> inspectE57Bytes(std::string_view bytes, const std::filesystem::path& nameForMessages);

} // namespace scantag::io
