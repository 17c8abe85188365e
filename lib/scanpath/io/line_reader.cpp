#include "scanpath/io/line_reader.hpp"

#include "scanpath/core/errors.hpp"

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

LineReader::~LineReader() {
    if (own_ && f_)
        std::fclose(f_);
}

bool LineReader::fill() {
    if (eof_)
        return false;
    end_ = std::fread(buf_.data(), 1, buf_.size(), f_);
    pos_ = 0;
    if (end_ == 0) {
        if (std::ferror(f_))
            throw InputError(display_, line_no_ + 1,
                             std::string("read error: ") + std::strerror(errno));
        eof_ = true;
        return false;
    }
    bytes_.fetch_add(end_, std::memory_order_relaxed);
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
    if (nl) {
        const char* e = static_cast<const char*>(nl);
        out = std::string_view(start, static_cast<std::size_t>(e - start));
        pos_ += out.size() + 1;
    } else {
        long_.assign(start, end_ - pos_);
        pos_ = end_;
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
    line = out;
    return true;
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
