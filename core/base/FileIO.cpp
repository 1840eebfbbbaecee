#include "core/base/FileIO.h"

#include <cerrno>
#include <cstring>
#include <system_error>

namespace scantag {

namespace fs = std::filesystem;

Error fileError(ErrorCode code, std::string_view reader, const fs::path& file, std::string_view position,
                std::string_view what) {
    std::string msg;
    msg.reserve(reader.size() + what.size() + 64);
    msg.append(reader).append(": ").append(file.filename().string()).append(": ");
    if (!position.empty()) msg.append(position).append(": ");
    msg.append(what);
    return makeError(code, std::move(msg));
}

Status checkReadableFile(const fs::path& file, std::string_view reader) {
    std::error_code ec;
    const fs::file_status st = fs::status(file, ec);
    if (st.type() == fs::file_type::not_found)
        return fileError(ErrorCode::NotFound, reader, file, {}, "no such file (" + file.string() + ")");
    if (ec) return fileError(ErrorCode::IoError, reader, file, {}, "cannot stat: " + ec.message());
    if (st.type() == fs::file_type::directory)
        return fileError(ErrorCode::IoError, reader, file, {}, "is a directory, not a file");
    return {};
}

Result<FileBytes> readWholeFile(const fs::path& file, std::string_view reader) {
    if (auto st = checkReadableFile(file, reader); !st) return st.error();

    // "rb": no newline translation, so byte offsets in errors are true file offsets.
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(file.c_str(), "rb"), &std::fclose);
    if (!f) return fileError(ErrorCode::IoError, reader, file, {}, std::string("cannot open: ") + std::strerror(errno));
    // The size comes from the open handle, not the path, so a file replaced in between cannot
    // make the buffer too small.
    if (std::fseek(f.get(), 0, SEEK_END) != 0)
        return fileError(ErrorCode::IoError, reader, file, {}, "cannot seek (not a regular file?)");
    const long end = std::ftell(f.get());
    if (end < 0) return fileError(ErrorCode::IoError, reader, file, {}, "cannot determine the file size");
    std::rewind(f.get());

    FileBytes out;
    out.size = std::size_t(end);
    out.data = std::make_unique_for_overwrite<char[]>(out.size + 1);
    const std::size_t got = out.size ? std::fread(out.data.get(), 1, out.size, f.get()) : 0;
    if (got != out.size)
        return fileError(ErrorCode::IoError, reader, file, {},
                         "read " + std::to_string(got) + " of " + std::to_string(out.size) + " bytes");
    out.data[out.size] = '\0';
    return out;
}

OutputFile::OutputFile(fs::path file, fs::path temp, std::FILE* f, std::string_view writer)
    : file_(std::move(file)), temp_(std::move(temp)), f_(f), writer_(writer) {}

Result<std::unique_ptr<OutputFile>> OutputFile::open(const fs::path& file, std::string_view writer) {
    std::error_code ec;
    if (fs::is_directory(file, ec))
        return fileError(ErrorCode::IoError, writer, file, {}, "is a directory, not a file");
    fs::path temp = file;
    temp += ".partial";
    std::FILE* f = std::fopen(temp.c_str(), "wb");
    if (!f) return fileError(ErrorCode::IoError, writer, file, {}, std::string("cannot create: ") + std::strerror(errno));
    auto out = std::unique_ptr<OutputFile>(new OutputFile(file, temp, f, writer));
    out->buffer.reserve(1 << 22);
    return out;
}

OutputFile::~OutputFile() {
    if (f_) std::fclose(f_);
    if (!committed_) {
        std::error_code ec;
        fs::remove(temp_, ec);
    }
}

Status OutputFile::flush() {
    if (!buffer.empty() && std::fwrite(buffer.data(), 1, buffer.size(), f_) != buffer.size())
        return fileError(ErrorCode::IoError, writer_, file_, {}, std::string("write failed: ") + std::strerror(errno));
    buffer.clear();
    return {};
}

Status OutputFile::flushIfLarge() {
    if (buffer.size() < (1u << 22)) return {};
    return flush();
}

Status OutputFile::commit() {
    if (auto s = flush(); !s) return s;
    const int rc = std::fclose(f_);
    f_ = nullptr;
    if (rc != 0) return fileError(ErrorCode::IoError, writer_, file_, {}, std::string("close failed: ") + std::strerror(errno));
    std::error_code ec;
    fs::rename(temp_, file_, ec);
    if (ec) return fileError(ErrorCode::IoError, writer_, file_, {}, "cannot rename the finished file into place: " + ec.message());
    committed_ = true;
    return {};
}

Status writeWholeFile(const fs::path& file, std::string_view bytes, std::string_view writer) {
    auto out = OutputFile::open(file, writer);
    if (!out) return out.error();
    (*out)->buffer.assign(bytes);
    return (*out)->commit();
}

} // namespace scantag
