#include "scanpath/io/output.hpp"

#include "scanpath/core/errors.hpp"
#include "scanpath/io/path_channel.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

namespace scanpath::io {

Output::Output(std::string name) : name_(std::move(name)) {
    buf_.reserve(kFlushAt + (64u << 10));
    if (name_.empty() || name_ == "-") {
        fd_ = 1;
        name_ = "<stdout>";
        return;
    }
    tmp_ = name_ + ".tmp." + std::to_string(::getpid());
    fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd_ < 0)
        throw OutputError("cannot create " + name_ + ": " + std::strerror(errno), false);
}

Output::Output(PathChannel& channel, std::string display)
    : name_(std::move(display)), channel_(&channel) {}

Output::~Output() {
    if (channel_)
        channel_->close(); // the stream ends here, complete or not (as a pipe's would)
    if (fd_ > 1) {
        ::close(fd_);
        ::unlink(tmp_.c_str());
    }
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
    if (fd_ > 1) {
        if (::close(fd_) != 0) {
            fd_ = -1;
            ::unlink(tmp_.c_str());
            throw OutputError("cannot write " + name_ + ": " + std::strerror(errno), false);
        }
        fd_ = -1;
        if (std::rename(tmp_.c_str(), name_.c_str()) != 0) {
            const int e = errno;
            ::unlink(tmp_.c_str());
            throw OutputError("cannot rename into " + name_ + ": " + std::strerror(e), false);
        }
    }
}

void write_file_atomic(const std::string& name, std::string_view data) {
    Output out(name);
    out.write(data);
    out.commit();
}

} // namespace scanpath::io
