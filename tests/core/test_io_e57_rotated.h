#pragma once
// No shared E57 file has a rotated scan pose, so the tests make one: pye57's real
// translationWithoutRotation.e57 (4 points, local (0,0,0)..(1,1,0), translation (4,5,6)) with the
// unit quaternion w = x = y = z = 0.5 added to its pose: 120 degrees about (1,1,1), which turns
// x into y, y into z and z into x, so world = (z, x, y) + (4, 5, 6). The inverse rotation would give
// (y, z, x) + t instead; the two differ on every point off the (1,1,1) axis.
#include "test_io_common.h"
#include "tests/support/SynthE57.h"

namespace scantag::testio {

inline constexpr const char* kRotatedPoseSource = "e57/pye57/translationWithoutRotation.e57";

inline Eigen::Vector3d rotatedPoseWorld(const Eigen::Vector3d& local) {
    return Eigen::Vector3d(local.z(), local.x(), local.y()) + Eigen::Vector3d(4, 5, 6);
}

// Writes the rotated copy into the test scratch folder; an empty path (and a failure) if the
// source is missing or its XML has no pose to extend.
inline fs::path rotatedPoseE57() {
    const std::string real = readSeed(sharedData(kRotatedPoseSource));
    bool edited = false;
    const std::string bytes = e57synth::withEditedXml(real, [&](std::string xml) {
        const std::string pose = "<pose type=\"Structure\">";
        const auto at = xml.find(pose);
        if (at == std::string::npos) return xml;
        edited = true;
        return xml.insert(at + pose.size(), "<rotation type=\"Structure\"><w type=\"Float\">5e-01</w><x type=\"Float\">5e-01</x>"
                                             "<y type=\"Float\">5e-01</y><z type=\"Float\">5e-01</z></rotation>");
    });
    if (bytes.empty() || !edited) {
        ADD_FAILURE() << "could not add a rotation to " << kRotatedPoseSource;
        return {};
    }
    const fs::path out = tmpPath("translationWithRotation.e57");
    writeBytes(out, bytes);
    return out;
}

} // namespace scantag::testio
