// MappedFile and its SIGBUS guard (see IoSupport.h). The guard keeps a fixed table of the live
// mappings' address ranges, written with atomics only, so the signal handler can read it without
// locks; a process with more live mappings than slots reads the extra files whole instead.
#include "core/io/IoSupport.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <mutex>

#if defined(__unix__)
#include <csignal>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#endif

namespace scantag::io::detail {

namespace fs = std::filesystem;

#if defined(__unix__)
namespace {

struct GuardSlot {
    std::atomic<bool> used{false};
    std::atomic<std::uintptr_t> begin{0}; // 0 while the slot is being filled or emptied
    std::atomic<std::uintptr_t> end{0};   // page-rounded end of the mapping
    std::atomic<bool> hit{false};
};
constexpr int kGuardSlots = 64;
GuardSlot g_slots[kGuardSlots];
struct sigaction g_previous {};
std::once_flag g_installOnce;
std::uintptr_t g_pageSize = 4096;

void onSigbus(int sig, siginfo_t* info, void* uctx) {
    const auto addr = reinterpret_cast<std::uintptr_t>(info->si_addr);
    // Only an access fault carries an address (a SIGBUS sent by kill() does not).
    const bool fault = info->si_code == BUS_ADRERR;
    for (GuardSlot& s : g_slots) {
        if (!fault) break;
        const std::uintptr_t b = s.begin.load(std::memory_order_acquire);
        const std::uintptr_t e = s.end.load(std::memory_order_acquire);
        if (b == 0 || addr < b || addr >= e) continue;
        // Zero pages from the faulting page to the end of the mapping: every later touch of the
        // vanished part reads zeros instead of faulting again. mmap is a plain system call on
        // Linux, safe here although POSIX does not list it as async-signal-safe.
        const std::uintptr_t page = addr & ~(g_pageSize - 1);
        void* p = ::mmap(reinterpret_cast<void*>(page), e - page, PROT_READ, MAP_PRIVATE | MAP_ANONYMOUS | MAP_FIXED, -1, 0);
        if (p != MAP_FAILED) {
            s.hit.store(true, std::memory_order_release);
            return;
        }
    }
    // Not one of ours: act as if we were not installed.
    if (g_previous.sa_flags & SA_SIGINFO) {
        if (g_previous.sa_sigaction) g_previous.sa_sigaction(sig, info, uctx);
        return;
    }
    if (g_previous.sa_handler == SIG_IGN) return;
    if (g_previous.sa_handler == SIG_DFL) {
        // Returning re-executes a faulting access, which now terminates the process as usual; a
        // sent signal is raised again (blocked until we return), with the same end.
        ::signal(sig, SIG_DFL);
        if (info->si_code <= 0) ::raise(sig);
        return;
    }
    g_previous.sa_handler(sig);
}

void installGuard() {
    g_pageSize = std::uintptr_t(::sysconf(_SC_PAGESIZE));
    struct sigaction sa {};
    sa.sa_sigaction = &onSigbus;
    sa.sa_flags = SA_SIGINFO | SA_ONSTACK;
    sigemptyset(&sa.sa_mask);
    ::sigaction(SIGBUS, &sa, &g_previous);
}

int claimSlot(const void* data, std::size_t size) {
    std::call_once(g_installOnce, installGuard);
    for (int i = 0; i < kGuardSlots; ++i) {
        bool expected = false;
        if (!g_slots[i].used.compare_exchange_strong(expected, true)) continue;
        const auto b = reinterpret_cast<std::uintptr_t>(data);
        g_slots[i].hit.store(false);
        g_slots[i].end.store((b + size + g_pageSize - 1) & ~(g_pageSize - 1), std::memory_order_release);
        g_slots[i].begin.store(b, std::memory_order_release);
        return i;
    }
    return -1;
}

void releaseSlot(int i) {
    g_slots[i].begin.store(0, std::memory_order_release);
    g_slots[i].end.store(0, std::memory_order_release);
    g_slots[i].used.store(false, std::memory_order_release);
}

} // namespace
#endif

Result<MappedFile> MappedFile::open(const fs::path& file, std::string_view reader) {
    if (auto st = checkReadableFile(file, reader); !st) return st.error();
    MappedFile m;
#if defined(__unix__)
    // Small files gain nothing from a mapping (and a page per file); so do non-regular ones.
    constexpr std::size_t kMapAbove = std::size_t(1) << 20;
    const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return fileError(ErrorCode::IoError, reader, file, {}, std::string("cannot open: ") + std::strerror(errno));
    struct stat st {};
    if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && std::size_t(st.st_size) > kMapAbove) {
        void* p = ::mmap(nullptr, std::size_t(st.st_size), PROT_READ, MAP_PRIVATE, fd, 0);
        if (p != MAP_FAILED) {
            const int slot = claimSlot(p, std::size_t(st.st_size));
            if (slot >= 0) {
                ::madvise(p, std::size_t(st.st_size), MADV_SEQUENTIAL);
                m.data_ = static_cast<const char*>(p);
                m.size_ = std::size_t(st.st_size);
                m.mapped_ = true;
                m.guardSlot_ = slot;
                m.fd_ = fd; // kept to compare the file's size after the parse
                return m;
            }
            ::munmap(p, std::size_t(st.st_size)); // no guard slot free: read it whole instead
        }
    }
    ::close(fd);
#endif
    auto bytes = readWholeFile(file, reader);
    if (!bytes) return bytes.error();
    m.fallback_ = std::move(bytes.value());
    m.data_ = m.fallback_.data.get();
    m.size_ = m.fallback_.size;
    return m;
}

