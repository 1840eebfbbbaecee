#pragma once
// PCL as a peer of the import benchmark (and as the PCD writer of its input). PCL headers stay in
// PeerPcl.cpp: they cost tens of seconds per translation unit.
#include "core/base/Result.h"
#include "core/geometry/Cloud.h"

#include <cstdint>
#include <filesystem>

namespace scantag::bench {

enum class PcdData { Ascii, Binary, BinaryCompressed };

// Fields x y z intensity (F4) and rgb (PCL's float-packed colour), DATA ascii, binary or
// binary_compressed, through pcl::PCDWriter.
Status writePcdWithPcl(const std::filesystem::path& file, const Cloud& cloud, PcdData data);

// PCL's two ways to load: into the untyped pcl::PCLPointCloud2 (a byte blob, PCL's fastest path),
// and into pcl::PointCloud<pcl::PointXYZI> (what most PCL code does; the blob plus a conversion).
// `ply` selects loadPLYFile instead of loadPCDFile. Returns the point count, or an error.
Result<std::uint64_t> pclLoadBlob(const std::filesystem::path& file, bool ply);
Result<std::uint64_t> pclLoadTyped(const std::filesystem::path& file, bool ply);

} // namespace scantag::bench
