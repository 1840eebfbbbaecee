#include "PeerPcl.h"

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>

#include <cstring>

namespace scantag::bench {

Status writePcdWithPcl(const std::filesystem::path& file, const Cloud& cloud, PcdData data) {
    pcl::PCLPointCloud2 blob;
    blob.width = std::uint32_t(cloud.size());
    blob.height = 1;
    blob.is_dense = true;
    const char* names[] = {"x", "y", "z", "intensity", "rgb"};
    for (std::uint32_t k = 0; k < 5; ++k) {
        pcl::PCLPointField f;
        f.name = names[k];
        f.offset = 4 * k;
        f.datatype = pcl::PCLPointField::FLOAT32;
        f.count = 1;
        blob.fields.push_back(f);
    }
    blob.point_step = 20;
    blob.row_step = blob.point_step * blob.width;
    blob.data.resize(std::size_t(blob.row_step));
    for (std::size_t i = 0; i < cloud.size(); ++i) {
        std::uint8_t* p = blob.data.data() + i * 20;
        std::memcpy(p, cloud.positions[i].data(), 12);
        std::memcpy(p + 12, &cloud.intensity[i], 4);
        const Rgb8 c = cloud.rgb[i];
        const std::uint32_t bits = 0xff000000u | std::uint32_t(c[0]) << 16 | std::uint32_t(c[1]) << 8 | c[2];
        std::memcpy(p + 16, &bits, 4);
    }
    pcl::PCDWriter w;
    const int rc = data == PcdData::BinaryCompressed ? w.writeBinaryCompressed(file.string(), blob)
                   : data == PcdData::Binary           ? w.writeBinary(file.string(), blob)
                                                       : w.writeASCII(file.string(), blob);
    if (rc != 0) return makeError(ErrorCode::IoError, "bench: PCL could not write " + file.string());
    return {};
}

Result<std::uint64_t> pclLoadBlob(const std::filesystem::path& file, bool ply) {
    pcl::PCLPointCloud2 blob;
    const int rc = ply ? pcl::io::loadPLYFile(file.string(), blob) : pcl::io::loadPCDFile(file.string(), blob);
    if (rc < 0) return makeError(ErrorCode::IoError, "PCL could not load " + file.string());
    return std::uint64_t(blob.width) * blob.height;
}

Result<std::uint64_t> pclLoadTyped(const std::filesystem::path& file, bool ply) {
    pcl::PointCloud<pcl::PointXYZI> cloud;
    const int rc = ply ? pcl::io::loadPLYFile(file.string(), cloud) : pcl::io::loadPCDFile(file.string(), cloud);
    if (rc < 0) return makeError(ErrorCode::IoError, "PCL could not load " + file.string());
    return std::uint64_t(cloud.size());
}

} // namespace scantag::bench
