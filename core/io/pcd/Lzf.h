#pragma once
// Private to the PCD reader: a bounds-checked LZF decoder (the liblzf format PCL uses for
// DATA binary_compressed). Corrupt input yields an error, never a read or write out of bounds.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

namespace scantag::io::pcd {

// One 3-byte LZF back-reference expands to at most 264 bytes, a literal run never grows: a stream
// of n bytes therefore decodes to at most kLzfMaxExpansion * n bytes. Used to refuse an absurd
// declared size before allocating for it.
inline constexpr std::uint64_t kLzfMaxExpansion = 88;

// Receives consecutive pieces of the decoded stream: `data` holds decoded bytes [offset,
// offset + len). Returns how many leading bytes it used; the rest (fewer than 64) is offered again,
// followed by more, on the next call. A negative return stops the decoding (cancel).
using LzfChunkFn = std::function<std::ptrdiff_t(const std::uint8_t* data, std::size_t offset, std::size_t len)>;

inline constexpr std::ptrdiff_t kLzfError = -1;
inline constexpr std::ptrdiff_t kLzfStopped = -2;

// Decodes in[0, inSize), at most outSize bytes, through a fixed window of the last 8 KiB (the
// farthest an LZF back-reference reaches) plus a chunk, handing each chunk to `take`: the decoded
// stream never exists whole. Returns the number of bytes decoded, kLzfStopped when `take` stopped
// it, or kLzfError with `problem` set (truncated control sequence, back-reference before the start,
// more output than outSize), `problemAt` being the input offset of the offending control byte.
std::ptrdiff_t lzfDecodeStream(const std::uint8_t* in, std::size_t inSize, std::size_t outSize, const LzfChunkFn& take,
                               std::string& problem, std::size_t& problemAt);

// The same into one buffer out[0, outSize).
std::ptrdiff_t lzfDecompress(const std::uint8_t* in, std::size_t inSize, std::uint8_t* out, std::size_t outSize,
                             std::string& problem, std::size_t& problemAt);

} // namespace scantag::io::pcd
