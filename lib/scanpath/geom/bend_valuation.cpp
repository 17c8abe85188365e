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

void bend_valuations(const std::vector<PathPoint>& pts, const BendParams& P, BendValuations& o) {
    const std::size_t n = pts.size();
    for (auto* v : {&o.av, &o.cv, &o.uv, &o.v_up, &o.v_low, &o.nv_up, &o.nv_low})
        v->assign(n, 0.0);
    profile_arclength(pts, 0, n, o.w);
    if (n < 3)
        return;
    const std::vector<double>& w = o.w;
    auto seg = [&](std::size_t a, std::size_t b) { return V2{w[b] - w[a], pts[b].z - pts[a].z}; };
    // projected step lengths, step[j] = |p_j p_j+1| in x-y (each used up to 2 max_points times)
    std::vector<double> step(n - 1);
    for (std::size_t j = 0; j + 1 < n; ++j)
        step[j] = projected_distance(pts[j], pts[j + 1]);

    // --- 1. angle valuation (per channel) ---
    std::vector<double> alpha(n, 0.0);
    for (std::size_t i = 1; i + 1 < n; ++i) {
        // nearest distinct neighbours (repeated points have no direction)
        std::size_t a = i - 1, b = i + 1;
        while (a > 0 && is_zero(seg(a, i)))
            --a;
        while (b + 1 < n && is_zero(seg(i, b)))
            ++b;
        alpha[i] = signed_angle_deg(seg(a, i), seg(i, b));
    }
    std::vector<double> av_up(n, 0.0), av_low(n, 0.0);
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
        if (step[i] > max_step)
            continue;
        const double g = signed_angle_deg(seg(i - 1, i), seg(i + 1, i + 2));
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

    // --- 2./3. compensation and curvature valuations ---
    for (std::size_t i = 1; i + 1 < n; ++i) {
        const int maxp = std::max(2, P.max_points);
        // before side: first = lowest index taken
        std::size_t first = i;
        {
            double acc = 0;
            int cnt = 1;
            for (std::size_t j = i; j-- > 0;) {
                if (cnt >= maxp || step[j] > P.max_gap)
                    break;
                acc += std::fabs(pts[j + 1].z - pts[j].z);
                if (cnt > 1 && acc > P.max_dz)
                    break;
                first = j;
                ++cnt;
            }
        }
        std::size_t last = i;
        {
            double acc = 0;
            int cnt = 1;
            for (std::size_t j = i + 1; j < n; ++j) {
                if (cnt >= maxp || step[j - 1] > P.max_gap)
                    break;
                acc += std::fabs(pts[j].z - pts[j - 1].z);
                if (cnt > 1 && acc > P.max_dz)
                    break;
                last = j;
                ++cnt;
            }
        }
        Line l1, l2;
        if (first == i || last == i || !fit_line(w, pts, first, i, i, l1) ||
            !fit_line(w, pts, i, last, i, l2))
            continue;
        const double delta = signed_angle_deg(l1.dir, l2.dir);
        o.cv[i] = (delta < 0 ? 1.0 : -1.0) *
                  std::min(P.comp_limit, f_bigangle(delta, P.angle_low_deg, P.angle_high_deg));
        if (delta == 0)
            o.cv[i] = 0;
        const double len = std::hypot(l1.dw + l2.dw, l1.dz + l2.dz) * P.mm_per_unit;
        if (len > 0) {
            const double c = P.curvature == CurvatureMode::Slope ? (slope(l1) - slope(l2)) / len
                                                                 : -delta / kRadToDeg / len;
            o.uv[i] = (c > 0 ? 1.0 : -1.0) *
                      std::min(P.curv_limit, f_bigcurv(c, P.curv_low, P.curv_high));
            if (c == 0)
                o.uv[i] = 0;
        }
    }

    // --- 4. aggregation per channel ---
    for (std::size_t i = 0; i < n; ++i) {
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

    // --- 5. neighbourhood reinforcement ---
    const double gain = P.nbhd_gain;
    const double cut_mm2 =
        gain > P.nbhd_cutoff && P.nbhd_rate > 0 ? std::log(gain / P.nbhd_cutoff) / P.nbhd_rate : 0;
    const double cut = std::sqrt(cut_mm2) / P.mm_per_unit;           // input units
    const double rate = P.nbhd_rate * P.mm_per_unit * P.mm_per_unit; // per input unit²
    // reinforcement distance: profile arc length or w
    std::vector<double> arc;
    if (P.nbhd_distance == NbhdDistance::Arc) {
        arc.assign(n, 0.0);
        for (std::size_t i = 1; i < n; ++i)
            arc[i] = arc[i - 1] + std::hypot(w[i] - w[i - 1], pts[i].z - pts[i - 1].z);
    }
    const std::vector<double>& sd = P.nbhd_distance == NbhdDistance::Arc ? arc : w;
    // Each pair (i, j), i < j, once: its weight exp(-rate d²) serves both points and both
    // channels. keep[i] = Π (1 − x_j) over the neighbours j of i, multiplied in ascending j as
    // the formula's loop would (the contributions of j < i arrive from their rows first).
    // j is i's neighbour when sd[j] lies within [sd[i] − cut, sd[i] + cut] and i is j's when
    // sd[i] lies within [sd[j] − cut, sd[j] + cut]: both tested as written (rounding).
    std::vector<double> keep_up(n, 1.0), keep_low(n, 1.0);
    const std::vector<double>&vu = o.v_up, &vl = o.v_low;
    for (std::size_t i = 0; i < n; ++i) {
        const bool ui = vu[i] > 0, li = vl[i] > 0;
        for (std::size_t j = i + 1; j < n; ++j) {
            const bool j_of_i = sd[j] <= sd[i] + cut, i_of_j = sd[j] - cut <= sd[i];
            if (!j_of_i && !i_of_j)
                break; // sd grows along the path
            const bool uj = vu[j] > 0 && j_of_i, lj = vl[j] > 0 && j_of_i;
            const bool ui_j = ui && i_of_j, li_j = li && i_of_j;
            if (!(uj || lj || ui_j || li_j))
                continue;
            const double d = sd[j] - sd[i];
            const double e = scanpath::exp_table(-rate * d * d);
            if (uj)
                keep_up[i] *= 1.0 - vu[j] * gain * e;
            if (lj)
                keep_low[i] *= 1.0 - vl[j] * gain * e;
            if (ui_j)
                keep_up[j] *= 1.0 - vu[i] * gain * e;
            if (li_j)
                keep_low[j] *= 1.0 - vl[i] * gain * e;
        }
        o.nv_up[i] = fuzzy_or(vu[i], 1.0 - keep_up[i]);
        o.nv_low[i] = fuzzy_or(vl[i], 1.0 - keep_low[i]);
    }
}

} // namespace scanpath::geom
