// scan_outline.cpp — SPEC §9: jumps, gaps and path ends as [A]'s ∞-points.
#include "scanpath/geom/scan_outline.hpp"

#include <algorithm>
#include <cmath>

namespace scanpath::geom {

namespace {

using P3 = std::array<double, 3>;

double footprint(const P3& a, const P3& b) { return std::hypot(b[0] - a[0], b[1] - a[1]); }

// The unit footprint direction from pts[from] away from the run, taken from the first step of
// the run (from → from + dir, from + dir → …) that has a footprint; false when the whole run
// [lo, hi] has none.
bool outward(const std::vector<P3>& pts, std::size_t from, int dir, std::size_t lo,
             std::size_t hi, double& dx, double& dy) {
    for (std::size_t j = from;;) {
        const std::size_t k = dir > 0 ? j + 1 : j - 1;
        if ((dir > 0 && k > hi) || (dir < 0 && (j == lo)))
            return false;
        const double l = footprint(pts[j], pts[k]);
        if (l > 0) {
            // away from the run: opposite to the step into it
            dx = (pts[j][0] - pts[k][0]) / l;
            dy = (pts[j][1] - pts[k][1]) / l;
            return true;
        }
        j = k;
    }
}

// The virtual ∞-point at distance d beyond run end `at`, outward (dx, dy), at its height.
VirtualPoint beyond(const std::vector<P3>& pts, std::uint32_t at, bool before, double d,
                    double dx, double dy) {
    const P3& p = pts[at];
    return {at, before, {p[0] + d * dx, p[1] + d * dy, p[2]}};
}

} // namespace

bool is_outline_cut(const P3& a, const P3& b, double spacing, double precision,
                    const OutlineOptions& opt, bool* jump) {
    const double l = footprint(a, b);
    const double dh = std::fabs(b[2] - a[2]);
    const bool j = dh > std::max(opt.jump_sigmas * precision, opt.jump_slope * l);
    if (jump)
        *jump = j;
    return j || l > opt.gap_factor * spacing;
}

OutlineMarks mark_outline(const std::vector<P3>& pts, const std::vector<std::uint32_t>& path_start,
                          std::vector<std::uint8_t>& inf, double spacing, double precision,
                          const OutlineOptions& opt) {
    OutlineMarks m;
    const std::size_t n = pts.size();
    for (std::size_t p = 0; p < path_start.size(); ++p) {
        const std::size_t b = path_start[p];
        const std::size_t e = p + 1 < path_start.size() ? path_start[p + 1] : n; // exclusive
        std::size_t rb = b;
        double cut_before = 0; // footprint of the cut before the run (0: a path start)
        for (std::size_t i = b; i < e; ++i) {
            bool jump = false;
            const bool cut = i + 1 < e && is_outline_cut(pts[i], pts[i + 1], spacing, precision,
                                                         opt, &jump);
            if (i + 1 < e && !cut)
                continue;
            const double cut_after = cut ? footprint(pts[i], pts[i + 1]) : 0;
            if (cut) {
                m.jumps += jump;
                m.gaps += !jump;
            }
            const std::size_t re = i; // the run [rb, re]
            if (re == rb) {
                m.isolated += inf[rb] == 0;
                inf[rb] = 1;
            } else {
                double dx = 0, dy = 0;
                const double d0 = cut_before > 0 ? std::min(spacing, cut_before / 3) : spacing;
                if (!inf[rb] && outward(pts, rb, +1, rb, re, dx, dy))
                    m.points.push_back(beyond(pts, static_cast<std::uint32_t>(rb), true, d0, dx, dy));
                const double d1 = cut_after > 0 ? std::min(spacing, cut_after / 3) : spacing;
                if (!inf[re] && outward(pts, re, -1, rb, re, dx, dy))
                    m.points.push_back(beyond(pts, static_cast<std::uint32_t>(re), false, d1, dx, dy));
            }
            m.ends += (rb == b) + (re + 1 == e);
            rb = i + 1;
            cut_before = cut_after;
        }
    }
    return m;
}

} // namespace scanpath::geom
