#pragma once
// Private to the E57 reader: decodes the point records of one CompressedVector binary section.
// Section layout (ASTM E2807 9.3): a 32-byte section header (id 1, logical length, data and index
// offsets) and then packets: data packets (type 1) carry one buffer per prototype field, index
// (0) and empty (2) packets are skipped. Integer and ScaledInteger fields are bit-packed
// (ceil(log2(max - min + 1)) bits per value, least significant bit first, continuing across byte
// and packet boundaries); Float fields are little-endian IEEE 754 singles or doubles. A record's
// values may sit in different packets, so each field keeps its own byte queue across packets.
// Counts are checked against the section's size before anything is sized from them.
#include "core/base/Result.h"
#include "core/io/e57/E57PagedFile.h"
#include "core/io/e57/E57Schema.h"

#include <cstdint>
#include <vector>

namespace scantag::io::e57 {

class RecordReader {
public:
    // Validates the section header and that recordCount records can fit in the section.
    // A section with recordCount 0 and fileOffset 0 was never written and is not read.
    static Result<RecordReader> open(PagedFile& file, const ScanDesc& scan);

    std::uint64_t recordsLeft() const { return left_; }
    // An upper bound for the records the file can hold, to size buffers safely (<= recordCount).
    std::uint64_t plausibleRecords() const { return plausible_; }
    double fractionDone() const;

    // Decodes the next min(maxRecords, recordsLeft()) records. For each field k with wanted[k],
    // columns[k][0..n) receives its values in field units (ScaledInteger already scaled); other
    // fields are stepped over. Errors when the section runs out of data before recordCount.
    Result<std::size_t> next(std::size_t maxRecords, const std::vector<bool>& wanted, std::vector<std::vector<double>>& columns);

private:
    struct Stream {
        std::vector<std::uint8_t> bytes;
        std::uint64_t bitPos = 0; // bits consumed from bytes[0]
    };

    Status readPacket();
    std::uint64_t available(std::size_t k) const; // whole values ready in stream k
    Error fail(std::string_view what) const;

    PagedFile* file_ = nullptr;
    const ScanDesc* scan_ = nullptr;
    std::uint64_t dataBegin_ = 0, pos_ = 0, end_ = 0; // logical offsets
    std::uint64_t left_ = 0, plausible_ = 0, decoded_ = 0;
    std::vector<Stream> streams_;
    std::vector<std::uint8_t> packet_;
};

} // namespace scantag::io::e57
