#include "scanpath/geom/profile_stats.hpp"

#include <algorithm>
#include <cmath>

namespace scanpath::geom {

double projected_distance(const PathPoint& p, const PathPoint& q) {
    return std::hypot(q.x - p.x, q.y - p.y);
}

void profile_arclength(const std::vector<PathPoint>& pts, std::size_t begin, std::size_t end,
                       std::vector<double>& w) {
    w.resize(end - begin);
    if (begin >= end)
        return;
    w[0] = 0;
    for (std::size_t i = begin + 1; i < end; ++i)
        w[i - begin] = w[i - begin - 1] + projected_distance(pts[i - 1], pts[i]);
}

void ProfileStatsAccumulator::add_path(const std::vector<PathPoint>& pts) {
    for (std::size_t i = 1; i < pts.size(); ++i) {
        const double l = projected_distance(pts[i - 1], pts[i]);
        const double dz = std::fabs(pts[i].z - pts[i - 1].z);
        s_ += l;
        s2_ += l * l;
        sz_ += dz;
        sz2_ += dz * dz;
        ++n_;
    }
}

ProfileStats ProfileStatsAccumulator::result() const {
    ProfileStats r;
    if (n_ == 0)
        return r;
    const double n = static_cast<double>(n_);
    r.phi = s_ / n;
    r.sigma = std::sqrt(std::max(0.0, s2_ / n - r.phi * r.phi));
    r.phi_z = sz_ / n;
    r.sigma_z = std::sqrt(std::max(0.0, sz2_ / n - r.phi_z * r.phi_z));
    return r;
}

std::optional<ProfileStats> profile_stats_from_header(const StreamHeader& h) {
    const auto phi = h.stat_number("phi");
    const auto sigma = h.stat_number("sigma");
    const auto phi_z = h.stat_number("phi_z");
    const auto sigma_z = h.stat_number("sigma_z");
    if (!phi || !sigma || !phi_z || !sigma_z)
        return std::nullopt;
    for (double v : {*phi, *sigma, *phi_z, *sigma_z})
        if (!std::isfinite(v) || v < 0)
            return std::nullopt;
    return ProfileStats{*phi, *sigma, *phi_z, *sigma_z};
}

void set_profile_stats(StreamHeader& h, const ProfileStats& s) {
    h.set_stat("phi", s.phi);
    h.set_stat("sigma", s.sigma);
    h.set_stat("phi_z", s.phi_z);
    h.set_stat("sigma_z", s.sigma_z);
}

} // namespace scanpath::geom
