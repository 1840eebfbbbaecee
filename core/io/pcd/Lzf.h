#pragma once
// Private to the PCD reader: a bounds-checked LZF decompressor (the liblzf format PCL uses for
// DATA binary_compressed). Corrupt input yields an error, never a read or write out of bounds.
#include <cstddef>
#include <cstdint>
#include <string>

namespace scantag::io::pcd {

// One 3-byte LZF back-reference expands to at most 264 bytes, a literal run never grows: a stream
// of n bytes therefore decodes to at most kLzfMaxExpansion * n bytes. Used to refuse an absurd
// declared size before allocating for it.
inline constexpr std::uint64_t kLzfMaxExpansion = 88;

// Decodes all of in[0, inSize) into out[0, outSize). Returns the number of bytes written, or -1 with
// `problem` set (truncated control sequence, back-reference before the start, output overflow),
// `problemAt` being the input offset of the offending control byte.
std::ptrdiff_t lzfDecompress(const std::uint8_t* in, std::size_t inSize, std::uint8_t* out, std::size_t outSize,
                             std::string& problem, std::size_t& problemAt);

} // namespace scantag::io::pcd
