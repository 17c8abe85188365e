// points_reader.hpp: digitizer exports — one point per line, "x y z".
//
// Input:   separators space, tab, ',' or ';'; '#' or '%' comments; blank lines; CRLF.
//          columns: names of the input columns in order (default x,y,z); x, y, z must appear
//          once each; any other name (e.g. "-", "t", "i") is read past and ignored.
//          Columns beyond the named ones are ignored and counted (extra_column_rows).
//          A first data line that is wholly non-numeric is taken as a column-title line
//          (CSV exports) and skipped; counted in title_lines.
//          Lines starting with '>' (segment markers) are ignored and counted.
// Output:  points in file order.
// Errors:  InputError "file:line: ..." for non-numeric fields, too few columns, NaN/Inf,
//          |value| > 1e100 (kMaxCoordinate: squares and sums must stay finite) and
//          0 < |value| < 1e-100 (kMinCoordinate: products must not underflow).
// Memory:  whole input, 24 bytes per point.
#pragma once

#include "scanpath/io/line_reader.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace scanpath::io {

using Vec3 = std::array<double, 3>;

inline constexpr double kMaxCoordinate = 1e100;
// The smallest non-zero magnitude read: below it, products in the geometric predicates
// underflow (a 1e-300 path set made the edge forcing fail its invariants, fuzzing
// 2026-12-20). Zero is fine.
inline constexpr double kMinCoordinate = 1e-100;
// |v| in [kMinCoordinate, kMaxCoordinate] or v == 0.
inline bool in_coordinate_range(double v) {
    const double a = v < 0 ? -v : v;
    return a <= kMaxCoordinate && (a >= kMinCoordinate || a == 0);
}

struct PointsReadOptions {
    std::vector<std::string> columns{"x", "y", "z"};
};

struct PointsReadResult {
    std::vector<Vec3> points;
    std::uint64_t lines = 0;
    std::uint64_t comment_lines = 0;
    std::uint64_t blank_lines = 0;
    std::uint64_t title_lines = 0;
    std::uint64_t segment_lines = 0;
    std::uint64_t extra_column_rows = 0; // rows with more fields than named columns
};

// Throws UsageError when the column list is invalid.
PointsReadResult read_points(LineReader& in, const PointsReadOptions& opt);

// The same result and the same errors as read_points; a regular file of at least min_bytes,
// read from its start, is parsed in two halves side by side (split at a line end; the second
// half's line numbers offset by the first's lines) when the machine has two or more threads.
PointsReadResult read_points_parallel(LineReader& in, const PointsReadOptions& opt,
                                      std::uint64_t min_bytes = 8u << 20);

} // namespace scanpath::io
