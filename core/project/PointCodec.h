#pragma once
// Private to core/project: how one chunk of one point attribute becomes a blob and back.
// Encoding: optional delta (int32 columns), byte-plane shuffle (all byte 0s of the elements, then
// all byte 1s, ...), then one zstd frame carrying its content size and content checksum (XXH64),
// so a damaged blob is reported, never decoded into silent garbage. Reentrant; chunks are
// encoded and decoded on worker threads.
#include "core/base/Result.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace scantag::project::detail {

enum class Transform : std::uint8_t {
    Shuffle = 1,      // byte planes only (floats, colours)
    DeltaShuffle = 2, // int32 differences to the previous element, then byte planes (grid indices)
};

// The codec name stored beside each blob, e.g. "zstd-shuffle"; decode refuses names it does not know.
const char* codecName(Transform t);
bool parseCodecName(const std::string& name, Transform& t);

// A growable byte buffer that is never zero-filled and keeps its capacity, so chunk after chunk
// reuses memory already faulted in (fresh 10 MB buffers cost more in page faults than zstd).
struct ByteBuffer {
    std::unique_ptr<std::uint8_t[]> data;
    std::size_t size = 0, capacity = 0;
    void resize(std::size_t n) {
        if (n > capacity) {
            data.reset(new std::uint8_t[n]);
            capacity = n;
        }
        size = n;
    }
};

// `level`: zstd level; 1 balances speed and size for float scans (see docs/formats/project.md).
// The frame goes to `out`; scratch space is per thread.
void encodeChunk(const void* raw, std::size_t elementCount, std::size_t elementSize, Transform t, ByteBuffer& out,
                 int level = 1);

// Decodes into `out`, which must hold exactly elementCount * elementSize bytes. `what` names the
// chunk in errors ("scan 'a', field xyz, chunk 3"). MalformedFile when the frame is damaged, its
// declared size differs, or the checksum fails.
Status decodeChunk(std::span<const std::uint8_t> blob, void* out, std::size_t elementCount, std::size_t elementSize,
                   Transform t, const std::string& what);

} // namespace scantag::project::detail
