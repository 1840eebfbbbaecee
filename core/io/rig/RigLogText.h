#pragma once
// Private to core/io/rig: the text structure the two rig log layouts share (docs/formats/rig-logs.md):
// the "# scantag-rig <kind> <version>" line, the "# key=value" header block, comma-separated data
// rows, and the bookkeeping for rows that are skipped as malformed.
#include "core/base/Result.h"
#include "core/tasks/TaskContext.h"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace scantag::io::rig {

inline constexpr std::string_view kRigMagic = "scantag-rig";
inline constexpr long kRigVersion = 1;
// Angles beyond this are not angles a rig logs; rejecting them keeps theta1 = start + i * step finite.
inline constexpr double kMaxAngleRad = 1000.0;

// Splits "# scantag-rig <kind> <version>"; false when the line is not of that form.
bool parseMagicLine(std::string_view line, std::string& kind, long& version);

struct HeaderEntry {
    std::string_view key, value; // blanks trimmed
    std::size_t line = 0;
};

// The header of a rig log: every "# key=value" line of the leading comment block. Comment lines
// without '=' are ignored. A key given twice is an error (which one would win is not obvious).
class RigHeader {
public:
    RigHeader(std::string_view reader, std::filesystem::path file) : reader_(reader), file_(std::move(file)) {}

    // Reads the magic line (must name `kind`, version 1) and the header block; afterwards body()
    // is the rest of the text and bodyFirstLine() its first line number.
    Status parse(std::string_view bytes, std::string_view kind);

    const HeaderEntry* find(std::string_view key) const;
    std::vector<const HeaderEntry*> all(std::string_view key) const; // for repeatable keys (station)
    // A finite number in [min, max]; `present` (when given) tells whether the key was there.
    // Missing and required: MalformedFile naming the key.
    Status number(std::string_view key, double& out, bool required, double min, double max, bool* present = nullptr) const;
    // Exactly n comma-separated finite numbers, each of magnitude <= maxAbs.
    Status numbers(std::string_view key, double* out, int n, bool required, double maxAbs) const;
    // The keys both layouts check first: range_min_m / range_max_m (optional; when absent, or when
    // `readRange` is false, the values passed in stay) must give a non-empty interval within
    // 0..10000 m, and `units`, when given, must be m,rad,s.
    Status rangeAndUnits(double& rangeMin, double& rangeMax, bool readRange) const;
    // Keys other than `known` and not repeatable get one warning listing them (forward compatibility).
    void warnUnknown(const std::vector<std::string_view>& known, const TaskContext& ctx) const;

    std::string_view body() const { return body_; }
    std::size_t bodyFirstLine() const { return bodyLine_; }
    std::string_view reader() const { return reader_; }
    const std::filesystem::path& file() const { return file_; }

    Error error(ErrorCode code, std::size_t line, std::string_view what) const;

private:
    std::string reader_;
    std::filesystem::path file_;
    std::vector<HeaderEntry> entries_;
    std::string_view body_;
    std::size_t bodyLine_ = 1;
};

// The comma-separated fields of a data row, each trimmed of blanks.
void splitFields(std::string_view line, std::vector<std::string_view>& out);
// A whole field as a finite number (locale-free); NaN and infinities are rejected.
bool finiteNumber(std::string_view field, double& out);

// Counts good and skipped rows and remembers the first skipped one for the message.
class RowTally {
public:
    void good() { ++good_; }
    void bad(std::size_t line, std::string why);
    std::size_t goodCount() const { return good_; }
    std::size_t badCount() const { return bad_; }
    // MalformedFile when more than half the rows are bad or none is good; otherwise one ctx.warn
    // when some were skipped.
    Status finish(const RigHeader& header, const TaskContext& ctx, std::string_view rowNoun) const;

private:
    std::size_t good_ = 0, bad_ = 0, firstBadLine_ = 0;
    std::string firstWhy_;
};

// How many rows between progress reports and cancel checks.
inline constexpr std::size_t kRowStride = 256;

} // namespace scantag::io::rig
