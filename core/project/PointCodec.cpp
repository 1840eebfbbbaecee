#include "core/project/PointCodec.h"

#include <zstd.h>

#include <cstring>
#include <memory>

namespace scantag::project::detail {

namespace {

// Float bytes of neighbouring points differ mostly in their low mantissa bytes; grouping each byte
// position together gives zstd long runs of near-equal exponent/sign bytes to work with.
void shuffle(const std::uint8_t* in, std::uint8_t* out, std::size_t n, std::size_t size) {
    for (std::size_t b = 0; b < size; ++b) {
        std::uint8_t* plane = out + b * n;
        const std::uint8_t* src = in + b;
        for (std::size_t i = 0; i < n; ++i) plane[i] = src[i * size];
    }
}

void unshuffle(const std::uint8_t* in, std::uint8_t* out, std::size_t n, std::size_t size) {
    // Blocked so that each pass over the planes writes one cache-resident stretch of the output.
    constexpr std::size_t kBlock = 4096;
    for (std::size_t start = 0; start < n; start += kBlock) {
        const std::size_t end = std::min(n, start + kBlock);
        for (std::size_t b = 0; b < size; ++b) {
            const std::uint8_t* plane = in + b * n;
            std::uint8_t* dst = out + b;
            for (std::size_t i = start; i < end; ++i) dst[i * size] = plane[i];
        }
    }
}

struct CCtxFree { void operator()(ZSTD_CCtx* c) const { ZSTD_freeCCtx(c); } };
struct DCtxFree { void operator()(ZSTD_DCtx* c) const { ZSTD_freeDCtx(c); } };

// One context per thread: creating a zstd context per chunk costs more than compressing a small one.
ZSTD_CCtx* threadCCtx() {
    thread_local std::unique_ptr<ZSTD_CCtx, CCtxFree> ctx(ZSTD_createCCtx());
    return ctx.get();
}
ZSTD_DCtx* threadDCtx() {
    thread_local std::unique_ptr<ZSTD_DCtx, DCtxFree> ctx(ZSTD_createDCtx());
    return ctx.get();
}

} // namespace

const char* codecName(Transform t) { return t == Transform::DeltaShuffle ? "zstd-delta-shuffle" : "zstd-shuffle"; }

bool parseCodecName(const std::string& name, Transform& t) {
    if (name == "zstd-shuffle") { t = Transform::Shuffle; return true; }
    if (name == "zstd-delta-shuffle") { t = Transform::DeltaShuffle; return true; }
    return false;
}

void encodeChunk(const void* raw, std::size_t n, std::size_t size, Transform t, ByteBuffer& out, int level) {
    const std::size_t bytes = n * size;
    thread_local ByteBuffer planes, delta;
    planes.resize(bytes);
    if (t == Transform::DeltaShuffle) {
        delta.resize(bytes);
        auto* d = reinterpret_cast<std::uint32_t*>(delta.data.get());
        std::memcpy(d, raw, bytes);
        // Unsigned wrap-around: differences of any int32 values round-trip exactly.
        for (std::size_t i = n; i-- > 1;) d[i] -= d[i - 1];
        shuffle(delta.data.get(), planes.data.get(), n, 4);
    } else {
        shuffle(static_cast<const std::uint8_t*>(raw), planes.data.get(), n, size);
    }
    out.resize(ZSTD_compressBound(bytes));
    ZSTD_CCtx* c = threadCCtx();
    ZSTD_CCtx_reset(c, ZSTD_reset_session_and_parameters);
    ZSTD_CCtx_setParameter(c, ZSTD_c_compressionLevel, level);
    ZSTD_CCtx_setParameter(c, ZSTD_c_checksumFlag, 1);
    ZSTD_CCtx_setParameter(c, ZSTD_c_contentSizeFlag, 1);
    const std::size_t written = ZSTD_compress2(c, out.data.get(), out.size, planes.data.get(), bytes);
    if (ZSTD_isError(written)) throw std::logic_error(std::string("zstd compress: ") + ZSTD_getErrorName(written));
    out.size = written;
}

Status decodeChunk(std::span<const std::uint8_t> blob, void* out, std::size_t n, std::size_t size, Transform t,
                   const std::string& what) {
    const std::size_t bytes = n * size;
    const unsigned long long declared = ZSTD_getFrameContentSize(blob.data(), blob.size());
    if (declared == ZSTD_CONTENTSIZE_ERROR || declared == ZSTD_CONTENTSIZE_UNKNOWN)
        return Error{ErrorCode::MalformedFile, what + ": compressed data is damaged (no valid zstd frame header)"};
    if (declared != bytes)
        return Error{ErrorCode::MalformedFile, what + ": compressed data declares " + std::to_string(declared) +
                                                   " bytes, the chunk table says " + std::to_string(bytes)};
    thread_local ByteBuffer scratch;
    scratch.resize(bytes ? bytes : 1);
    std::uint8_t* planes = scratch.data.get();
    const std::size_t got = ZSTD_decompressDCtx(threadDCtx(), planes, bytes, blob.data(), blob.size());
    if (ZSTD_isError(got))
        return Error{ErrorCode::MalformedFile, what + ": compressed data is damaged (" + ZSTD_getErrorName(got) + ")"};
    if (got != bytes)
        return Error{ErrorCode::MalformedFile, what + ": decoded " + std::to_string(got) + " bytes, expected " +
                                                   std::to_string(bytes)};
    if (t == Transform::DeltaShuffle) {
        auto* v = static_cast<std::uint32_t*>(out);
        unshuffle(planes, reinterpret_cast<std::uint8_t*>(v), n, 4);
        for (std::size_t i = 1; i < n; ++i) v[i] += v[i - 1];
    } else {
        unshuffle(planes, static_cast<std::uint8_t*>(out), n, size);
    }
    return {};
}

} // namespace scantag::project::detail
