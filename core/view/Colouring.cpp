#include "core/view/Colouring.h"

#include <algorithm>
#include <cmath>

namespace scantag::view {
namespace {

constexpr std::size_t kSceneSampleBudget = std::size_t(1) << 20;

std::uint8_t toByte(float v) { return std::uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

Rgb8 lerp(const Rgb8& a, const Rgb8& b, float t) {
    Rgb8 out{};
    for (int c = 0; c < 3; ++c) out[c] = std::uint8_t(std::lround(a[c] + (float(b[c]) - float(a[c])) * t));
    return out;
}

Rgb8 hsvToRgb(float hueTurns, float s, float v) {
    const float h = (hueTurns - std::floor(hueTurns)) * 6.0f;
    const int sector = int(h) % 6;
    const float f = h - std::floor(h);
    const float p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
    float r = v, g = t, b = p;
    switch (sector) {
    case 0: r = v; g = t; b = p; break;
    case 1: r = q; g = v; b = p; break;
    case 2: r = p; g = v; b = t; break;
    case 3: r = p; g = q; b = v; break;
    case 4: r = t; g = p; b = v; break;
    default: r = v; g = p; b = q; break;
    }
    return {toByte(r), toByte(g), toByte(b)};
}

// Each scan contributes samples in proportion to its size so a huge scan is not under-represented
// and a tiny one does not dominate the quantiles.
template <typename ValueOf>
std::vector<float> sampleScene(std::span<const Scan* const> scans, bool (*eligible)(const Scan&), ValueOf valueOf) {
    std::size_t total = 0;
    for (const Scan* s : scans)
        if (s && eligible(*s)) total += s->cloud.size();
    std::vector<float> samples;
    if (total == 0) return samples;
    const std::size_t stride = std::max<std::size_t>(1, total / kSceneSampleBudget);
    samples.reserve(total / stride + scans.size());
    for (std::size_t k = 0; k < scans.size(); ++k) {
        const Scan* s = scans[k];
        if (!s || !eligible(*s)) continue;
        for (std::size_t i = 0; i < s->cloud.size(); i += stride) samples.push_back(valueOf(k, i));
    }
    return samples;
}

bool hasIntensity(const Scan& s) { return s.cloud.hasIntensity(); }
bool anyPoints(const Scan& s) { return !s.cloud.empty(); }

} // namespace

ValueRange robustRange(std::span<const float> values, double lowFraction, double highFraction, std::size_t maxSamples) {
    if (values.empty()) return {};
    const std::size_t stride = std::max<std::size_t>(1, values.size() / std::max<std::size_t>(1, maxSamples));
    std::vector<float> sample;
    sample.reserve(values.size() / stride + 1);
    for (std::size_t i = 0; i < values.size(); i += stride)
        if (std::isfinite(values[i])) sample.push_back(values[i]);
    if (sample.empty()) return {};
    lowFraction = std::clamp(lowFraction, 0.0, 1.0);
    highFraction = std::clamp(highFraction, lowFraction, 1.0);
    const auto at = [&](double fraction) {
        const auto k = std::size_t(std::lround(fraction * double(sample.size() - 1)));
        std::nth_element(sample.begin(), sample.begin() + std::ptrdiff_t(k), sample.end());
        return sample[k];
    };
    const float low = at(lowFraction);
    const float high = at(highFraction);
    return {low, std::max(low, high)};
}

float normalise(float v, ValueRange range) {
    const float span = range.high - range.low;
    if (!(span > 0.0f)) return 0.5f;
    return std::clamp((v - range.low) / span, 0.0f, 1.0f);
}

Rgb8 greyRamp(float t) {
    const std::uint8_t g = toByte(t);
    return {g, g, g};
}

Rgb8 heightRamp(float t) {
    static constexpr Rgb8 stops[] = {{0, 0, 255}, {0, 255, 255}, {0, 255, 0}, {255, 255, 0}, {255, 0, 0}};
    t = std::clamp(std::isfinite(t) ? t : 0.0f, 0.0f, 1.0f) * 4.0f;
    const int i = std::min(3, int(t));
    return lerp(stops[i], stops[i + 1], t - float(i));
}

Rgb8 scanPaletteColour(int scanIndex) {
    // Okabe–Ito-like, chosen to stay distinguishable for common colour-vision deficiencies.
    static constexpr Rgb8 table[] = {{230, 159, 0},  {86, 180, 233},  {0, 158, 115},  {240, 228, 66}, {0, 114, 178},
                                     {213, 94, 0},   {204, 121, 167}, {150, 210, 40},  {120, 60, 200}, {255, 255, 255}};
    constexpr int n = int(std::size(table));
    scanIndex = std::max(scanIndex, 0);
    if (scanIndex < n) return table[scanIndex];
    constexpr float goldenTurns = 0.6180339887f;
    return hsvToRgb(0.13f + goldenTurns * float(scanIndex - n), 0.75f, 0.95f);
}

ValueRange sceneIntensityRange(std::span<const Scan* const> scans) {
    const auto samples = sampleScene(scans, &hasIntensity, [&](std::size_t k, std::size_t i) { return scans[k]->cloud.intensity[i]; });
    return robustRange(samples, 0.02, 0.98, samples.size());
}

ValueRange sceneHeightRange(std::span<const Scan* const> scans, std::span<const Eigen::Isometry3d> poses) {
    const auto samples = sampleScene(scans, &anyPoints, [&](std::size_t k, std::size_t i) {
        const Eigen::Isometry3d& pose = k < poses.size() ? poses[k] : scans[k]->worldFromScan;
        return float((pose * scans[k]->cloud.pointD(i)).z());
    });
    return robustRange(samples, 0.02, 0.98, samples.size());
}

std::vector<Rgb8> colourScan(const Scan& scan, int scanIndex, ColourMode mode, ValueRange range,
                             const Eigen::Isometry3d* pose) {
    const Eigen::Isometry3d& worldFromScan = pose ? *pose : scan.worldFromScan;
    const Cloud& c = scan.cloud;
    const std::size_t n = c.size();
    if (mode == ColourMode::Rgb) {
        if (c.hasRgb()) return c.rgb;
        mode = ColourMode::Intensity;
    }
    std::vector<Rgb8> out(n);
    switch (mode) {
    case ColourMode::Intensity:
        if (!c.hasIntensity()) {
            std::fill(out.begin(), out.end(), Rgb8{200, 200, 200});
            break;
        }
        for (std::size_t i = 0; i < n; ++i) out[i] = greyRamp(normalise(c.intensity[i], range));
        break;
    case ColourMode::Scan:
        std::fill(out.begin(), out.end(), scanPaletteColour(scanIndex));
        break;
    case ColourMode::Height: {
        // World z of a local float position is a dot product plus an offset; folding the cloud's
        // double origin into the offset keeps the loop in float without losing precision.
        const Eigen::Vector3d row = worldFromScan.linear().row(2).transpose();
        const double offset = worldFromScan.translation().z() + row.dot(c.origin) - double(range.low);
        const Eigen::Vector3f rowF = row.cast<float>();
        const float span = range.high - range.low;
        const float invSpan = span > 0.0f ? 1.0f / span : 0.0f;
        const float offsetF = float(offset);
        for (std::size_t i = 0; i < n; ++i) {
            const float t = span > 0.0f ? (rowF.dot(c.positions[i]) + offsetF) * invSpan : 0.5f;
            out[i] = heightRamp(t);
        }
        break;
    }
    case ColourMode::Rgb: break; // handled above
    }
    return out;
}

std::vector<std::vector<Rgb8>> colourScene(std::span<const Scan* const> scans, ColourMode mode,
                                           std::span<const Eigen::Isometry3d> poses) {
    ValueRange range;
    if (mode == ColourMode::Height) range = sceneHeightRange(scans, poses);
    else if (mode == ColourMode::Intensity || mode == ColourMode::Rgb) range = sceneIntensityRange(scans);
    std::vector<std::vector<Rgb8>> out;
    out.reserve(scans.size());
    for (std::size_t i = 0; i < scans.size(); ++i)
        out.push_back(scans[i] ? colourScan(*scans[i], int(i), mode, range, i < poses.size() ? &poses[i] : nullptr)
                               : std::vector<Rgb8>{});
    return out;
}

} // namespace scantag::view
