#include "scanpath/geom/filter_lp_median.hpp"

#include "scanpath/geom/profile_stats.hpp"

#include <algorithm>
#include <cmath>

namespace scanpath::geom {

double phi_dz(double r, double lo, double hi) {
    if (r <= lo)
        return 1.0;
    if (r >= hi)
        return 0.0;
    return 1.0 - (r - lo) / (hi - lo);
}

double weighted_median(std::vector<std::pair<double, double>>& v) {
    std::sort(v.begin(), v.end());
    double total = 0;
    for (const auto& e : v)
        total += e.second;
    const double half = 0.5 * total;
    const double tol = 1e-12 * total;
    double cum = 0;
    for (std::size_t k = 0; k < v.size(); ++k) {
        cum += v[k].second;
        if (cum >= half - tol) {
            if (std::fabs(cum - half) <= tol) {
                // the half falls between sample k and the next one with weight > 0
                for (std::size_t m = k + 1; m < v.size(); ++m)
                    if (v[m].second > 0)
                        return 0.5 * (v[k].first + v[m].first);
            }
            return v[k].first;
        }
    }
    return v.empty() ? 0.0 : v.back().first;
}

void filter_lp_median_z(const std::vector<PathPoint>& in, std::size_t begin, std::size_t end,
                        const LpMedianParams& prm, std::vector<PathPoint>& out,
                        LpMedianScratch& s) {
    if (end - begin < 3 || !(prm.half_window > 0))
        return;
    profile_arclength(in, begin, end, s.w);
    const std::vector<double>& w = s.w;
    const std::size_t n = end - begin;
    const double w_end = w[n - 1];
    // rectangle of local sample k: [lo(k), hi(k)]
    auto lo = [&](std::size_t k) { return k == 0 ? w[0] : 0.5 * (w[k - 1] + w[k]); };
    auto hi = [&](std::size_t k) { return k + 1 == n ? w_end : 0.5 * (w[k] + w[k + 1]); };
    const double a = prm.zeta_low * prm.phi_z, b = prm.zeta_high * prm.phi_z;
    for (std::size_t k = 1; k + 1 < n; ++k) {
        double hw = prm.half_window;
        if (prm.min_fraction < 1 && prm.xy_over_z > 0) {
            const double dw = w[k + 1] - w[k - 1];
            const double sl = dw > 0 ? (in[begin + k + 1].z - in[begin + k - 1].z) / dw : 0;
            const double f =
                prm.min_fraction * std::sqrt(1 + sl * sl * prm.xy_over_z * prm.xy_over_z);
            hw *= std::clamp(f, prm.min_fraction, 1.0);
        }
        const double h = std::min({hw, w[k] - w[0], w_end - w[k]});
        if (!(h > 0))
            continue;
        const double L = w[k] - h, R = w[k] + h;
        s.win.clear();
        double sw = 0, swz = 0;
        auto take = [&](std::size_t j) {
            const double ov = std::min(hi(j), R) - std::max(lo(j), L);
            if (ov > 0) {
                const double z = in[begin + j].z;
                s.win.emplace_back(z, ov);
                sw += ov;
                swz += ov * z;
            }
        };
        // samples before k (inclusive) whose rectangle reaches into the window
        for (std::size_t j = k + 1; j-- > 0;) {
            if (hi(j) <= L)
                break;
            take(j);
        }
        for (std::size_t j = k + 1; j < n; ++j) {
            if (lo(j) >= R)
                break;
            take(j);
        }
        if (!(sw > 0))
            continue;
        const double lp = swz / sw;
        double z = lp;
        if (!prm.plain) {
            const double med = weighted_median(s.win);
            const double zeta = phi_dz(std::fabs(lp - med), a, b);
            z = zeta * lp + (1.0 - zeta) * med;
        }
        if (prm.max_shift > 0) {
            const double z0 = in[begin + k].z;
            z = std::clamp(z, z0 - prm.max_shift, z0 + prm.max_shift);
        }
        out[begin + k].z = z;
    }
}

} // namespace scanpath::geom
