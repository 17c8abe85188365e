// scan_outline.cpp — SPEC §9: jumps, gaps and path ends as [A]'s ∞-points.
#include "scanpath/geom/scan_outline.hpp"

#include <algorithm>
#include <cmath>

namespace scanpath::geom {

namespace {

using P3 = std::array<double, 3>;

double footprint(const P3& a, const P3& b) {
    return std::hypot(b[0] - a[0], b[1] - a[1]);
}

// The unit footprint direction from pts[from] away from the run, taken from the first step of
// the run (from → from + dir, from + dir → …) that has a footprint; false when the whole run
// [lo, hi] has none.
bool outward(const std::vector<P3>& pts, std::size_t from, int dir, std::size_t lo, std::size_t hi,
             double& dx, double& dy) {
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
VirtualPoint beyond(const std::vector<P3>& pts, std::uint32_t at, bool before, double d, double dx,
                    double dy) {
    const P3& p = pts[at];
    return {at, before, {p[0] + d * dx, p[1] + d * dy, p[2]}};
}

// A footprint grid of the points (cell = the spacing; cells sorted by key) to ask whether a
// virtual point's place is already covered by a return of another path.
class FootprintGrid {
public:
    FootprintGrid(const std::vector<P3>& pts, double cell) : pts_(pts), cell_(cell) {
        if (pts.empty() || !(cell > 0))
            return;
        lo_ = {pts[0][0], pts[0][1]};
        for (const auto& p : pts) {
            lo_[0] = std::min(lo_[0], p[0]);
            lo_[1] = std::min(lo_[1], p[1]);
        }
        items_.reserve(pts.size());
        for (std::size_t i = 0; i < pts.size(); ++i)
            items_.emplace_back(key(cx(pts[i][0]), cy(pts[i][1])), static_cast<std::uint32_t>(i));
        std::sort(items_.begin(), items_.end());
    }
    // Whether a point lies within footprint radius r (≤ cell) of p with a height within dh.
    bool covered(const P3& p, double r, double dh) const {
        if (items_.empty())
            return false;
        const std::int64_t x = cx(p[0]), y = cy(p[1]);
        for (std::int64_t dx = -1; dx <= 1; ++dx)
            for (std::int64_t dy = -1; dy <= 1; ++dy) {
                const std::uint64_t k = key(x + dx, y + dy);
                auto it = std::lower_bound(items_.begin(), items_.end(),
                                           std::make_pair(k, std::uint32_t{0}));
                for (; it != items_.end() && it->first == k; ++it) {
                    const P3& q = pts_[it->second];
                    if (footprint(p, q) <= r && std::fabs(q[2] - p[2]) <= dh)
                        return true;
                }
            }
        return false;
    }

private:
    static std::uint64_t key(std::int64_t x, std::int64_t y) {
        return static_cast<std::uint64_t>(x & 0xffffffff) << 32 |
               static_cast<std::uint64_t>(y & 0xffffffff);
    }
    std::int64_t cx(double v) const {
        return static_cast<std::int64_t>(std::floor((v - lo_[0]) / cell_));
    }
    std::int64_t cy(double v) const {
        return static_cast<std::int64_t>(std::floor((v - lo_[1]) / cell_));
    }
    const std::vector<P3>& pts_;
    double cell_;
    std::array<double, 2> lo_{0, 0};
    std::vector<std::pair<std::uint64_t, std::uint32_t>> items_;
};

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

namespace {

// The height change the far side of step i → i+1 of the path [b, e) shows on its own: the
// median |Δh| of the three steps after it for a step down (away from the scanner), of the
// three before it for a step up (0 when the side has no steps). An occlusion hides the far
// side behind the near one: past the jump the far surface goes on at its own, lower rise; a
// surface seen at grazing angles rises as steeply on its far side as in the step.
double far_side_rise(const std::vector<P3>& pts, std::size_t b, std::size_t e, std::size_t i) {
    auto median3 = [&](std::size_t from, std::size_t to) { // steps [from, to)
        double v[3];
        std::size_t k = 0;
        for (std::size_t j = from; j < to && k < 3; ++j)
            v[k++] = std::fabs(pts[j + 1][2] - pts[j][2]);
        std::sort(v, v + k);
        return k ? v[k / 2] : 0.0;
    };
    const bool down = pts[i + 1][2] < pts[i][2];
    return down ? median3(i + 1, std::min(e - 1, i + 4)) : median3(i >= b + 3 ? i - 3 : b, i);
}

// The runs of one path [b, e) between outline cuts, as [first, last] index pairs. A jump is
// also far above its far side's own rise (jump_local × far_side_rise).
std::vector<std::array<std::size_t, 2>> runs_of(const std::vector<P3>& pts, std::size_t b,
                                                std::size_t e, double spacing, double precision,
                                                const OutlineOptions& opt, OutlineMarks& m) {
    std::vector<std::array<std::size_t, 2>> runs;
    std::size_t rb = b;
    for (std::size_t i = b; i + 1 < e; ++i) {
        bool jump = false;
        if (!is_outline_cut(pts[i], pts[i + 1], spacing, precision, opt, &jump))
            continue;
        if (jump && footprint(pts[i], pts[i + 1]) <= opt.gap_factor * spacing &&
            std::fabs(pts[i + 1][2] - pts[i][2]) <= opt.jump_local * far_side_rise(pts, b, e, i))
            continue;
        m.jumps += jump;
        m.gaps += !jump;
        runs.push_back({rb, i});
        rb = i + 1;
    }
    if (e > b)
        runs.push_back({rb, e - 1});
    return runs;
}

} // namespace

OutlineMarks mark_outline(const std::vector<P3>& pts, const std::vector<std::uint32_t>& path_start,
                          std::vector<std::uint8_t>& inf, double spacing, double precision,
                          const OutlineOptions& opt) {
    OutlineMarks m;
    const std::size_t n = pts.size();
    const FootprintGrid grid(pts, spacing);
    // A virtual point d beyond a run end is evidence of the outside only where no return of
    // another path covers its place (within d/2, at a height no jump away): paths broken by
    // interleaved returns (LiDAR) or by the crossing check end inside the surface.
    auto place = [&](std::size_t at, bool before, double d, std::size_t rb, std::size_t re) {
        double dx = 0, dy = 0;
        if (inf[at] || !outward(pts, at, before ? +1 : -1, rb, re, dx, dy))
            return;
        const VirtualPoint v = beyond(pts, static_cast<std::uint32_t>(at), before, d, dx, dy);
        const double dh = std::max(opt.jump_sigmas * precision, opt.jump_slope * 0.5 * d);
        if (grid.covered(v.p, 0.5 * d, dh))
            ++m.covered;
        else
            m.points.push_back(v);
    };
    for (std::size_t p = 0; p < path_start.size(); ++p) {
        const std::size_t b = path_start[p];
        const std::size_t e = p + 1 < path_start.size() ? path_start[p + 1] : n; // exclusive
        const auto runs = runs_of(pts, b, e, spacing, precision, opt, m);
        m.ends += 2;
        // Single points between cuts are isolated (mixed pixels, returns off the surface):
        // ∞-points, left out of the triangulation. The runs on both sides of them are joined
        // again when the step between them is no cut (the surface goes on behind an outlier).
        std::vector<std::array<std::size_t, 2>> kept;
        for (const auto& r : runs) {
            if (r[0] == r[1]) {
                m.isolated += inf[r[0]] == 0;
                inf[r[0]] = 1;
                continue;
            }
            if (!kept.empty() &&
                !is_outline_cut(pts[kept.back()[1]], pts[r[0]], spacing, precision, opt)) {
                kept.back()[1] = r[1];
                continue;
            }
            kept.push_back(r);
        }
        for (std::size_t k = 0; k < kept.size(); ++k) {
            const auto [rb, re] = kept[k];
            if (rb == re)
                continue; // a one-point path: nothing to extrapolate from
            const double cut_before = k ? footprint(pts[kept[k - 1][1]], pts[rb]) : 0;
            const double cut_after =
                k + 1 < kept.size() ? footprint(pts[re], pts[kept[k + 1][0]]) : 0;
            place(rb, true, cut_before > 0 ? std::min(spacing, cut_before / 3) : spacing, rb, re);
            place(re, false, cut_after > 0 ? std::min(spacing, cut_after / 3) : spacing, rb, re);
        }
    }
    return m;
}

} // namespace scanpath::geom
