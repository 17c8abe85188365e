// line_reader.hpp: buffered line input from a file or stdin, with line numbers for errors.
//
// next(line) returns the next line without its "\n" or "\r\n"; false at end of input.
// A line longer than max_line bytes is an InputError (no unbounded memory on hostile input).
// A final line without "\n" is returned normally (truncated files are caught by the parsers:
// last_line_ended() tells them).
// warn(): the tool's warning sink (set by cli::Context), for readers that accept old or
// doubtful input with a warning; without a sink warnings are dropped.
// Memory: one 1 MiB buffer plus the longest line.
#pragma once

#include "scanpath/io/format_number.hpp"

#include <atomic>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace scanpath::io {

class PathChannel;

class LineReader {
public:
    // name "-" or "" reads stdin (reported as "<stdin>").
    explicit LineReader(const std::string& name, std::size_t max_line = 1u << 20);
    // An open stream (not closed here), reported as `display`: a test's or a fuzzer's
    // in-memory input (fmemopen).
    LineReader(std::FILE* stream, std::string display, std::size_t max_line = 1u << 20);
    // No text: a PathReader on this reader takes its paths from `channel` (scanpath-paths);
    // next() returns false. Abandons the channel when destroyed (the reader is gone).
    LineReader(PathChannel& channel, std::string display);
    PathChannel* channel() const { return channel_; }
    ~LineReader();
    LineReader(const LineReader&) = delete;
    LineReader& operator=(const LineReader&) = delete;

    bool next(std::string_view& line);
    std::uint64_t line_number() const { return line_no_; }
    // Whether the line last returned by next() ended with "\n" (false: the input ended
    // inside it, as a file cut off mid-line does).
    bool last_line_ended() const { return last_ended_; }
    void set_warning_sink(std::function<void(const std::string&)> sink) { warn_ = std::move(sink); }
    // "file:line: message" to the warning sink (line 0: no line).
    void warn(std::uint64_t line, const std::string& message) const;
    const std::string& name() const { return display_; }
    // Push the current line back: the next call to next() returns it again.
    void unread() {
        unread_ = true;
        --line_no_;
    }
    // Bytes consumed so far (for progress).
    // Safe to call from another thread (a progress display).
    std::uint64_t bytes_read() const { return bytes_.load(std::memory_order_relaxed); }
    // Total size when known (regular file), else 0.
    std::uint64_t size() const { return size_; }

    // Splitting a regular file for parallel parsing. split_point(): the offset just after the
    // first '\n' at or after `at` (size() when there is none); only before the first next().
    // limit(end): this reader stops at byte `end`. The part reader reads [begin, end) of the
    // same file as a reader of its own, its line numbers counted from 1 (add the lines
    // before begin to report them).
    std::uint64_t split_point(std::uint64_t at);
    void limit(std::uint64_t end) { limit_ = end; }
    // (its bytes count in whole's bytes_read() too, for the progress display)
    static LineReader part(LineReader& whole, std::uint64_t begin, std::uint64_t end);
    LineReader(LineReader&& o) noexcept;

private:
    bool fill();
    std::FILE* f_ = nullptr;
    bool own_ = false;
    std::string display_;
    std::vector<char> buf_;
    std::size_t pos_ = 0, end_ = 0;
    bool eof_ = false;
    std::string long_;
    std::string_view last_;
    bool unread_ = false;
    bool last_ended_ = true;
    std::function<void(const std::string&)> warn_;
    std::uint64_t line_no_ = 0;
    std::size_t max_line_;
    std::atomic<std::uint64_t> bytes_{0};
    std::uint64_t size_ = 0;
    std::uint64_t limit_ = UINT64_MAX;           // bytes this reader may read from its start
    std::uint64_t taken_ = 0;                    // bytes read so far
    std::atomic<std::uint64_t>* also_ = nullptr; // a part's: the whole reader's counter
    PathChannel* channel_ = nullptr;
    LineReader() = default;
};

// Split a line into fields on space, tab, comma or semicolon (runs of blanks are one separator;
// each ',' or ';' is one separator, surrounding blanks ignored). Returns the number of fields.
std::size_t split_fields(std::string_view line, std::vector<std::string_view>& fields);

// parse_double (format_number.hpp) with a shortcut for short plain integers, the flags and
// indices that make up many fields: "-?[0-9]{1,15}" converts exactly, so the value (and the
// sign of "-0") is the one from_chars gives.
inline bool parse_number_field(std::string_view s, double& v) {
    const std::size_t neg = !s.empty() && s[0] == '-';
    const std::size_t n = s.size() - neg;
    if (n >= 1 && n <= 15) {
        std::uint64_t x = 0;
        std::size_t k = neg;
        for (; k < s.size(); ++k) {
            const unsigned d = static_cast<unsigned>(static_cast<unsigned char>(s[k])) - '0';
            if (d > 9)
                break;
            x = x * 10 + d;
        }
        if (k == s.size()) {
            v = neg ? -static_cast<double>(x) : static_cast<double>(x);
            return true;
        }
    }
    return parse_double(s, v);
}

// Remove a trailing "#..." or "%..." comment and surrounding blanks.
std::string_view strip_comment(std::string_view line);

// Fast path for the data lines our own writers emit: exactly n fields separated by blanks,
// each a finite number that parse_number_field accepts. Then it stores them in v[0..n) and
// returns true; on any other line (separators, comments, other field counts, bad or infinite
// numbers) it returns false and the caller takes the general path (strip_comment,
// split_fields, parse_number_field), which reports the error.
// Same values: a field that parses as a whole holds none of ", ; # %", so on a line accepted
// here the general path sees the same fields; from_chars stops at the blank after a field as
// it stops at the end of the field alone.
// Cost: one pass over the line, no field list.
inline bool parse_plain_fields(std::string_view line, std::size_t n, double* v) {
    const char* p = line.data();
    const char* const end = p + line.size();
    auto blank = [](char ch) { return ch == ' ' || ch == '\t'; };
    for (std::size_t c = 0; c < n; ++c) {
        while (p != end && blank(*p))
            ++p;
        if (p == end)
            return false;
        // short plain integers (flags, indices) convert exactly, as in parse_number_field
        const char* q = p + (*p == '-');
        std::uint64_t x = 0;
        const char* d = q;
        while (d != end && d - q < 16 && static_cast<unsigned>(*d - '0') <= 9)
            x = x * 10 + static_cast<unsigned>(*d++ - '0');
        if (d != q && d - q <= 15 && (d == end || blank(*d))) {
            v[c] = q != p ? -static_cast<double>(x) : static_cast<double>(x);
            p = d;
            continue;
        }
        const auto res = std::from_chars(p, end, v[c]);
        if (res.ec != std::errc() || (res.ptr != end && !blank(*res.ptr)) || !std::isfinite(v[c]))
            return false;
        p = res.ptr;
    }
    while (p != end && blank(*p))
        ++p;
    return p == end;
}

} // namespace scanpath::io
