#include "scanpath/io/output.hpp"

#include "scanpath/core/errors.hpp"
#include "scanpath/io/path_channel.hpp"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <mutex>
#include <sys/stat.h>
#include <unistd.h>

namespace scanpath::io {

namespace {

// The temporaries of the open Outputs, for the signal handler: fixed slots (no allocation in
// the handler); a slot's name is written before it is marked used.
constexpr int kTempSlots = 32;
constexpr std::size_t kTempName = 4096;
char g_temp_names[kTempSlots][kTempName];
std::atomic<bool> g_temp_used[kTempSlots];
std::mutex g_temp_mutex; // registering threads (scanpath-paths, scanpath-mesh)

// A slot holding `name`, or -1 when none is free or the name is too long (then an
// interrupted run may leave this temporary behind; the normal paths still remove it).
int register_temp(const std::string& name) {
    if (name.size() >= kTempName)
        return -1;
    std::lock_guard<std::mutex> lk(g_temp_mutex);
    for (int i = 0; i < kTempSlots; ++i)
        if (!g_temp_used[i].load(std::memory_order_acquire)) {
            std::memcpy(g_temp_names[i], name.c_str(), name.size() + 1);
            g_temp_used[i].store(true, std::memory_order_release);
            return i;
        }
    return -1;
}

void release_temp(int slot) {
    if (slot >= 0)
        g_temp_used[slot].store(false, std::memory_order_release);
}

extern "C" void cleanup_and_reraise(int sig) {
    for (int i = 0; i < kTempSlots; ++i)
        if (g_temp_used[i].load(std::memory_order_acquire))
            ::unlink(g_temp_names[i]);
    std::signal(sig, SIG_DFL);
    std::raise(sig);
}

// A name that exists and is not a regular file (device, FIFO), or any name under /dev/
// (/dev/stdout, /dev/fd/N: links to what the shell opened): opened and written directly.
bool is_special_file(const std::string& name) {
    if (name.rfind("/dev/", 0) == 0)
        return true;
    struct stat st {};
    return ::stat(name.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode);
}

} // namespace

void install_signal_cleanup() {
    static std::once_flag once;
    std::call_once(once, [] {
        for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
            struct sigaction sa {};
            sa.sa_handler = cleanup_and_reraise;
            sigemptyset(&sa.sa_mask);
            struct sigaction old {};
            // a signal ignored by the parent (nohup, `&` in a script) stays ignored
            if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN)
                continue;
            ::sigaction(sig, &sa, nullptr);
        }
    });
}

Output::Output(std::string name) : name_(std::move(name)) {
    buf_.reserve(kFlushAt + (64u << 10));
    if (name_.empty() || name_ == "-") {
        fd_ = 1;
        name_ = "<stdout>";
        return;
    }
    if (is_special_file(name_)) {
        fd_ = ::open(name_.c_str(), O_WRONLY | O_CLOEXEC);
        if (fd_ < 0)
            throw OutputError("cannot open " + name_ + ": " + std::strerror(errno), false);
        return;
    }
    tmp_ = name_ + ".tmp." + std::to_string(::getpid());
    temp_slot_ = register_temp(tmp_);
    fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd_ < 0) {
        const int e = errno;
        release_temp(temp_slot_);
        throw OutputError("cannot create " + name_ + ": " + std::strerror(e), false);
    }
}

Output::Output(PathChannel& channel, std::string display)
    : name_(std::move(display)), channel_(&channel) {}

Output::~Output() {
    if (channel_)
        channel_->close(committed_); // not committed: the writer failed (the reader says so)
    if (fd_ > 1) {
        ::close(fd_);
        if (!tmp_.empty())
            ::unlink(tmp_.c_str());
    }
    release_temp(temp_slot_);
}

void Output::flush() {
    if (channel_) {
        buf_.clear();
        return;
    }
    std::size_t off = 0;
    while (off < buf_.size()) {
        const ssize_t w = ::write(fd_, buf_.data() + off, buf_.size() - off);
        if (w < 0) {
            if (errno == EINTR)
                continue;
            const int e = errno;
            buf_.clear();
            throw OutputError("cannot write " + name_ + ": " + std::strerror(e), e == EPIPE);
        }
        off += static_cast<std::size_t>(w);
    }
    buf_.clear();
}

void Output::commit() {
    if (committed_)
        return;
    flush();
    committed_ = true;
    if (channel_)
        channel_->close();
    if (fd_ <= 1)
        return;
    const int fd = fd_;
    fd_ = -1;
    const bool closed = ::close(fd) == 0;
    const int e = errno;
    if (tmp_.empty()) {
        if (!closed)
            throw OutputError("cannot write " + name_ + ": " + std::strerror(e), false);
        return;
    }
    const bool renamed = closed && std::rename(tmp_.c_str(), name_.c_str()) == 0;
    const int re = errno;
    if (!renamed)
        ::unlink(tmp_.c_str());
    release_temp(temp_slot_);
    temp_slot_ = -1;
    if (!closed)
        throw OutputError("cannot write " + name_ + ": " + std::strerror(e), false);
    if (!renamed)
        throw OutputError("cannot rename into " + name_ + ": " + std::strerror(re), false);
}

void write_file_atomic(const std::string& name, std::string_view data) {
    Output out(name);
    out.write(data);
    out.commit();
}

} // namespace scanpath::io
