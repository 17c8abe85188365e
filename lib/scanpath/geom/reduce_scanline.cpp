// reduce_scanline.cpp: TDS, ATDSO, ATDSZ, ULREG (see the header for the contract).
//
// Fast ATDSO/ATDSZ with the literal algorithm's output ("kinetic bounds").
// The literal algorithm re-tests every point p_j (0 < j < i) of the run against each new axis
// p_0 -> p_i: O(k^2). But a point that passed with slack s = eps - d_j cannot fail until the
// axis has moved far enough, and that motion can be bounded per point:
//   ATDSO: with R_j = |p_j - p_0| + eps, the segment distance changes by at most
//          R_j * (angle between the old and new axis directions), as long as the chord length
//          does not shrink (the part of the chord within R_j of p_0 decides a distance <= eps,
//          and that part rotates about p_0). So p_j stays inside while the axis has turned by
//          less than s / R_j since p_j's test.
//   ATDSZ: while p_j's projected position stays strictly inside the chord (its x-y angle to
//          the chord < 90 deg, |p_j - p_0|_xy <= chord length), the chord's height at p_j is
//          z_0 + v_j . g with g = D dz / |D|^2 (D the chord's x-y vector), so the deviation
//          changes by at most |v_j| |g - g'|; the motion of g and of the x-y direction bound
//          when p_j must be re-tested.
// The motion since a test is bounded with the triangle inequality through a reference
// (direction, slope vector): motion(s, t) <= dist(x_s, ref_s) + [sum of the reference's jumps
// between s and t] + dist(ref_t, x_t). The reference is re-based when the current value has
// moved 2.5 mean steps away from it, to the smoothed value when the motion is noise (the chord
// from a noisy p_0 jitters with the noise of p_i) and to the current value when it is a drift
// (a curved path). Summing the step angles instead would add up the jitter and re-test far
// too often on noisy data. Points go into min-heaps keyed by the motion at which they are
// due; each step re-tests only the due points (and the new point p_{i-1}) with the very same
// distance function as the literal algorithm. A shrinking chord, a chord with no direction, or
// large accumulated motion triggers a full re-test of the run. Skips keep a margin of 1e-9 x the
// coordinates' magnitude against rounding, so the two algorithms agree decision for decision —
// the tests compare them on thousands of random and generated paths. Worst case (the bounds
// never pay): O(k^2 log k) per run; measured on noisy 1M-point scans: 10-1000x fewer distance
// tests than the literal algorithm (docs/reduction.md).
#include "scanpath/geom/reduce_scanline.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>

