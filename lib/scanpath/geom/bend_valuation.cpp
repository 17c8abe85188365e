#include "scanpath/geom/bend_valuation.hpp"

#include "scanpath/core/exp_table.hpp"
#include "scanpath/geom/profile_stats.hpp"

#include <algorithm>
#include <cmath>

namespace scanpath::geom {

namespace {

constexpr double kRadToDeg = 57.29577951308232;

struct V2 {
    double w = 0, z = 0;
};

double cross(const V2& a, const V2& b) {
    return a.w * b.z - a.z * b.w;
}
double dot(const V2& a, const V2& b) {
    return a.w * b.w + a.z * b.z;
}
bool is_zero(const V2& a) {
    return a.w == 0 && a.z == 0;
}

// Signed angle from a to b in degrees; 0 when either is the zero vector.
double signed_angle_deg(const V2& a, const V2& b) {
    if (is_zero(a) || is_zero(b))
        return 0;
    return std::atan2(cross(a, b), dot(a, b)) * kRadToDeg;
}

// Total-least-squares line through profile points idx[0..n), in order along the path.
// Returns false when it is degenerate (fewer than 2 distinct points).
struct Line {
    V2 dir;        // unit, oriented forward along the path
    double dw = 0; // extent along w of the points' projections onto the line (≥ 0)
    double dz = 0; // extent along z (signed, forward)
};

bool fit_line(const std::vector<double>& w, const std::vector<PathPoint>& pts, std::size_t first,
              std::size_t last, std::size_t centre, Line& line) {
    const std::size_t n = last - first + 1;
    if (n < 2)
        return false;
    // local coordinates relative to the centre point for precision
    const double w0 = w[centre], z0 = pts[centre].z;
    double mw = 0, mz = 0;
    for (std::size_t j = first; j <= last; ++j) {
        mw += w[j] - w0;
        mz += pts[j].z - z0;
    }
    mw /= static_cast<double>(n);
    mz /= static_cast<double>(n);
    double sww = 0, swz = 0, szz = 0;
    for (std::size_t j = first; j <= last; ++j) {
        const double a = w[j] - w0 - mw, b = pts[j].z - z0 - mz;
        sww += a * a;
        swz += a * b;
        szz += b * b;
    }
    if (sww + szz <= 0)
        return false;
    const double th = 0.5 * std::atan2(2 * swz, sww - szz);
    V2 d{std::cos(th), std::sin(th)};
    const V2 chord{w[last] - w[first], pts[last].z - pts[first].z};
    if (dot(d, chord) < 0)
        d = V2{-d.w, -d.z};
    double tmin = 0, tmax = 0;
    bool init = false;
    for (std::size_t j = first; j <= last; ++j) {
        const double t = (w[j] - w0 - mw) * d.w + (pts[j].z - z0 - mz) * d.z;
        if (!init || t < tmin)
            tmin = t;
        if (!init || t > tmax)
            tmax = t;
        init = true;
    }
    line.dir = d;
    line.dw = (tmax - tmin) * d.w;
    line.dz = (tmax - tmin) * d.z;
    return true;
}

double slope(const Line& l) {
    const double tiny = 1e-12 * (std::fabs(l.dw) + std::fabs(l.dz));
    const double dw = std::max(l.dw, tiny);
    if (!(dw > 0))
        return 0;
    return l.dz / dw;
}

} // namespace

double f_bigangle(double alpha_deg, double low, double high) {
    const double a = std::fabs(alpha_deg);
    if (a <= low)
        return 0;
    if (a >= high)
        return 1;
    return (a - low) / (high - low);
}

double f_bigcurv(double c, double low, double high) {
    const double a = std::fabs(c);
    if (a <= low)
        return 0;
    if (a >= high)
        return 1;
    return (a - low) / (high - low);
}

namespace {

// One profile: the points, their arc length w (o.w) and the projected step lengths.
struct Profile {
    const std::vector<PathPoint>& pts;
    const std::vector<double>& w;
    std::vector<double> step; // step[j] = |p_j p_j+1| in x-y
    V2 seg(std::size_t a, std::size_t b) const { return V2{w[b] - w[a], pts[b].z - pts[a].z}; }
};

// The signed angle at every inner point between its nearest distinct neighbours
// (repeated points have no direction): the points just outside its run of equal profile
// points (equality is transitive, so the run is where a scan from the point would stop; run
// bounds once, O(n), instead of a scan from every point, quadratic in a long run).
std::vector<double> bend_angles(const Profile& pr) {
    const std::size_t n = pr.pts.size();
    std::vector<double> alpha(n, 0.0);
    std::vector<std::size_t> first(n), last(n);
    for (std::size_t i = 0; i < n; ++i)
        first[i] = i > 0 && is_zero(pr.seg(i - 1, i)) ? first[i - 1] : i;
    for (std::size_t i = n; i-- > 0;)
        last[i] = i + 1 < n && is_zero(pr.seg(i, i + 1)) ? last[i + 1] : i;
    for (std::size_t i = 1; i + 1 < n; ++i) {
        const std::size_t a = first[i] > 0 ? first[i] - 1 : 0;
        const std::size_t b = last[i] + 1 < n ? last[i] + 1 : n - 1;
        alpha[i] = signed_angle_deg(pr.seg(a, i), pr.seg(i, b));
    }
    return alpha;
}

// Step 1: the angle valuation per channel (upper: a left turn in the w-z profile), from the
// angle at each point and from the angle over two steps shared by the two middle points.
void angle_valuations(const Profile& pr, const BendParams& P, std::vector<double>& av_up,
                      std::vector<double>& av_low) {
    const std::size_t n = pr.pts.size();
    const std::vector<double> alpha = bend_angles(pr);
    auto put = [&](std::size_t i, double signed_deg, double val) {
        if (signed_deg < 0)
            av_up[i] = std::max(av_up[i], val);
        else if (signed_deg > 0)
            av_low[i] = std::max(av_low[i], val);
    };
    for (std::size_t i = 1; i + 1 < n; ++i)
        put(i, alpha[i],
            std::min(P.angle_limit, f_bigangle(alpha[i], P.angle_low_deg, P.angle_high_deg)));
    const double max_step = P.second_max_step_mm / P.mm_per_unit;
    for (std::size_t i = 1; i + 2 < n; ++i) {
        if (pr.step[i] > max_step)
            continue;
        const double g = signed_angle_deg(pr.seg(i - 1, i), pr.seg(i + 1, i + 2));
        const double r2 = std::min(P.angle_limit, f_bigangle(g, P.angle_low_deg, P.angle_high_deg));
        if (!(r2 > 0))
            continue;
        const double s = g < 0 ? -1.0 : 1.0;
        double wa = std::max(0.0, s * alpha[i]), wb = std::max(0.0, s * alpha[i + 1]);
        if (!(wa + wb > 0))
            wa = wb = 1;
        put(i, g, r2 * wa / (wa + wb));
        put(i + 1, g, r2 * wb / (wa + wb));
    }
}

// The first index of the line window before i: at most max_points points, no step over
// max_gap, the z travel within max_dz.
std::size_t window_before(const Profile& pr, const BendParams& P, std::size_t i) {
    const int maxp = std::max(2, P.max_points);
    std::size_t first = i;
    double acc = 0;
    int cnt = 1;
    for (std::size_t j = i; j-- > 0;) {
        if (cnt >= maxp || pr.step[j] > P.max_gap)
            break;
        acc += std::fabs(pr.pts[j + 1].z - pr.pts[j].z);
        if (cnt > 1 && acc > P.max_dz)
            break;
        first = j;
        ++cnt;
    }
    return first;
}

// The last index of the line window after i (the same limits).
std::size_t window_after(const Profile& pr, const BendParams& P, std::size_t i) {
    const std::size_t n = pr.pts.size();
    const int maxp = std::max(2, P.max_points);
    std::size_t last = i;
    double acc = 0;
    int cnt = 1;
    for (std::size_t j = i + 1; j < n; ++j) {
        if (cnt >= maxp || pr.step[j - 1] > P.max_gap)
            break;
        acc += std::fabs(pr.pts[j].z - pr.pts[j - 1].z);
        if (cnt > 1 && acc > P.max_dz)
            break;
        last = j;
        ++cnt;
    }
    return last;
}

// Steps 2 and 3 at point i: the compensation valuation (angle between the lines fitted
// before and after i) and the curvature valuation (that turn over the windows' length).
void comp_curv_valuation(const Profile& pr, const BendParams& P, std::size_t i, BendValuations& o) {
    const std::size_t first = window_before(pr, P, i), last = window_after(pr, P, i);
    Line l1, l2;
    if (first == i || last == i || !fit_line(pr.w, pr.pts, first, i, i, l1) ||
        !fit_line(pr.w, pr.pts, i, last, i, l2))
        return;
    const double delta = signed_angle_deg(l1.dir, l2.dir);
    o.cv[i] = (delta < 0 ? 1.0 : -1.0) *
              std::min(P.comp_limit, f_bigangle(delta, P.angle_low_deg, P.angle_high_deg));
    if (delta == 0)
        o.cv[i] = 0;
    const double len = std::hypot(l1.dw + l2.dw, l1.dz + l2.dz) * P.mm_per_unit;
    if (len > 0) {
        const double c = P.curvature == CurvatureMode::Slope ? (slope(l1) - slope(l2)) / len
                                                             : -delta / kRadToDeg / len;
        o.uv[i] =
            (c > 0 ? 1.0 : -1.0) * std::min(P.curv_limit, f_bigcurv(c, P.curv_low, P.curv_high));
        if (c == 0)
            o.uv[i] = 0;
    }
}

// Step 4: av, and v_up / v_low as the fuzzy or of the three valuations per channel.
void aggregate(const std::vector<double>& av_up, const std::vector<double>& av_low,
               BendValuations& o) {
    for (std::size_t i = 0; i < av_up.size(); ++i) {
        o.av[i] = av_up[i] >= av_low[i] ? av_up[i] : -av_low[i];
        double up = av_up[i], low = av_low[i];
        if (o.cv[i] > 0)
            up = fuzzy_or(up, o.cv[i]);
        else if (o.cv[i] < 0)
            low = fuzzy_or(low, -o.cv[i]);
        if (o.uv[i] > 0)
            up = fuzzy_or(up, o.uv[i]);
        else if (o.uv[i] < 0)
            low = fuzzy_or(low, -o.uv[i]);
        o.v_up[i] = up;
        o.v_low[i] = low;
    }
}

// Arc length along the w-z profile.
std::vector<double> profile_wz_arclength(const Profile& pr) {
    const std::size_t n = pr.pts.size();
    std::vector<double> arc(n, 0.0);
    for (std::size_t i = 1; i < n; ++i)
        arc[i] = arc[i - 1] + std::hypot(pr.w[i] - pr.w[i - 1], pr.pts[i].z - pr.pts[i - 1].z);
    return arc;
}

// Step 5: neighbourhood reinforcement of v_up / v_low into nv_up / nv_low.
void reinforce(const Profile& pr, const BendParams& P, BendValuations& o) {
    const std::size_t n = pr.pts.size();
    const double gain = P.nbhd_gain;
    const double cut_mm2 =
        gain > P.nbhd_cutoff && P.nbhd_rate > 0 ? std::log(gain / P.nbhd_cutoff) / P.nbhd_rate : 0;
    const double cut = std::sqrt(cut_mm2) / P.mm_per_unit;           // input units
    const double rate = P.nbhd_rate * P.mm_per_unit * P.mm_per_unit; // per input unit²
    // reinforcement distance: profile arc length or w
    std::vector<double> arc;
    if (P.nbhd_distance == NbhdDistance::Arc)
        arc = profile_wz_arclength(pr);
    const std::vector<double>& sd = P.nbhd_distance == NbhdDistance::Arc ? arc : pr.w;
    // keep[i] = Π (1 − x_j) over the neighbours j of i, multiplied in ascending j as the
    // formula's loop would. j is i's neighbour when sd[j] lies within [sd[i] − cut, sd[i] + cut]
    // and i is j's when sd[i] lies within [sd[j] − cut, sd[j] + cut]: both tested as written
    // (rounding). Only points with a valuation give anything: per target t, its sources s
    // (ascending, valued in that kind) within the window, found by binary search among the valued
    // points (sd ascends along the path), so a run of points without bends — or 10⁶ identical
    // points — costs O(n log n), not O(n²). The products run over the sources in ascending order,
    // as the formula's loop multiplies them: the same bits.
    const std::vector<double>&vu = o.v_up, &vl = o.v_low;
    std::vector<std::uint32_t> valued;
    for (std::size_t s = 0; s < n; ++s)
        if (vu[s] > 0 || vl[s] > 0)
            valued.push_back(static_cast<std::uint32_t>(s));
    for (std::size_t t = 0; t < n; ++t) {
        // sources below t: sd[t] − cut <= sd[s]; above t: sd[s] <= sd[t] + cut
        auto first = std::partition_point(valued.begin(), valued.end(), [&](std::uint32_t s) {
            return s < t && !(sd[t] - cut <= sd[s]);
        });
        double keep_up = 1.0, keep_low = 1.0;
        for (auto it = first; it != valued.end(); ++it) {
            const std::size_t s = *it;
            if (s == t)
                continue;
            if (s > t && !(sd[s] <= sd[t] + cut))
                break;
            const double d = s > t ? sd[s] - sd[t] : sd[t] - sd[s];
            const double e = scanpath::exp_table(-rate * d * d);
            if (vu[s] > 0)
                keep_up *= 1.0 - vu[s] * gain * e;
            if (vl[s] > 0)
                keep_low *= 1.0 - vl[s] * gain * e;
        }
        o.nv_up[t] = fuzzy_or(vu[t], 1.0 - keep_up);
        o.nv_low[t] = fuzzy_or(vl[t], 1.0 - keep_low);
    }
}

} // namespace

void bend_valuations(const std::vector<PathPoint>& pts, const BendParams& P, BendValuations& o) {
    const std::size_t n = pts.size();
    for (auto* v : {&o.av, &o.cv, &o.uv, &o.v_up, &o.v_low, &o.nv_up, &o.nv_low})
        v->assign(n, 0.0);
    profile_arclength(pts, 0, n, o.w);
    if (n < 3)
        return;
    Profile pr{pts, o.w, std::vector<double>(n - 1)};
    for (std::size_t j = 0; j + 1 < n; ++j)
        pr.step[j] = projected_distance(pts[j], pts[j + 1]);
    std::vector<double> av_up(n, 0.0), av_low(n, 0.0);
    angle_valuations(pr, P, av_up, av_low);
    for (std::size_t i = 1; i + 1 < n; ++i)
        comp_curv_valuation(pr, P, i, o);
    aggregate(av_up, av_low, o);
    reinforce(pr, P, o);
}

} // namespace scanpath::geom
