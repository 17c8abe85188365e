// profile_stats.hpp: the profile of a scan path and the global step statistics (SPEC notation).
//
// The profile of a path is the polyline (w_i, z_i), w_i the accumulated projected (x-y) arc
// length from the path's first point. The statistics φ, σ (mean and standard deviation of the
// projected step |p_i p_{i+1}|) and φ_z, σ_z (of |z_{i+1} − z_i|) are computed once by
// scanpath-split on the raw data and carried in the stream header; path-filter and bend-detect
// read them from there (profile_stats_from_header) and compute them only for a stream that has
// none (a plain GMT file), with ProfileStatsAccumulator over the consecutive pairs *within*
// paths (a jump between two paths is no sample step).
#pragma once

#include "scanpath/core/types.hpp"

#include <cstdint>
#include <optional>
#include <vector>

namespace scanpath::geom {

struct ProfileStats {
    double phi = 0;     // mean projected step, input units
    double sigma = 0;   // its standard deviation
    double phi_z = 0;   // mean |Δz| of consecutive points
    double sigma_z = 0; // its standard deviation
};

// profile_arclength: w_i for the points [begin, end) of `pts`, w_begin = 0.
// Output:  w resized to end − begin; non-decreasing.
// Cost:    O(end − begin)
void profile_arclength(const std::vector<PathPoint>& pts, std::size_t begin, std::size_t end,
                       std::vector<double>& w);

// Projected distance |p q|.
double projected_distance(const PathPoint& p, const PathPoint& q);

// Streaming accumulator of the step statistics (Kahan-free plain sums in input order, so the
// result depends only on the input order).
class ProfileStatsAccumulator {
public:
    void add_path(const std::vector<PathPoint>& pts);
    std::uint64_t pairs() const { return n_; }
    // Population mean and standard deviation; all zero when no pair was seen.
    ProfileStats result() const;

private:
    std::uint64_t n_ = 0;
    double s_ = 0, s2_ = 0, sz_ = 0, sz2_ = 0;
};

// The four statistics from a header's `# stats:` (keys phi sigma phi_z sigma_z); nullopt when
// any is missing or not a finite number ≥ 0.
std::optional<ProfileStats> profile_stats_from_header(const StreamHeader& h);
// Writes phi sigma phi_z sigma_z into the header's stats (replacing existing values).
void set_profile_stats(StreamHeader& h, const ProfileStats& s);

} // namespace scanpath::geom
