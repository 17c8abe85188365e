// types.hpp: the data every stage shares — points with their per-point flags, paths, and the
// stream header (kind, columns, global statistics, history).
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace scanpath {

// Feature kind of a point (bend-detect): +1 upper bend (convex, ridge), -1 lower (concave).
enum class FeatureKind : std::int8_t { None = 0, Upper = 1, Lower = -1 };

// One sample of a scan path. Coordinates in input units.
struct PathPoint {
    double x = 0, y = 0, z = 0;
    bool inf = false;                        // ∞-point: off the object (z ≤ z_plate)
    FeatureKind feature = FeatureKind::None; // sharp-bend kind
    double value = 0;                        // feature valuation fv in [0,1] (0 when no feature)
    bool steiner = false;                    // inserted at a crossing, not measured
};

// key=value attributes of a path's '>' line, in order. A token without '=' is kept with an
// empty value and written back as the bare token.
using Attributes = std::vector<std::pair<std::string, std::string>>;

std::optional<std::string> get_attr(const Attributes& a, std::string_view key);
void set_attr(Attributes& a, std::string_view key, std::string value);

// One scan path: an ordered run of points (≥ 1).
struct Path {
    Attributes attrs;
    std::vector<PathPoint> points;
    // Extra numeric columns (StreamHeader::extra_columns()), row-major,
    // points.size() * extra_columns().size() values; empty when there are none.
    std::vector<double> extra;
    std::uint64_t line = 0; // input line of the '>' (or first point) — for error messages
};

// Statistics and provenance carried in a stream's header.
struct StreamHeader {
    std::string kind; // "paths", "mesh", "points"
    int version = 1;
    bool ours = false; // a scanpath header was present on input
    // Point columns in order. Known names: x y z inf feature value steiner; any other name is an
    // extra numeric column stored in Path::extra. Default x y z.
    std::vector<std::string> columns{"x", "y", "z"};
    std::vector<std::pair<std::string, std::string>> stats; // ordered key=value
    std::vector<std::string> history; // one line per tool: "tool version options"

    static bool is_known_column(std::string_view name);
    std::vector<std::string> extra_columns() const;
    bool has_column(std::string_view name) const;
    void add_column(std::string_view name); // no-op when present

    std::optional<std::string> stat(std::string_view key) const;
    std::optional<double> stat_number(std::string_view key) const;
    void set_stat(std::string_view key, std::string value);
    void set_stat(std::string_view key, double value);
    void erase_stat(std::string_view key);
};

// Whether a scan's noise is measurable: scanpath-split's noise estimate (header stat
// precision) above 1% of the mean point spacing phi. The stages that adapt to the noise
// (path-filter's slope-adaptive window, trim-boundary's foot split and slope limit) decide
// with this one rule.
inline bool noise_measurable(double precision, double phi) {
    return std::isfinite(precision) && phi > 0 && precision > 0.01 * phi;
}

} // namespace scanpath
