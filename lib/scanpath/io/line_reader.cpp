#include "scanpath/io/line_reader.hpp"

#include "scanpath/core/errors.hpp"
#include "scanpath/io/path_channel.hpp"

#include <cerrno>
#include <cstring>
#include <sys/stat.h>

namespace scanpath::io {

LineReader::LineReader(const std::string& name, std::size_t max_line)
    : buf_(1u << 20), max_line_(max_line) {
    if (name.empty() || name == "-") {
        f_ = stdin;
        display_ = "<stdin>";
    } else {
        display_ = name;
        f_ = std::fopen(name.c_str(), "rb");
        if (!f_)
            throw InputError(name, 0, std::string("cannot open: ") + std::strerror(errno));
        own_ = true;
        struct stat st {};
        if (::stat(name.c_str(), &st) == 0) {
            if (S_ISDIR(st.st_mode)) {
                std::fclose(f_);
                f_ = nullptr;
                throw InputError(name, 0, "is a directory");
            }
            if (S_ISREG(st.st_mode))
                size_ = static_cast<std::uint64_t>(st.st_size);
        }
    }
}

LineReader::LineReader(std::FILE* stream, std::string display, std::size_t max_line)
    : f_(stream), display_(std::move(display)), buf_(1u << 20), max_line_(max_line) {}

LineReader::LineReader(LineReader&& o) noexcept
    : f_(o.f_), own_(o.own_), display_(std::move(o.display_)), buf_(std::move(o.buf_)),
      pos_(o.pos_), end_(o.end_), eof_(o.eof_), long_(std::move(o.long_)), last_(o.last_),
      unread_(o.unread_), last_ended_(o.last_ended_), warn_(std::move(o.warn_)),
      line_no_(o.line_no_), max_line_(o.max_line_), bytes_(o.bytes_.load()), size_(o.size_),
      limit_(o.limit_), taken_(o.taken_), also_(o.also_), channel_(o.channel_) {
    o.f_ = nullptr;
    o.own_ = false;
    o.channel_ = nullptr;
}

std::uint64_t LineReader::split_point(std::uint64_t at) {
    SCANPATH_ASSERT(own_ && size_ > 0 && line_no_ == 0 && taken_ == 0,
                    "split_point: a regular file before the first line");
    if (at >= size_)
        return size_;
    std::FILE* g = std::fopen(display_.c_str(), "rb");
    if (!g)
        return size_;
    std::uint64_t off = at;
    char chunk[4096];
    std::uint64_t result = size_;
    if (std::fseek(g, static_cast<long>(at), SEEK_SET) == 0) {
        for (;;) {
            const std::size_t got = std::fread(chunk, 1, sizeof chunk, g);
            if (got == 0)
                break;
            if (const void* nl = std::memchr(chunk, '\n', got)) {
                result = off + static_cast<std::uint64_t>(static_cast<const char*>(nl) - chunk) + 1;
                break;
            }
            off += got;
        }
    }
    std::fclose(g);
    return result;
}

LineReader LineReader::part(LineReader& whole, std::uint64_t begin, std::uint64_t end) {
    LineReader r;
    r.display_ = whole.display_;
    r.max_line_ = whole.max_line_;
    r.buf_.resize(whole.buf_.size());
    r.f_ = std::fopen(whole.display_.c_str(), "rb");
    if (!r.f_)
        throw InputError(whole.display_, 0, std::string("cannot open: ") + std::strerror(errno));
    r.own_ = true;
    r.size_ = whole.size_;
    if (std::fseek(r.f_, static_cast<long>(begin), SEEK_SET) != 0)
        throw InputError(whole.display_, 0, std::string("cannot seek: ") + std::strerror(errno));
    r.limit_ = end - begin;
    r.also_ = &whole.bytes_;
    return r;
}

LineReader::LineReader(PathChannel& channel, std::string display)
    : display_(std::move(display)), eof_(true), max_line_(0), channel_(&channel) {}

LineReader::~LineReader() {
    if (channel_)
        channel_->abandon();
    if (own_ && f_)
        std::fclose(f_);
}

bool LineReader::fill() {
    if (eof_ || channel_)
        return false;
    const std::uint64_t room = limit_ - taken_;
    end_ = room ? std::fread(buf_.data(), 1, room < buf_.size() ? room : buf_.size(), f_) : 0;
    taken_ += end_;
    pos_ = 0;
    if (end_ == 0) {
        if (std::ferror(f_))
            throw InputError(display_, line_no_ + 1,
                             std::string("read error: ") + std::strerror(errno));
        eof_ = true;
        return false;
    }
    bytes_.fetch_add(end_, std::memory_order_relaxed);
    if (also_)
        also_->fetch_add(end_, std::memory_order_relaxed);
    return true;
}

bool LineReader::next(std::string_view& line) {
    if (unread_) {
        unread_ = false;
        line = last_;
        ++line_no_;
        return true;
    }
    if (pos_ >= end_ && !fill())
        return false;
    ++line_no_;
    // Fast path: the whole line is in the buffer.
    const char* start = buf_.data() + pos_;
    const void* nl = std::memchr(start, '\n', end_ - pos_);
    std::string_view out;
    bool ended = true;
    if (nl) {
        const char* e = static_cast<const char*>(nl);
        out = std::string_view(start, static_cast<std::size_t>(e - start));
        pos_ += out.size() + 1;
    } else {
        long_.assign(start, end_ - pos_);
        pos_ = end_;
        ended = false;
        for (;;) {
            if (long_.size() > max_line_)
                throw InputError(display_, line_no_,
                                 "line longer than " + std::to_string(max_line_) + " bytes");
            if (!fill())
                break;
            const char* s = buf_.data();
            const void* n2 = std::memchr(s, '\n', end_);
            if (n2) {
                const std::size_t len = static_cast<std::size_t>(static_cast<const char*>(n2) - s);
                long_.append(s, len);
                pos_ = len + 1;
                ended = true;
                break;
            }
            long_.append(s, end_);
            pos_ = end_;
        }
        if (long_.size() > max_line_)
            throw InputError(display_, line_no_,
                             "line longer than " + std::to_string(max_line_) + " bytes");
        out = long_;
    }
    if (out.size() > max_line_)
        throw InputError(display_, line_no_,
                         "line longer than " + std::to_string(max_line_) + " bytes");
    if (!out.empty() && out.back() == '\r')
        out.remove_suffix(1);
    last_ = out;
    last_ended_ = ended;
    line = out;
    return true;
}

void LineReader::warn(std::uint64_t line, const std::string& message) const {
    if (warn_)
        warn_(line ? display_ + ":" + std::to_string(line) + ": " + message
                   : display_ + ": " + message);
}

namespace {

// Character classes for the field splitter: 1 blank (space, tab), 2 separator (',' ';'),
// 4 comment start ('#' '%'); 0 anything else.
struct CharClass {
    unsigned char c[256] = {};
    constexpr CharClass() {
        c[static_cast<unsigned char>(' ')] = 1;
        c[static_cast<unsigned char>('\t')] = 1;
        c[static_cast<unsigned char>(',')] = 2;
        c[static_cast<unsigned char>(';')] = 2;
        c[static_cast<unsigned char>('#')] = 4;
        c[static_cast<unsigned char>('%')] = 4;
    }
};
constexpr CharClass kClass;
inline unsigned cls(char ch) {
    return kClass.c[static_cast<unsigned char>(ch)];
}

} // namespace

std::size_t split_fields(std::string_view line, std::vector<std::string_view>& fields) {
    fields.clear();
    const std::size_t n = line.size();
    const char* p = line.data();
    std::size_t i = 0;
    while (i < n && cls(p[i]) == 1)
        ++i;
    if (i == n)
        return 0;
    for (;;) {
        std::size_t j = i;
        while (j < n && (cls(p[j]) & 3) == 0)
            ++j;
        fields.push_back(line.substr(i, j - i));
        while (j < n && cls(p[j]) == 1)
            ++j;
        if (j < n && cls(p[j]) == 2) {
            ++j;
            while (j < n && cls(p[j]) == 1)
                ++j;
            if (j == n) { // trailing separator: an empty last field
                fields.push_back(std::string_view());
                break;
            }
        } else if (j == n) {
            break;
        }
        i = j;
    }
    return fields.size();
}

std::string_view strip_comment(std::string_view line) {
    const char* p = line.data();
    for (std::size_t i = 0; i < line.size(); ++i)
        if (cls(p[i]) == 4) {
            line = line.substr(0, i);
            break;
        }
    while (!line.empty() && cls(line.back()) == 1)
        line.remove_suffix(1);
    std::size_t s = 0;
    while (s < line.size() && cls(line[s]) == 1)
        ++s;
    return line.substr(s);
}

} // namespace scanpath::io
