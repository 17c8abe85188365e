#include "scanpath/io/points_reader.hpp"

#include "scanpath/core/errors.hpp"
#include "scanpath/core/parallel.hpp"
#include "scanpath/io/format_number.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <thread>

namespace scanpath::io {

namespace {

std::string shorten(std::string_view s) {
    if (s.size() > 40)
        return std::string(s.substr(0, 37)) + "...";
    return std::string(s);
}

} // namespace

namespace {

struct Columns {
    int ix = -1, iy = -1, iz = -1;
    std::size_t need = 0;
    std::string names;
};

Columns columns_of(const PointsReadOptions& opt) {
    Columns c;
    for (std::size_t k = 0; k < opt.columns.size(); ++k) {
        const auto& n = opt.columns[k];
        int* slot = n == "x" ? &c.ix : n == "y" ? &c.iy : n == "z" ? &c.iz : nullptr;
        if (slot) {
            if (*slot >= 0)
                throw UsageError("--columns: '" + n + "' named twice");
            *slot = static_cast<int>(k);
        }
    }
    if (c.ix < 0 || c.iy < 0 || c.iz < 0)
        throw UsageError("--columns must name x, y and z");
    c.need = opt.columns.size();
    for (const auto& n : opt.columns)
        c.names += (c.names.empty() ? "" : " ") + n;
    return c;
}

// The lines of `in` into r (appending). seen_data: whether a data line came before (a title
// line can only be the first data line); updated.
void read_into(LineReader& in, const PointsReadOptions& opt, const Columns& C, bool& seen_data,
               PointsReadResult& r) {
    const int ix = C.ix, iy = C.iy, iz = C.iz;
    const std::size_t need = C.need;
    const std::string& names = C.names;
    std::vector<std::string_view> f;
    constexpr std::size_t kFastColumns = 16;
    std::array<double, kFastColumns> v{};
    std::string_view line;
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
            if (in_coordinate_range(p[0]) && in_coordinate_range(p[1]) &&
                in_coordinate_range(p[2])) {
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
            if (std::isfinite(p[static_cast<std::size_t>(k)]) &&
                !in_coordinate_range(p[static_cast<std::size_t>(k)]))
                throw InputError(in.name(), in.line_number(),
                                 "column " + std::to_string(idx[k] + 1) + " (" +
                                     opt.columns[static_cast<std::size_t>(idx[k])] +
                                     "): value out of range (|v| > 1e100 or < 1e-100): '" +
                                     shorten(tok) + "'");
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
}

void add_counts(PointsReadResult& r, const PointsReadResult& o) {
    r.lines += o.lines;
    r.comment_lines += o.comment_lines;
    r.blank_lines += o.blank_lines;
    r.title_lines += o.title_lines;
    r.segment_lines += o.segment_lines;
    r.extra_column_rows += o.extra_column_rows;
}

} // namespace

PointsReadResult read_points(LineReader& in, const PointsReadOptions& opt) {
    const Columns C = columns_of(opt);
    PointsReadResult r;
    if (in.size())
        r.points.reserve(in.size() / 24);
    bool seen_data = false;
    read_into(in, opt, C, seen_data, r);
    return r;
}

PointsReadResult read_points_parallel(LineReader& in, const PointsReadOptions& opt,
                                      std::uint64_t min_bytes) {
    const std::uint64_t size = in.size();
    if (size < std::max<std::uint64_t>(min_bytes, 2) || in.line_number() != 0 ||
        std::thread::hardware_concurrency() < 2)
        return read_points(in, opt);
    const std::uint64_t mid = in.split_point(size / 2);
    if (mid >= size)
        return read_points(in, opt);
    const Columns C = columns_of(opt);
    LineReader tail = LineReader::part(in, mid, size);
    in.limit(mid);
    PointsReadResult r, t;
    r.points.reserve(size / 24);
    t.points.reserve((size - mid) / 24);
    bool seen_head = false, seen_tail = true; // the tail's first data line is no title line
    std::exception_ptr tail_error;            // …unless the head holds no data (redone below)
    run_side_by_side([&] { read_into(in, opt, C, seen_head, r); },
                     [&] {
                         try {
                             read_into(tail, opt, C, seen_tail, t);
                         } catch (const InputError&) {
                             tail_error = std::current_exception();
                         }
                     });
    // the head's errors came first (run_side_by_side rethrows them); then the tail's
    const std::uint64_t head_lines = in.line_number();
    if (!seen_head) { // no data line in the head: the tail again, as the sequential read would
        LineReader again = LineReader::part(in, mid, size);
        t = PointsReadResult{};
        tail_error = nullptr;
        try {
            read_into(again, opt, C, seen_head, t);
        } catch (const InputError&) {
            tail_error = std::current_exception();
        }
    }
    if (tail_error) {
        try {
            std::rethrow_exception(tail_error);
        } catch (const InputError& e) {
            throw InputError(e.file(), e.line() ? e.line() + head_lines : 0, e.what());
        }
    }
    add_counts(r, t);
    r.points.insert(r.points.end(), t.points.begin(), t.points.end());
    return r;
}

} // namespace scanpath::io
