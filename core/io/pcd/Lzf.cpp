// LZF (Marc Lehmann's liblzf) stream format, decoded from its specification:
//   control byte c < 32:  literal run of c + 1 bytes follows;
//   otherwise:            back-reference, length (c >> 5) + 2, where a length field of 7 takes an
//                         extra byte; distance ((c & 31) << 8) + next byte + 1 back from the output.
// Every read of the input and every write of the window is checked, so corrupt or hostile data
// stops with a message instead of touching memory outside the buffers.
#include "core/io/pcd/Lzf.h"

#include <algorithm>
#include <cstring>
#include <memory>

namespace scantag::io::pcd {

namespace {
constexpr std::size_t kHistory = 8192; // farthest back-reference: ((31 << 8) | 255) + 1
constexpr std::size_t kMaxStep = 264;  // most output of one control: length 7 + 255 + 2
constexpr std::size_t kChunk = std::size_t(256) << 10;
constexpr std::size_t kWindow = kHistory + kChunk + kMaxStep;
} // namespace

std::ptrdiff_t lzfDecodeStream(const std::uint8_t* in, std::size_t inSize, std::size_t outSize, const LzfChunkFn& take,
                               std::string& problem, std::size_t& problemAt) {
    auto buf = std::make_unique_for_overwrite<std::uint8_t[]>(kWindow);
    std::size_t base = 0;  // stream offset of buf[0]
    std::size_t op = 0;    // stream offset of the next decoded byte
    std::size_t given = 0; // stream offset up to which `take` has used the output
    auto fail = [&](std::size_t at, std::string what) {
        problem = std::move(what);
        problemAt = at;
        return kLzfError;
    };
    // Hands [given, op) to `take`, then slides the window down to what is still needed: the
    // history a back-reference may reach and whatever `take` left.
    auto flush = [&]() -> bool {
        const std::ptrdiff_t used = op > given ? take(buf.get() + (given - base), given, op - given) : 0;
        if (used < 0) return false;
        given += std::min(std::size_t(used), op - given);
        const std::size_t keepFrom = std::max(base, std::min(given, op > kHistory ? op - kHistory : std::size_t(0)));
        std::memmove(buf.get(), buf.get() + (keepFrom - base), op - keepFrom);
        base = keepFrom;
        return true;
    };
    std::size_t ip = 0;
    while (ip < inSize) {
        if (op - base + kMaxStep > kWindow) {
            if (!flush()) return kLzfStopped;
            if (op - base + kMaxStep > kWindow) return fail(ip, "internal: the consumer left more than a chunk undecoded");
        }
        std::uint8_t* const w = buf.get() + (op - base);
        const std::size_t at = ip;
        const unsigned ctrl = in[ip++];
        if (ctrl < 32) {
            const std::size_t len = ctrl + 1;
            if (len > inSize - ip) return fail(at, "literal run of " + std::to_string(len) + " bytes runs past the end of the compressed data");
            if (len > outSize - op) return fail(at, "decompressed data is larger than the declared size");
            std::memcpy(w, in + ip, len);
            ip += len;
            op += len;
            continue;
        }
        std::size_t len = ctrl >> 5;
        if (len == 7) {
            if (ip >= inSize) return fail(at, "back-reference length byte missing at the end of the compressed data");
            len += in[ip++];
        }
        if (ip >= inSize) return fail(at, "back-reference distance byte missing at the end of the compressed data");
        const std::size_t dist = ((std::size_t(ctrl) & 31u) << 8) + in[ip++] + 1;
        len += 2;
        if (dist > op)
            return fail(at, "back-reference reaches " + std::to_string(dist) + " bytes back with only " + std::to_string(op) + " bytes decoded");
        if (len > outSize - op) return fail(at, "decompressed data is larger than the declared size");
        // Byte by byte when the source overlaps the destination: that is how LZF encodes runs.
        const std::uint8_t* ref = w - dist;
        if (dist >= len) {
            std::memcpy(w, ref, len);
        } else {
            for (std::size_t k = 0; k < len; ++k) w[k] = ref[k];
        }
        op += len;
    }
    if (!flush()) return kLzfStopped;
    return std::ptrdiff_t(op);
}

std::ptrdiff_t lzfDecompress(const std::uint8_t* in, std::size_t inSize, std::uint8_t* out, std::size_t outSize,
                             std::string& problem, std::size_t& problemAt) {
    const LzfChunkFn copy = [out](const std::uint8_t* data, std::size_t offset, std::size_t len) {
        std::memcpy(out + offset, data, len);
        return std::ptrdiff_t(len);
    };
    return lzfDecodeStream(in, inSize, outSize, copy, problem, problemAt);
}

} // namespace scantag::io::pcd
