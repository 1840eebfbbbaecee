#pragma once
// Private to the LAS reader: the public header block plus the checked layout of the file around
// the point records (VLRs before them, EVLRs after them). parseLasHeader() accepts a header only
// when every point record it declares lies inside the bytes given, so the decoder can allocate
// and index without further checks.
#include "core/base/Result.h"
#include "core/tasks/TaskContext.h"

#include <Eigen/Core>

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace scantag::io::las {

struct LasHeader {
    int versionMinor = 0;            // major is always 1
    std::uint16_t headerSize = 0;
    std::uint32_t pointDataOffset = 0;
    std::uint32_t vlrCount = 0;
    int pointFormat = 0;             // 0..10, compression bits already refused
    std::uint16_t recordLength = 0;  // the stride; >= the format's minimum
    std::uint64_t pointCount = 0;    // the count in force (64-bit one for 1.4)
    Eigen::Vector3d scale = Eigen::Vector3d::Ones();
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    Eigen::Vector3d boundsMin = Eigen::Vector3d::Zero(); // as stated; only a cross-check
    Eigen::Vector3d boundsMax = Eigen::Vector3d::Zero();

    // "las-1.2-pf3"
    std::string formatName() const;
};

// Parses and validates everything but the point records themselves. Errors as LasIO.h states;
// warnings (inconsistent legacy count, EVLRs that do not fit) go to ctx.warn.
Result<LasHeader> parseLasHeader(std::string_view bytes, const std::filesystem::path& file, const TaskContext& ctx);

} // namespace scantag::io::las
