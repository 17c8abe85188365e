#include "scanpath/io/points_reader.hpp"

#include "scanpath/core/errors.hpp"
#include "scanpath/io/format_number.hpp"

#include <array>
#include <cmath>

namespace scanpath::io {

namespace {

std::string shorten(std::string_view s) {
    if (s.size() > 40)
        return std::string(s.substr(0, 37)) + "...";
    return std::string(s);
}

} // namespace

PointsReadResult read_points(LineReader& in, const PointsReadOptions& opt) {
    int ix = -1, iy = -1, iz = -1;
    for (std::size_t c = 0; c < opt.columns.size(); ++c) {
        const auto& n = opt.columns[c];
        int* slot = n == "x" ? &ix : n == "y" ? &iy : n == "z" ? &iz : nullptr;
        if (slot) {
            if (*slot >= 0)
                throw UsageError("--columns: '" + n + "' named twice");
            *slot = static_cast<int>(c);
        }
    }
    if (ix < 0 || iy < 0 || iz < 0)
        throw UsageError("--columns must name x, y and z");
    const std::size_t need = opt.columns.size();
    std::string names;
    for (const auto& c : opt.columns)
        names += (names.empty() ? "" : " ") + c;

    PointsReadResult r;
    if (in.size())
        r.points.reserve(in.size() / 24);
    std::vector<std::string_view> f;
    constexpr std::size_t kFastColumns = 16;
    std::array<double, kFastColumns> v{};
    std::string_view line;
    bool seen_data = false;
    while (in.next(line)) {
        ++r.lines;
        std::string_view s = line;
        std::size_t b = 0;
        while (b < s.size() && (s[b] == ' ' || s[b] == '\t'))
            ++b;
        if (b == s.size()) {
            ++r.blank_lines;
            continue;
        }
        if (s[b] == '#' || s[b] == '%') {
            ++r.comment_lines;
            continue;
        }
        if (s[b] == '>') {
            ++r.segment_lines;
            continue;
        }
        // Plain "x y z" lines: one pass (parse_plain_fields); anything else, or a value out of
        // range, takes the general path below, which names the error.
        if (need <= kFastColumns && parse_plain_fields(s, need, v.data())) {
            const Vec3 p{v[static_cast<std::size_t>(ix)], v[static_cast<std::size_t>(iy)],
                         v[static_cast<std::size_t>(iz)]};
            if (std::fabs(p[0]) <= kMaxCoordinate && std::fabs(p[1]) <= kMaxCoordinate &&
                std::fabs(p[2]) <= kMaxCoordinate) {
                seen_data = true;
                r.points.push_back(p);
                continue;
            }
        }
        s = strip_comment(s);
        const std::size_t nf = split_fields(s, f);
        if (nf < need) {
            throw InputError(in.name(), in.line_number(),
                             "expected " + std::to_string(need) + " columns (" + names +
                                 "), found " + std::to_string(nf));
        }
        if (nf > need)
            ++r.extra_column_rows;
        Vec3 p{};
        const int idx[3] = {ix, iy, iz};
        bool ok = true;
        for (int k = 0; k < 3; ++k) {
            const auto tok = f[static_cast<std::size_t>(idx[k])];
            if (!parse_double(tok, p[static_cast<std::size_t>(k)])) {
                ok = false;
                if (!seen_data) {
                    // A wholly non-numeric first data line is a title line.
                    bool any_numeric = false;
                    double dummy = 0;
                    for (const auto& t : f)
                        any_numeric = any_numeric || parse_double(t, dummy);
                    if (!any_numeric) {
                        ++r.title_lines;
                        break;
                    }
                }
                throw InputError(in.name(), in.line_number(),
                                 "column " + std::to_string(idx[k] + 1) + " (" +
                                     opt.columns[static_cast<std::size_t>(idx[k])] +
                                     "): not a number: '" + shorten(tok) + "'");
            }
            if (std::fabs(p[static_cast<std::size_t>(k)]) > kMaxCoordinate)
                throw InputError(in.name(), in.line_number(),
                                 "column " + std::to_string(idx[k] + 1) + " (" +
                                     opt.columns[static_cast<std::size_t>(idx[k])] + "): " +
                                     (std::isfinite(p[static_cast<std::size_t>(k)])
                                          ? "value out of range (|v| > 1e100): '"
                                          : "not a finite number: '") +
                                     shorten(tok) + "'");
            if (!std::isfinite(p[static_cast<std::size_t>(k)]))
                throw InputError(in.name(), in.line_number(),
                                 "column " + std::to_string(idx[k] + 1) + " (" +
                                     opt.columns[static_cast<std::size_t>(idx[k])] +
                                     "): not a finite number: '" + shorten(tok) + "'");
        }
        if (!ok)
            continue;
        seen_data = true;
        r.points.push_back(p);
    }
    return r;
}

} // namespace scanpath::io
