// format_number.hpp: the one way scanpath writes and parses numbers.
//
// append_number: shortest text that parses back to the same double (std::to_chars); locale-free;
//                -0 folds to 0; NaN is written "nan" (never produced by our stages).
// put_number:    the same text written at p (at most 32 bytes; returns the end), for writers
//                that format a whole row in a local buffer.
// parse_double:  std::from_chars, locale-free; accepts a leading '+'; the whole token must be a
//                number. Returns false on garbage (the caller reports file:line).
#pragma once

#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>

namespace scanpath::io {

inline void append_number(std::string& out, double v) {
    if (v == 0.0)
        v = 0.0;
    if (std::isnan(v)) {
        out += "nan";
        return;
    }
    char buf[32];
    auto res = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, res.ptr);
}

inline char* put_number(char* p, double v) {
    if (v == 0.0)
        v = 0.0;
    if (std::isnan(v)) {
        *p++ = 'n';
        *p++ = 'a';
        *p++ = 'n';
        return p;
    }
    return std::to_chars(p, p + 32, v).ptr;
}

inline void append_int(std::string& out, long long v) {
    char buf[24];
    auto res = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, res.ptr);
}

inline std::string format_number(double v) {
    std::string s;
    append_number(s, v);
    return s;
}

inline bool parse_double(std::string_view s, double& v) {
    if (!s.empty() && s.front() == '+')
        s.remove_prefix(1);
    if (s.empty())
        return false;
    auto res = std::from_chars(s.data(), s.data() + s.size(), v);
    return res.ec == std::errc() && res.ptr == s.data() + s.size();
}

inline bool parse_int(std::string_view s, long long& v) {
    if (!s.empty() && s.front() == '+')
        s.remove_prefix(1);
    if (s.empty())
        return false;
    auto res = std::from_chars(s.data(), s.data() + s.size(), v);
    return res.ec == std::errc() && res.ptr == s.data() + s.size();
}

} // namespace scanpath::io
