// LZF (Marc Lehmann's liblzf) stream format, decoded from its specification:
//   control byte c < 32:  literal run of c + 1 bytes follows;
//   otherwise:            back-reference, length (c >> 5) + 2, where a length field of 7 takes an
//                         extra byte; distance ((c & 31) << 8) + next byte + 1 back from the output.
// Every read of the input and every write of the output is checked, so corrupt or hostile data
// stops with a message instead of touching memory outside the two buffers.
#include "core/io/pcd/Lzf.h"

#include <cstring>

namespace scantag::io::pcd {

std::ptrdiff_t lzfDecompress(const std::uint8_t* in, std::size_t inSize, std::uint8_t* out, std::size_t outSize,
                             std::string& problem, std::size_t& problemAt) {
    std::size_t ip = 0, op = 0;
    while (ip < inSize) {
        const std::size_t at = ip;
        const unsigned ctrl = in[ip++];
        if (ctrl < 32) {
            const std::size_t len = ctrl + 1;
            if (len > inSize - ip) {
                problem = "literal run of " + std::to_string(len) + " bytes runs past the end of the compressed data";
                problemAt = at;
                return -1;
            }
            if (len > outSize - op) {
                problem = "decompressed data is larger than the declared size";
                problemAt = at;
                return -1;
            }
            std::memcpy(out + op, in + ip, len);
            ip += len;
            op += len;
            continue;
        }
        std::size_t len = ctrl >> 5;
        if (len == 7) {
            if (ip >= inSize) {
                problem = "back-reference length byte missing at the end of the compressed data";
                problemAt = at;
                return -1;
            }
            len += in[ip++];
        }
        if (ip >= inSize) {
            problem = "back-reference distance byte missing at the end of the compressed data";
            problemAt = at;
            return -1;
        }
        const std::size_t dist = ((std::size_t(ctrl) & 31u) << 8) + in[ip++] + 1;
        len += 2;
        if (dist > op) {
            problem = "back-reference reaches " + std::to_string(dist) + " bytes back with only " + std::to_string(op) +
                      " bytes decoded";
            problemAt = at;
            return -1;
        }
        if (len > outSize - op) {
            problem = "decompressed data is larger than the declared size";
            problemAt = at;
            return -1;
        }
        // Byte by byte when the source overlaps the destination: that is how LZF encodes runs.
        const std::uint8_t* ref = out + (op - dist);
        if (dist >= len) {
            std::memcpy(out + op, ref, len);
        } else {
            for (std::size_t k = 0; k < len; ++k) out[op + k] = ref[k];
        }
        op += len;
    }
    return std::ptrdiff_t(op);
}

} // namespace scantag::io::pcd