namespace scanpath::geom {

namespace {

struct V3 {
    double x, y, z;
};

inline V3 sub(const PathPoint& a, const PathPoint& b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline double dot(const V3& a, const V3& b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline V3 cross(const V3& a, const V3& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double norm(const V3& a) {
    return std::sqrt(dot(a, a));
}
inline double max_abs(const PathPoint& p) {
    return std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
}
inline double max_abs(const V3& p) {
    return std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
}
inline bool same_xyz(const PathPoint& a, const PathPoint& b) {
    return a.x == b.x && a.y == b.y && a.z == b.z;
}
// Angle between two unit vectors, accurate for small angles.
inline double angle_3d(const V3& u, const V3& v) {
    return std::atan2(norm(cross(u, v)), dot(u, v));
}
inline double angle_2d(double ux, double uy, double vx, double vy) {
    return std::atan2(std::fabs(ux * vy - uy * vx), ux * vx + uy * vy);
}

constexpr double kMargin = 1e-9;     // relative safety margin of the kinetic skips
constexpr double kResetMotion = 1e3; // accumulated motion that triggers a fresh full test
constexpr double kRebase = 2.5;      // re-base when the motion from the reference exceeds
                                     // this many mean steps
constexpr double kHuge = 1e300;

struct Entry {
    double key;
    std::uint32_t j;   // offset from the run's anchor
    std::uint32_t ver; // entry version (ATDSZ: a point has entries in two heaps)
};
struct Later {
    bool operator()(const Entry& a, const Entry& b) const {
        return a.key > b.key || (a.key == b.key && a.j > b.j);
    }
};

void heap_push(std::vector<Entry>& h, Entry e) {
    h.push_back(e);
    std::push_heap(h.begin(), h.end(), Later{});
}
Entry heap_pop(std::vector<Entry>& h) {
    std::pop_heap(h.begin(), h.end(), Later{});
    Entry e = h.back();
    h.pop_back();
    return e;
}

} // namespace

AtdsCounters& atds_counters() {
    thread_local AtdsCounters c;
    return c;
}

double line_distance(const PathPoint& q, const PathPoint& a, const PathPoint& b) {
    const V3 d = sub(b, a), w = sub(q, a);
    const double dd = dot(d, d);
    if (dd == 0)
        return norm(w);
    const V3 c = cross(w, d);
    return std::sqrt(dot(c, c) / dd);
}

double segment_distance(const PathPoint& q, const PathPoint& a, const PathPoint& b) {
    const V3 d = sub(b, a), w = sub(q, a);
    const double dd = dot(d, d);
    if (dd == 0)
        return norm(w);
    const double t = dot(w, d);
    if (t <= 0)
        return norm(w);
    if (t >= dd)
        return norm(sub(q, b));
    const V3 c = cross(w, d);
    return std::sqrt(dot(c, c) / dd);
}

double vertical_deviation(const PathPoint& q, const PathPoint& a, const PathPoint& b) {
    const double dx = b.x - a.x, dy = b.y - a.y;
    const double l2 = dx * dx + dy * dy;
    if (l2 == 0) {
        const double lo = std::min(a.z, b.z), hi = std::max(a.z, b.z);
        return std::max({0.0, lo - q.z, q.z - hi});
    }
    double t = ((q.x - a.x) * dx + (q.y - a.y) * dy) / l2;
    t = std::clamp(t, 0.0, 1.0);
    return std::fabs(q.z - (a.z + t * (b.z - a.z)));
}

// ---------------------------------------------------------------------------------------------
void reduce_tds(const std::vector<PathPoint>& pts, std::size_t begin, std::size_t end, double eps,
                std::vector<std::size_t>& keep) {
    if (begin >= end)
        return;
    keep.push_back(begin);
    if (end - begin == 1)
        return;
    std::size_t a = begin;
    while (true) {
        std::size_t b = a + 1; // axis point: the next point that differs from p_a
        while (b < end && same_xyz(pts[b], pts[a]))
            ++b;
        if (b >= end)
            break;
        std::size_t j = b + 1;
        while (j < end && line_distance(pts[j], pts[a], pts[b]) <= eps)
            ++j;
        if (j >= end)
            break;
        keep.push_back(j - 1); // the last point inside the cylinder
        a = j - 1;
    }
    keep.push_back(end - 1);
}

// ---------------------------------------------------------------------------------------------
namespace {

template <class Dist>
void atds_reference(const std::vector<PathPoint>& pts, std::size_t begin, std::size_t end,
                    double eps, std::vector<std::size_t>& keep, Dist dist) {
    if (begin >= end)
        return;
    keep.push_back(begin);
    if (end - begin == 1)
        return;
    std::size_t a = begin, i = begin + 2;
    while (i < end) {
        bool ok = true;
        for (std::size_t j = a + 1; j < i && ok; ++j)
            ok = dist(pts[j], pts[a], pts[i]) <= eps;
        if (ok) {
            ++i;
        } else {
            keep.push_back(i - 1);
            a = i - 1;
            i = a + 2;
        }
    }
    keep.push_back(end - 1);
}

} // namespace

void reduce_atdso_reference(const std::vector<PathPoint>& pts, std::size_t begin, std::size_t end,
                            double eps, std::vector<std::size_t>& keep) {
    atds_reference(pts, begin, end, eps, keep, segment_distance);
}

void reduce_atdsz_reference(const std::vector<PathPoint>& pts, std::size_t begin, std::size_t end,
                            double eps, std::vector<std::size_t>& keep) {
    atds_reference(pts, begin, end, eps, keep, vertical_deviation);
}

void reduce_atdso(const std::vector<PathPoint>& pts, std::size_t begin, std::size_t end, double eps,
                  std::vector<std::size_t>& keep) {
    if (begin >= end)
        return;
    keep.push_back(begin);
    if (end - begin == 1)
        return;
    AtdsCounters& C = atds_counters();
    std::vector<Entry> heap, due;
    std::size_t a = begin;
    while (true) {
        const PathPoint& pa = pts[a];
        const double scale_a = max_abs(pa) + eps;
        heap.clear();
        // Motion of the axis direction u_t is measured against a reference direction ref:
        // angle(u_s, u_t) <= angle(u_s, ref) + D + angle(ref', u_t), D the rotation between
        // the reference a test was made against and the current one (the sum of the re-basing
        // jumps). A point tested at step s with budget b = slack / R is due when
        // angle(ref, u_t) + D >= b - angle(u_s, ref) + D_s =: key.
        V3 ref{0, 0, 0}, prev_dir{0, 0, 0}, ema{0, 0, 0};
        double D = 0, X = 0, step_mean = 0;
        bool have_prev = false;
        double prev_len = 0;
        bool failed = false;
        std::size_t i = a + 2;
        for (; i < end; ++i) {
            const PathPoint& pi = pts[i];
            C.reference += i - a - 1;
            const V3 d = sub(pi, pa);
            const double len = norm(d);
            const V3 u = len > 0 ? V3{d.x / len, d.y / len, d.z / len} : V3{0, 0, 0};
            bool full = !have_prev || len == 0 || len < prev_len || D > kResetMotion;
            if (!full) {
                step_mean = 0.875 * step_mean + 0.125 * angle_3d(prev_dir, u);
                ema = V3{ema.x + 0.0625 * (u.x - ema.x), ema.y + 0.0625 * (u.y - ema.y),
                         ema.z + 0.0625 * (u.z - ema.z)};
                X = angle_3d(ref, u);
                if (X > kRebase * step_mean) {
                    // Re-base. On noisy data the smoothed direction is the better reference
                    // (closer to where u_t jitters around); on a smooth curve it lags, and u_t
                    // itself is better.
                    const double en = norm(ema);
                    const V3 e = en > 0 ? V3{ema.x / en, ema.y / en, ema.z / en} : u;
                    const double xe = angle_3d(e, u);
                    const V3 nref = xe < 2 * step_mean ? e : u;
                    D += angle_3d(ref, nref);
                    ref = nref;
                    X = angle_3d(ref, u);
                }
            }
            // Direct test of p_j against the axis p_a -> p_i; on success schedule its re-test.
            auto test = [&](std::size_t j) {
                ++C.direct;
                const double f = segment_distance(pts[j], pa, pi);
                if (!(f <= eps))
                    return false;
                const V3 w = sub(pts[j], pa);
                const double r = norm(w);
                const double slack = eps - f - kMargin * (scale_a + max_abs(w));
                const double key = slack > 0 ? D + slack / (r + eps) - X : -kHuge;
                heap_push(heap, {key, static_cast<std::uint32_t>(j - a), 0});
                return true;
            };
            if (full) {
                heap.clear();
                ref = ema = u;
                D = X = step_mean = 0;
                for (std::size_t j = a + 1; j < i && !failed; ++j)
                    failed = !test(j);
            } else {
                due.clear();
                while (!heap.empty() && heap.front().key <= X + D)
                    due.push_back(heap_pop(heap));
                for (const Entry& e : due)
                    if (!test(a + e.j)) {
                        failed = true;
                        break;
                    }
                if (!failed)
                    failed = !test(i - 1);
            }
            if (failed)
                break;
            have_prev = len > 0;
            prev_dir = u;
            prev_len = len;
        }
        if (!failed)
            break;
        keep.push_back(i - 1);
        a = i - 1;
    }
    keep.push_back(end - 1);
}

namespace {

// The ATDSZ axis p_a -> p_i: its x-y vector, slope vector g = D dz / |D|² and x-y direction e.
struct ZChord {
    const PathPoint& end;
    double dx, dy, dz, l2, len;
    double gx = 0, gy = 0, ex = 0, ey = 0;
};

ZChord z_chord(const PathPoint& pa, const PathPoint& pi) {
    const double dx = pi.x - pa.x, dy = pi.y - pa.y, dz = pi.z - pa.z;
    const double l2 = dx * dx + dy * dy;
    ZChord c{pi, dx, dy, dz, l2, std::sqrt(l2)};
    if (l2 > 0) {
        c.gx = dx * dz / l2;
        c.gy = dy * dz / l2;
        c.ex = dx / c.len;
        c.ey = dy / c.len;
    }
    return c;
}

// Motion of the slope vector g and of the x-y direction e, each against a reference
// (see reduce_atdso): X* = distance from the reference now, D* = sum of re-basing jumps.
struct AxisMotion {
    double rgx = 0, rgy = 0, rex = 0, rey = 0; // references
    double mgx = 0, mgy = 0, mex = 0, mey = 0; // smoothed g and e
    double DG = 0, DT = 0, XG = 0, XT = 0, step_g = 0, step_t = 0;
    bool have_prev = false;
    double prev_gx = 0, prev_gy = 0, prev_ex = 0, prev_ey = 0, prev_len = 0;

    // The bounds do not hold across this step: every point must be re-tested.
    bool needs_full(const ZChord& c) const {
        return !have_prev || c.l2 == 0 || c.len < prev_len || DG > kResetMotion ||
               DT > kResetMotion || !std::isfinite(c.gx) || !std::isfinite(c.gy);
    }

    // Track the step to chord c; false when the motion is no longer finite.
    bool advance(const ZChord& c) {
        step_g = 0.875 * step_g + 0.125 * std::hypot(c.gx - prev_gx, c.gy - prev_gy);
        step_t = 0.875 * step_t + 0.125 * angle_2d(prev_ex, prev_ey, c.ex, c.ey);
        mgx += 0.0625 * (c.gx - mgx);
        mgy += 0.0625 * (c.gy - mgy);
        mex += 0.0625 * (c.ex - mex);
        mey += 0.0625 * (c.ey - mey);
        XG = std::hypot(c.gx - rgx, c.gy - rgy);
        if (XG > kRebase * step_g) {
            const bool smooth = std::hypot(c.gx - mgx, c.gy - mgy) < 2 * step_g;
            const double nx = smooth ? mgx : c.gx, ny = smooth ? mgy : c.gy;
            DG += std::hypot(nx - rgx, ny - rgy);
            rgx = nx;
            rgy = ny;
            XG = std::hypot(c.gx - rgx, c.gy - rgy);
        }
        XT = angle_2d(rex, rey, c.ex, c.ey);
        if (XT > kRebase * step_t) {
            const double mn = std::hypot(mex, mey);
            const bool smooth = mn > 0 && angle_2d(mex, mey, c.ex, c.ey) < 2 * step_t;
            const double nx = smooth ? mex / mn : c.ex, ny = smooth ? mey / mn : c.ey;
            DT += angle_2d(rex, rey, nx, ny);
            rex = nx;
            rey = ny;
            XT = angle_2d(rex, rey, c.ex, c.ey);
        }
        return std::isfinite(DG) && std::isfinite(XG);
    }

    // References and smoothed values at chord c, no motion yet.
    void reset(const ZChord& c) {
        rgx = mgx = c.gx;
        rgy = mgy = c.gy;
        rex = mex = c.ex;
        rey = mey = c.ey;
        DG = DT = XG = XT = step_g = step_t = 0;
    }

    void remember(const ZChord& c) {
        have_prev = c.l2 > 0;
        prev_gx = c.gx;
        prev_gy = c.gy;
        prev_ex = c.ex;
        prev_ey = c.ey;
        prev_len = c.len;
    }
};

// One ATDSZ run after another from an anchor: the kinetic heaps (keyed by the slope and the
// direction motion at which a point is due) and the points' entry versions.
class AtdszRuns {
public:
    AtdszRuns(const std::vector<PathPoint>& pts, double eps)
        : pts_(pts), eps_(eps), C_(atds_counters()) {}

    // The run from anchor a: the chord end i at which a point first deviates by more than
    // eps (the next anchor is i - 1), or `end` when the run reaches the end.
    std::size_t extend(std::size_t a, std::size_t end) {
        a_ = a;
        scale_a_ = max_abs(pts_[a]) + eps_;
        heap_g_.clear();
        heap_t_.clear();
        ver_.assign(1, 0);
        m_ = AxisMotion{};
        for (std::size_t i = a + 2; i < end; ++i) {
            const ZChord c = z_chord(pts_[a], pts_[i]);
            const bool full = m_.needs_full(c) || !m_.advance(c);
            if (ver_.size() < i - a)
                ver_.resize(i - a, 0);
            C_.reference += i - a - 1;
            if (!(full ? test_all(i, c) : test_due(i, c)))
                return i;
            m_.remember(c);
        }
        return end;
    }

private:
    // Test p_j against chord c and (when it passes) schedule its next test in both heaps.
    bool test(std::size_t j, const ZChord& c) {
        constexpr double kInf = std::numeric_limits<double>::infinity();
        constexpr double kHalfPi = 1.5707963267948966;
        ++C_.direct;
        const PathPoint& pa = pts_[a_];
        const PathPoint& q = pts_[j];
        const double f = vertical_deviation(q, pa, c.end);
        if (!(f <= eps_))
            return false;
        const std::uint32_t off = static_cast<std::uint32_t>(j - a_);
        const std::uint32_t v = ++ver_[off];
        const double vx = q.x - pa.x, vy = q.y - pa.y;
        const double rho = std::hypot(vx, vy);
        const double slack =
            eps_ - f -
            kMargin * (scale_a_ + std::max({std::fabs(vx), std::fabs(vy), std::fabs(q.z - pa.z)}) +
                       std::fabs(c.dz));
        double kg = -kHuge, kt = -kHuge; // default: due at the next step
        if (slack > 0) {
            if (rho == 0) {
                kg = kt = kInf; // at p_0's x-y position: deviation |z_j - z_0| fixed
            } else if (rho <= c.len && vx * c.dx + vy * c.dy > 0) {
                const double budget = kHalfPi - angle_2d(vx, vy, c.ex, c.ey) - kMargin;
                if (budget > 0) {
                    kg = m_.DG + slack / rho - m_.XG;
                    kt = m_.DT + budget - m_.XT;
                }
            }
        }
        heap_push(heap_g_, {kg, off, v});
        heap_push(heap_t_, {kt, off, v});
        return true;
    }

    // A fresh start at chord c: every point of the run is tested.
    bool test_all(std::size_t i, const ZChord& c) {
        heap_g_.clear();
        heap_t_.clear();
        m_.reset(c);
        for (std::size_t j = a_ + 1; j < i; ++j)
            if (!test(j, c))
                return false;
        return true;
    }

    // The points due at the current motion, then the new point p_{i-1}.
    bool test_due(std::size_t i, const ZChord& c) {
        due_.clear();
        pop_due(heap_g_, m_.XG + m_.DG);
        pop_due(heap_t_, m_.XT + m_.DT);
        bool ok = true;
        // A point due in both heaps is tested once (the first test bumps its version).
        for (const Entry& e : due_) {
            if (e.ver != ver_[e.j])
                continue;
            if (!test(a_ + e.j, c)) {
                ok = false;
                break;
            }
        }
        if (ok)
            ok = test(i - 1, c);
        drop_stale(i);
        return ok;
    }

    void pop_due(std::vector<Entry>& heap, double motion) {
        while (!heap.empty() && heap.front().key <= motion) {
            const Entry e = heap_pop(heap);
            if (e.ver == ver_[e.j])
                due_.push_back(e);
        }
    }

    // Drop stale entries now and then so the heaps stay O(run length).
    void drop_stale(std::size_t i) {
        const std::size_t cap = 4 * (i - a_) + 64;
        for (auto* h : {&heap_g_, &heap_t_})
            if (h->size() > cap) {
                h->erase(std::remove_if(h->begin(), h->end(),
                                        [&](const Entry& e) { return e.ver != ver_[e.j]; }),
                         h->end());
                std::make_heap(h->begin(), h->end(), Later{});
            }
    }

    const std::vector<PathPoint>& pts_;
    const double eps_;
    AtdsCounters& C_;
    std::size_t a_ = 0;
    double scale_a_ = 0;
    AxisMotion m_;
    std::vector<Entry> heap_g_, heap_t_, due_;
    std::vector<std::uint32_t> ver_;
};

} // namespace

void reduce_atdsz(const std::vector<PathPoint>& pts, std::size_t begin, std::size_t end, double eps,
                  std::vector<std::size_t>& keep) {
    if (begin >= end)
        return;
    keep.push_back(begin);
    if (end - begin == 1)
        return;
    AtdszRuns runs(pts, eps);
    for (std::size_t a = begin;;) {
        const std::size_t i = runs.extend(a, end);
        if (i == end)
            break;
        keep.push_back(i - 1);
        a = i - 1;
    }
    keep.push_back(end - 1);
}

// ---------------------------------------------------------------------------------------------
void reduce_ulreg(const std::vector<PathPoint>& pts, std::size_t begin, std::size_t end,
                  double gamma, double noise_floor, std::vector<std::size_t>& keep) {
    if (begin >= end)
        return;
    keep.push_back(begin);
    if (end - begin == 1)
        return;
    // Running sums (Welford) of w (projected arc length from the run start) and z.
    double n = 1, w = 0, mw = 0, mz = pts[begin].z, m2w = 0, m2z = 0, cwz = 0;
    for (std::size_t j = begin + 1; j < end; ++j) {
        const PathPoint& p = pts[j];
        w += std::hypot(p.x - pts[j - 1].x, p.y - pts[j - 1].y);
        n += 1;
        const double dw = w - mw;
        mw += dw / n;
        const double dz = p.z - mz;
        mz += dz / n;
        m2w += dw * (w - mw);
        m2z += dz * (p.z - mz);
        cwz += dw * (p.z - mz);
        double r = 1;
        if (m2w > 0 && m2z > 0 && std::sqrt(m2z / (n - 1)) > noise_floor)
            r = cwz / std::sqrt(m2w * m2z);
        if (1 - std::fabs(r) > gamma) {
            if (j == end - 1)
                break;
            keep.push_back(j); // the last point read; it starts the next run
            n = 1;
            w = mw = 0;
            mz = p.z;
            m2w = m2z = cwz = 0;
        }
    }
    keep.push_back(end - 1);
}

double chord_tolerance(std::string_view method, double eps) {
    if (!(eps > 0) || !std::isfinite(eps))
        return 0;
    return method == "tds" || method == "tds-inf" ? 2 * eps : eps;
}

} // namespace scanpath::geom
