#pragma once
// Private to core/project: poses and vectors as little-endian double blobs (exact, unlike text),
// and their checked decoding: a stored value is untrusted input like any file content.
#include "core/base/Result.h"
#include "core/geometry/Scan.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>

namespace scantag::project::detail {

inline std::array<std::uint8_t, 128> poseBlob(const Eigen::Isometry3d& pose) {
    const auto m = toRowMajor(pose);
    std::array<std::uint8_t, 128> out;
    std::memcpy(out.data(), m.data(), 128);
    return out;
}

inline Result<Eigen::Isometry3d> poseFromBlob(std::span<const std::uint8_t> b, const std::string& what) {
    if (b.size() != 128) return Error{ErrorCode::MalformedFile, what + ": pose is " + std::to_string(b.size()) + " bytes, expected 128"};
    std::array<double, 16> m;
    std::memcpy(m.data(), b.data(), 128);
    for (double v : m)
        if (!std::isfinite(v)) return Error{ErrorCode::MalformedFile, what + ": pose has a non-finite number"};
    auto pose = fromRowMajor(m, what);
    if (!pose) return Error{ErrorCode::MalformedFile, pose.error().message};
    return *pose; // fromRowMajor copies the numbers unchanged, so the pose round-trips bit for bit
}

inline std::array<std::uint8_t, 24> vecBlob(const Eigen::Vector3d& v) {
    std::array<std::uint8_t, 24> out;
    std::memcpy(out.data(), v.data(), 24);
    return out;
}

inline Result<Eigen::Vector3d> vecFromBlob(std::span<const std::uint8_t> b, const std::string& what) {
    if (b.size() != 24) return Error{ErrorCode::MalformedFile, what + " is " + std::to_string(b.size()) + " bytes, expected 24"};
    Eigen::Vector3d v;
    std::memcpy(v.data(), b.data(), 24);
    if (!v.allFinite()) return Error{ErrorCode::MalformedFile, what + " has a non-finite number"};
    return v;
}

} // namespace scantag::project::detail
