#include "scanpath/geom/filter_gravitation.hpp"

#include "scanpath/geom/profile_stats.hpp"

#include <algorithm>
#include <cmath>

namespace scanpath::geom {

double phi_dist(double d, double d_a, double d_b) {
    if (d <= d_a)
        return 1.0;
    if (d >= d_b)
        return 0.0;
    return (d_b - d) / (d_b - d_a);
}

void filter_gravitation_xy(const std::vector<PathPoint>& in, std::size_t begin, std::size_t end,
                           const GravitationParams& prm, std::vector<PathPoint>& out) {
    if (end - begin < 3)
        return;
    for (std::size_t i = begin + 1; i + 1 < end; ++i) {
        const PathPoint& a = in[i - 1];
        const PathPoint& p = in[i];
        const PathPoint& b = in[i + 1];
        const double mx = 0.5 * (a.x + b.x), my = 0.5 * (a.y + b.y);
        double theta = 1.0, nu = 0.0;
        if (!prm.plain) {
            const double l1 = projected_distance(a, p), l2 = projected_distance(p, b);
            theta = phi_dist(std::min(l1, l2), prm.d_a, prm.d_b);
            const double s = l1 + l2;
            nu = s > 0 ? std::min(1.0, prm.phi / s) : 1.0;
        }
        const double gx = mx + nu * (p.x - mx), gy = my + nu * (p.y - my);
        double dx = theta * (gx - p.x), dy = theta * (gy - p.y);
        const double d = std::hypot(dx, dy);
        if (prm.max_shift > 0 && d > prm.max_shift) {
            dx *= prm.max_shift / d;
            dy *= prm.max_shift / d;
            out[i].x = p.x + dx;
            out[i].y = p.y + dy;
            continue;
        }
        out[i].x = theta * gx + (1.0 - theta) * p.x;
        out[i].y = theta * gy + (1.0 - theta) * p.y;
    }
}

} // namespace scanpath::geom
