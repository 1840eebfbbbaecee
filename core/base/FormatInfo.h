#pragma once
// FormatInfo: what every file format a Registry holds says about itself (importers of scans and of
// tag reads, exporters), and the extension helpers the choice by file name uses.
#include <filesystem>
#include <string>
#include <vector>

namespace scantag {

struct FormatInfo {
    std::string id;                      // stable machine name, e.g. "ply"
    std::string name;                    // for people, e.g. "Stanford PLY"
    std::string version;                 // of the importer or exporter
    std::vector<std::string> extensions; // lower case, without dot, e.g. {"ply"}; empty for a folder
};

// Lower-case extension without the dot ("" when none).
std::string lowerExtension(const std::filesystem::path& file);
// 0.5 when the file's extension is one of info.extensions, else 0: the usual base confidence.
double extensionConfidence(const FormatInfo& info, const std::filesystem::path& file);

} // namespace scantag