MappedFile::MappedFile(MappedFile&& o) noexcept
    : data_(o.data_), size_(o.size_), mapped_(o.mapped_), fd_(o.fd_), guardSlot_(o.guardSlot_), released_(o.released_),
      fallback_(std::move(o.fallback_)) {
    o.data_ = nullptr;
    o.size_ = 0;
    o.mapped_ = false;
    o.fd_ = -1;
    o.guardSlot_ = -1;
}

MappedFile::~MappedFile() {
#if defined(__unix__)
    if (mapped_) {
        releaseSlot(guardSlot_); // before the unmap, so a later mapping at this address is not taken for ours
        ::munmap(const_cast<char*>(data_), size_);
    }
    if (fd_ >= 0) ::close(fd_);
#endif
}

bool MappedFile::changed() const {
#if defined(__unix__)
    if (!mapped_) return false; // a private copy cannot change under us
    if (g_slots[guardSlot_].hit.load(std::memory_order_acquire)) return true;
    struct stat st {};
    return ::fstat(fd_, &st) != 0 || std::size_t(st.st_size) < size_;
#else
    return false;
#endif
}

void MappedFile::releaseRange(std::size_t begin, std::size_t end) {
#if defined(__unix__)
    if (!mapped_ || begin >= end || end > size_) return;
    const std::size_t page = std::size_t(g_pageSize);
    const std::size_t from = (begin + page - 1) / page * page, to = end / page * page;
    if (from < to) ::madvise(const_cast<char*>(data_) + from, to - from, MADV_DONTNEED);
#else
    (void)begin;
    (void)end;
#endif
}

void MappedFile::releaseBefore(std::size_t offset) {
#if defined(__unix__)
    // Whole pages only, and in steps of 2 MiB so the system call stays rare (one per ~100k points).
    constexpr std::size_t kStep = std::size_t(2) << 20;
    if (!mapped_ || offset > size_ || offset < released_ + kStep) return;
    releaseRange(released_, offset);
    released_ = offset / std::size_t(g_pageSize) * std::size_t(g_pageSize);
#else
    (void)offset;
#endif
}

} // namespace scantag::io::detail
