#include "core/io/e57/E57RecordReader.h"

#include <algorithm>
#include <cstring>
#include <limits>

namespace scantag::io::e57 {

namespace {

template <typename T>
T loadLe(const std::uint8_t* p) {
    T v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

int streamBits(const Field& f) {
    switch (f.type) {
    case FieldType::Float32: return 32;
    case FieldType::Float64: return 64;
    default: return f.bits;
    }
}

constexpr std::uint64_t kSectionHeaderBytes = 32;
constexpr std::uint64_t kInfinite = std::numeric_limits<std::uint64_t>::max();

} // namespace

Error RecordReader::fail(std::string_view what) const {
    const std::string scanName = scan_->name.empty() ? "scan at XML byte " + std::to_string(scan_->xmlOffset) : "scan '" + scan_->name + "'";
    return file_->error(PagedFile::at(pos_), scanName + ": " + std::string(what));
}

Result<RecordReader> RecordReader::open(PagedFile& file, const ScanDesc& scan) {
    RecordReader r;
    r.file_ = &file;
    r.scan_ = &scan;
    r.streams_.resize(scan.fields.size());
    if (scan.recordCount == 0 && scan.sectionPhysicalOffset == 0) return r;

    std::uint64_t begin = 0;
    if (!file.toLogical(scan.sectionPhysicalOffset, begin))
        return file.error("XML byte " + std::to_string(scan.xmlOffset),
                          "points section offset " + std::to_string(scan.sectionPhysicalOffset) + " lies outside the file's pages");
    r.pos_ = begin;
    std::uint8_t h[kSectionHeaderBytes];
    if (auto s = file.read(begin, sizeof h, h, "CompressedVector section header"); !s) return s.error();
    const std::uint64_t length = loadLe<std::uint64_t>(h + 8);
    const std::uint64_t dataPhysical = loadLe<std::uint64_t>(h + 16);
    if (h[0] != 1)
        return r.fail("CompressedVector section header has section id " + std::to_string(h[0]) + ", expected 1 (bad header)");
    if (length < kSectionHeaderBytes || length > file.logicalSize() - begin)
        return r.fail("CompressedVector section length " + std::to_string(length) + " does not fit in the file");
    r.end_ = begin + length;
    r.dataBegin_ = r.pos_ = r.end_;
    if (scan.recordCount == 0) return r;

    std::uint64_t dataLogical = 0;
    if (!file.toLogical(dataPhysical, dataLogical) || dataLogical < begin + kSectionHeaderBytes || dataLogical >= r.end_)
        return r.fail("data offset " + std::to_string(dataPhysical) + " lies outside its CompressedVector section");
    r.dataBegin_ = r.pos_ = dataLogical;

    // Every record takes its fields' bits in the section; a recordCount beyond that is a lie we
    // must not size anything from (a record of zero-bit fields is counted as one bit).
    std::uint64_t bitsPerRecord = 0;
    for (const Field& f : scan.fields) bitsPerRecord += std::uint64_t(streamBits(f));
    const std::uint64_t payloadBits = (r.end_ - dataLogical) * 8;
    r.plausible_ = std::min(scan.recordCount, payloadBits / std::max<std::uint64_t>(1, bitsPerRecord));
    if (scan.recordCount > r.plausible_)
        return r.fail("recordCount " + std::to_string(scan.recordCount) + " records of " + std::to_string(bitsPerRecord) +
                      " bits cannot fit in the section's " + std::to_string(r.end_ - dataLogical) + " data bytes");
    if (scan.recordCount > std::uint64_t(std::numeric_limits<std::int32_t>::max()))
        return file.error(PagedFile::at(begin), "more than 2^31-1 points in one scan are not supported", ErrorCode::UnsupportedFormat);
    r.left_ = scan.recordCount;
    return r;
}

double RecordReader::fractionDone() const {
    if (end_ <= dataBegin_) return 1.0;
    return double(pos_ - dataBegin_) / double(end_ - dataBegin_);
}

std::uint64_t RecordReader::available(std::size_t k) const {
    const int bits = streamBits(scan_->fields[k]);
    if (bits == 0) return kInfinite; // a constant field takes no bytes at all
    return (std::uint64_t(streams_[k].bytes.size()) * 8 - streams_[k].bitPos) / std::uint64_t(bits);
}

Status RecordReader::readPacket() {
    if (end_ - pos_ < 4) return fail("the section ends after " + std::to_string(decoded_) + " of " + std::to_string(scan_->recordCount) + " records");
    std::uint8_t h[4];
    if (auto s = file_->read(pos_, 4, h, "packet header"); !s) return s;
    const std::uint64_t length = std::uint64_t(loadLe<std::uint16_t>(h + 2)) + 1;
    if (length < 4 || length > end_ - pos_)
        return fail("packet of type " + std::to_string(h[0]) + " and " + std::to_string(length) + " bytes does not fit in its section (" +
                    std::to_string(end_ - pos_) + " bytes left)");
    if (h[0] == 0 || h[0] == 2) { // index and empty packets carry no records
        pos_ += length;
        return {};
    }
    if (h[0] != 1) return fail("unknown packet type " + std::to_string(h[0]));
    if (length < 6) return fail("data packet of " + std::to_string(length) + " bytes is shorter than its header");
    packet_.resize(std::size_t(length));
    if (auto s = file_->read(pos_, std::size_t(length), packet_.data(), "data packet"); !s) return s;
    const std::size_t count = loadLe<std::uint16_t>(packet_.data() + 4);
    if (count != streams_.size())
        return fail("data packet has " + std::to_string(count) + " bytestreams but the prototype has " + std::to_string(streams_.size()) +
                    " fields");
    std::size_t at = 6 + 2 * count;
    if (at > length) return fail("data packet of " + std::to_string(length) + " bytes cannot hold its " + std::to_string(count) + " buffer lengths");
    std::size_t total = 0;
    for (std::size_t k = 0; k < count; ++k) total += loadLe<std::uint16_t>(packet_.data() + 6 + 2 * k);
    if (total > length - at)
        return fail("data packet buffers total " + std::to_string(total) + " bytes, the packet holds only " + std::to_string(length - at));
    for (std::size_t k = 0; k < count; ++k) {
        const std::size_t n = loadLe<std::uint16_t>(packet_.data() + 6 + 2 * k);
        Stream& s = streams_[k];
        // Drop what was consumed before growing, so a long scan keeps each queue at about a packet.
        const std::size_t consumed = std::size_t(s.bitPos / 8);
        if (consumed > 0 && consumed >= s.bytes.size() / 2) {
            s.bytes.erase(s.bytes.begin(), s.bytes.begin() + std::ptrdiff_t(consumed));
            s.bitPos -= std::uint64_t(consumed) * 8;
        }
        s.bytes.insert(s.bytes.end(), packet_.data() + at, packet_.data() + at + n);
        at += n;
    }
    pos_ += length;
    return {};
}

Result<std::size_t> RecordReader::next(std::size_t maxRecords, const std::vector<bool>& wanted,
                                       std::vector<std::vector<double>>& columns) {
    const std::size_t fieldCount = streams_.size();
    std::uint64_t n = std::min<std::uint64_t>(maxRecords, left_);
    if (n == 0) return std::size_t(0);
    auto minAvailable = [&] {
        std::uint64_t m = kInfinite;
        for (std::size_t k = 0; k < fieldCount; ++k) m = std::min(m, available(k));
        return m;
    };
    std::uint64_t avail = minAvailable();
    while (avail < n && pos_ < end_) {
        if (auto s = readPacket(); !s) return s.error();
        avail = minAvailable();
    }
    n = std::min(n, avail);
    if (n == 0)
        return fail("the section ends after " + std::to_string(decoded_) + " of " + std::to_string(scan_->recordCount) + " records");

    columns.resize(fieldCount);
    for (std::size_t k = 0; k < fieldCount; ++k) {
        const Field& f = scan_->fields[k];
        Stream& s = streams_[k];
        const int bits = streamBits(f);
        if (!wanted[k]) {
            s.bitPos += n * std::uint64_t(bits);
            continue;
        }
        std::vector<double>& out = columns[k];
        out.resize(std::size_t(n));
        const std::uint8_t* base = s.bytes.data();
        const std::size_t size = s.bytes.size();
        if (f.type == FieldType::Float32 || f.type == FieldType::Float64) {
            // Float streams hold only whole values, so their queues stay byte-aligned.
            std::size_t byte = std::size_t(s.bitPos / 8);
            if (f.type == FieldType::Float32) {
                for (std::size_t i = 0; i < n; ++i, byte += 4) out[i] = double(loadLe<float>(base + byte));
            } else {
                for (std::size_t i = 0; i < n; ++i, byte += 8) out[i] = loadLe<double>(base + byte);
            }
            s.bitPos = std::uint64_t(byte) * 8;
            continue;
        }
        const std::uint64_t range = std::uint64_t(f.maximum) - std::uint64_t(f.minimum);
        const bool scaled = f.type == FieldType::ScaledInteger;
        if (bits == 0) {
            const double v = scaled ? double(f.minimum) * f.scale + f.offset : double(f.minimum);
            std::fill(out.begin(), out.end(), v);
            continue;
        }
        const std::uint64_t mask = bits == 64 ? ~std::uint64_t(0) : (std::uint64_t(1) << bits) - 1;
        std::uint64_t bitPos = s.bitPos;
        for (std::size_t i = 0; i < n; ++i, bitPos += std::uint64_t(bits)) {
            const std::size_t byte = std::size_t(bitPos >> 3);
            const int shift = int(bitPos & 7);
            std::uint64_t lo = 0;
            if (byte + 8 <= size) std::memcpy(&lo, base + byte, 8);
            else std::memcpy(&lo, base + byte, size - byte);
            std::uint64_t raw = lo >> shift;
            if (shift + bits > 64) raw |= std::uint64_t(base[byte + 8]) << (64 - shift);
            raw &= mask;
            if (raw > range) {
                s.bitPos = bitPos;
                return fail("record " + std::to_string(decoded_ + i) + ": field '" + f.name + "' holds minimum + " + std::to_string(raw) +
                            ", outside its range " + std::to_string(f.minimum) + ".." + std::to_string(f.maximum));
            }
            const auto value = std::int64_t(std::uint64_t(f.minimum) + raw);
            out[i] = scaled ? double(value) * f.scale + f.offset : double(value);
        }
        s.bitPos = bitPos;
    }
    left_ -= n;
    decoded_ += n;
    return std::size_t(n);
}

} // namespace scantag::io::e57
