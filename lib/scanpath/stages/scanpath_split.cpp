// scanpath_split.cpp — SPEC §1. Where we go beyond [A] (all documented in --help/docs):
//  * the reference direction is the chord back to the nearest of the last k points that is at
//    least 10 σ_xy away (the last segment on noise-free data), and at a path start the
//    following segment (SPEC: "compare with the following segment instead");
//  * the angular tolerance of (2a)/(2b) is widened by 3·√2·σ_xy·(1/l + 1/L);
//  * a turn of more than --turn-angle (60°) of a step l ≤ φ starts a new path when step and
//    reference are both longer than 4 σ_xy (reversals of zig-zag lines, 90° corners of
//    serpentines whose line step equals the in-line spacing);
//  * the crossing check only removes edges longer than φ (those rule 1 did not vouch for);
//  * the header's phi/sigma/phi_z/sigma_z are computed WITHIN the extracted paths, for the
//    later stages (filter windows, weights); the all-pairs values the same-path rule used are
//    kept as phi_all/sigma_all/phi_z_all/sigma_z_all.
#include "scanpath/stages/scanpath_split.hpp"

#include "scanpath/core/errors.hpp"
#include "scanpath/core/parallel.hpp"
#include "scanpath/geom/segment_crossings.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>

namespace scanpath {

namespace {

using P3 = std::array<double, 3>;

inline double dist2d(const P3& a, const P3& b) {
    const double dx = b[0] - a[0], dy = b[1] - a[1];
    return std::sqrt(dx * dx + dy * dy);
}

// Median of a vector (modified in place); 0 when empty.
template <class T> double median_of(std::vector<T>& v) {
    if (v.empty())
        return 0;
    const std::size_t mid = v.size() / 2;
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(mid), v.end());
    return v[mid];
}

constexpr double kMedAbsToSigma = 0.8264; // median |N(0, 1.5σ²)| = 0.8264 σ

enum Reason : int {
    kJoin = 0,
    kBreakDistance,
    kBreakReversal,
    kBreakCollinear,
    kBreakTurn,
    kBreakCrossing
};

constexpr std::uint32_t kSelfCrossingGap = 10;
// The crossing check considers an edge only when it is this much longer than its neighbours.
constexpr double kLongFactor = 1.5;

const char* const kReasonName[] = {"join",          "distance", "reversal",
                                   "not collinear", "turn",     "crossing"};

} // namespace

std::optional<double> estimate_plate(const std::vector<P3>& pts, double precision) {
    const std::size_t n = pts.size();
    if (n < 10)
        return std::nullopt;
    double zmin = std::numeric_limits<double>::infinity(), zmax = -zmin;
    for (const auto& p : pts) {
        zmin = std::min(zmin, p[2]);
        zmax = std::max(zmax, p[2]);
    }
    const double range = zmax - zmin;
    if (!(range > 0))
        return std::nullopt;
    double h = std::max(4.0 * precision, range / 2048.0);
    std::size_t nb = static_cast<std::size_t>(range / h) + 1;
    if (nb > 65536) {
        nb = 65536;
        h = range / 65535.0;
    }
    std::vector<std::uint64_t> hist(nb, 0);
    for (const auto& p : pts)
        ++hist[std::min(nb - 1, static_cast<std::size_t>((p[2] - zmin) / h))];
    auto mass = [&](std::size_t b) {
        std::uint64_t s = 0;
        for (std::size_t k = (b >= 2 ? b - 2 : 0); k <= std::min(nb - 1, b + 2); ++k)
            s += hist[k];
        return s;
    };
    std::uint64_t below = 0; // points below the mode's window (bins < b - 2): the plate's own
                             // spread over the neighbouring bins is not "below" it
    for (std::size_t b = 0; b < nb; ++b) {
        if (b >= 3)
            below += hist[b - 3];
        const std::uint64_t m = mass(b);
        const bool local_max =
            (b == 0 || hist[b] >= hist[b - 1]) && (b + 1 == nb || hist[b] >= hist[b + 1]);
        if (local_max && static_cast<double>(m) >= 0.05 * static_cast<double>(n)) {
            if (static_cast<double>(below) > 0.10 * static_cast<double>(n))
                return std::nullopt;
            // A plate ends at the object's walls: the five bins above the mode's window hold
            // few points (≤ 4% of the mode's on generated tactile scans, 32% on a noisy
            // touch-probe raster). Terrain or a warped part rises smoothly from its lowest
            // level instead (99% and 126% on a LiDAR crop and a CMM flatness map): no plate.
            std::uint64_t next = 0;
            for (std::size_t k = b + 3; k < std::min(nb, b + 8); ++k)
                next += hist[k];
            if (static_cast<double>(next) > 0.5 * static_cast<double>(m))
                return std::nullopt;
            const double mode = zmin + (static_cast<double>(b) + 0.5) * h;
            const double level = mode + std::max(4.0 * precision, 1.5 * h);
            std::size_t above = 0;
            const double clear = level + 10.0 * std::max(precision, h);
            for (const auto& p : pts)
                above += p[2] > clear;
            if (static_cast<double>(above) < 0.01 * static_cast<double>(n))
                return std::nullopt;
            return level;
        }
    }
    return std::nullopt;
}

SplitResult split_paths(const std::vector<P3>& pts, const SplitOptions& opt, spdlog::logger* log) {
    SplitResult res;
    const std::size_t n = pts.size();
    SCANPATH_ASSERT(n < std::numeric_limits<std::uint32_t>::max(), "too many points");
    res.inf.assign(n, 0);
    auto& H = res.header;
    H.kind = "paths";

    // --- global statistics (literal SPEC: over all consecutive pairs) ---
    double sum = 0, sum2 = 0, sumz = 0, sumz2 = 0;
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const double l = dist2d(pts[i], pts[i + 1]);
        const double dz = std::fabs(pts[i + 1][2] - pts[i][2]);
        sum += l;
        sum2 += l * l;
        sumz += dz;
        sumz2 += dz * dz;
    }
    const double np = n > 1 ? static_cast<double>(n - 1) : 1.0;
    const double phi = sum / np;
    const double sigma = std::sqrt(std::max(0.0, sum2 / np - phi * phi));
    const double phi_z = sumz / np;
    const double sigma_z = std::sqrt(std::max(0.0, sumz2 / np - phi_z * phi_z));

    double minx = std::numeric_limits<double>::infinity(), maxx = -minx, miny = minx, maxy = -minx;
    for (const auto& p : pts) {
        minx = std::min(minx, p[0]);
        maxx = std::max(maxx, p[0]);
        miny = std::min(miny, p[1]);
        maxy = std::max(maxy, p[1]);
    }
    const double scale = n ? std::hypot(maxx - minx, maxy - miny) : 1.0;
    const double near = phi + sigma; // steps up to this are "probably the same path"

    // --- robust noise estimates (sub-sampled to at most ~1M triples, fixed stride) ---
    const std::size_t stride = std::max<std::size_t>(1, n / 1000000);
    double sigma_xy = 0, precision = 0;
    {
        std::vector<float> off, rz;
        off.reserve(n / stride + 1);
        rz.reserve(n / stride + 1);
        for (std::size_t i = 1; i + 1 < n; i += stride) {
            const P3 &a = pts[i - 1], &b = pts[i], &c = pts[i + 1];
            const double l1 = dist2d(a, b), l2 = dist2d(b, c);
            if (l1 > near || l2 > near)
                continue;
            const double cxv = c[0] - a[0], cyv = c[1] - a[1];
            const double len = std::hypot(cxv, cyv);
            if (len > 0) {
                off.push_back(
                    static_cast<float>(std::fabs(cxv * (b[1] - a[1]) - cyv * (b[0] - a[0])) / len));
                const double t = l1 / (l1 + l2);
                rz.push_back(static_cast<float>(std::fabs(b[2] - (a[2] + t * (c[2] - a[2])))));
            }
        }
        sigma_xy = median_of(off) / kMedAbsToSigma;
        precision = median_of(rz) / kMedAbsToSigma;
    }
    if (opt.sigma_xy)
        sigma_xy = *opt.sigma_xy;
    sigma_xy = std::max(sigma_xy, 1e-12 * scale);
    const bool precision_given = opt.precision.has_value();
    if (precision_given)
        precision = *opt.precision;
    double zrange = 0;
    if (n) {
        double zlo = pts[0][2], zhi = pts[0][2];
        for (const auto& p : pts) {
            zlo = std::min(zlo, p[2]);
            zhi = std::max(zhi, p[2]);
        }
        zrange = zhi - zlo;
    }
    precision = std::max(precision, 1e-9 * std::max(zrange, scale));
    const double tau = opt.tds_epsilon ? 4.0 * *opt.tds_epsilon : opt.tau_factor * precision;

    // --- ∞-points ---
    std::optional<double> z_plate = opt.z_plate;
    if (opt.plate_auto) {
        z_plate = estimate_plate(pts, precision);
        if (!z_plate && log) {
            if (opt.outline == SplitOptions::Outline::Off)
                log->warn("--plate auto: no plate level found (no dominant lowest z level with "
                          "the object above it); no ∞-points");
            else
                log->info("--plate auto: no plate level found; the outline is marked from the "
                          "scan lines instead (depth jumps, gaps, path ends)");
        }
    }
    std::size_t n_inf = 0;
    if (z_plate)
        for (std::size_t i = 0; i < n; ++i) {
            res.inf[i] = pts[i][2] <= *z_plate;
            n_inf += res.inf[i];
        }

    // --- same-path decisions ---
    constexpr double kDeg = M_PI / 180.0;
    const double sin_tol = std::sin(opt.tolerance_deg * kDeg);
    const double lambda = opt.lambda_mm / opt.mm_per_unit;
    const double turn = opt.turn_angle_deg * kDeg;
    const double l_min = 40.0 * sigma_xy; // reference chord long enough to give a direction
    const double resolved = opt.resolve_factor * sigma_xy;
    const int k = std::max(1, opt.reference_points);
    std::vector<std::uint8_t> reason(n ? n - 1 : 0, kJoin);
    std::uint64_t counts[6] = {0, 0, 0, 0, 0, 0};
    // The decision for the step i -> i + 1, given the start s of the current path (s enters
    // only through the reference chord's window [max(s, i - k), i)).
    auto decide = [&](std::size_t i, std::size_t s) -> int {
        const P3& a = pts[i];
        const P3& b = pts[i + 1];
        const double l = dist2d(a, b);
        int r = kJoin;
        if (l > 0) {
            // Reference direction: the chord back to the nearest of the last k points that is
            // at least l_min away (else the farthest of them); when that is not long against the
            // noise (a path start, or steps below the noise on a steep wall), the chord over
            // the following points if it is longer.
            double rx = 0, ry = 0, L = 0;
            bool have = false;
            if (i > s) {
                const std::size_t lo =
                    i >= s + static_cast<std::size_t>(k) ? i - static_cast<std::size_t>(k) : s;
                for (std::size_t j = i; j-- > lo;) {
                    const double d = dist2d(pts[j], a);
                    if (d > L) {
                        rx = a[0] - pts[j][0];
                        ry = a[1] - pts[j][1];
                        L = d;
                        have = true;
                        if (d >= l_min)
                            break;
                    }
                }
            }
            if (!have || L < resolved) {
                const std::size_t hi = std::min(n - 1, i + 1 + static_cast<std::size_t>(k));
                double ax = 0, ay = 0, La = 0;
                for (std::size_t j = i + 2; j <= hi; ++j) {
                    // Do not look across a likely break: a long step or a reversal.
                    const double st = dist2d(pts[j - 1], pts[j]);
                    if (j > i + 2 && st > 2.0 * near)
                        break;
                    if (La > 0 &&
                        ax * (pts[j][0] - pts[j - 1][0]) + ay * (pts[j][1] - pts[j - 1][1]) < 0)
                        break;
                    const double d = dist2d(b, pts[j]);
                    if (d > La) {
                        ax = pts[j][0] - b[0];
                        ay = pts[j][1] - b[1];
                        La = d;
                        if (d >= l_min)
                            break;
                    }
                }
                if (La > L) {
                    rx = ax;
                    ry = ay;
                    L = La;
                    have = true;
                }
            }
            if (!have) {
                r = l <= near ? kJoin : kBreakDistance;
            } else {
                const double dx = b[0] - a[0], dy = b[1] - a[1];
                const double cosa = (rx * dx + ry * dy) / (L * l);
                const double sina = std::fabs(rx * dy - ry * dx) / (L * l);
                const double alpha = std::atan2(sina, cosa);
                const double delta =
                    opt.noise_aware
                        ? std::min(opt.noise_sigmas * M_SQRT2 * sigma_xy * (1.0 / l + 1.0 / L),
                                   M_PI / 4)
                        : 0.0;
                if (l <= phi) {
                    if (opt.break_on_turn && l > resolved && L > resolved && alpha > turn + delta)
                        r = cosa < 0 ? kBreakReversal : kBreakTurn;
                } else if (cosa <= 0) {
                    r = kBreakReversal;
                } else {
                    double rhs;
                    if (l <= near && sigma > 0)
                        rhs = 1.0 - (1.0 - sin_tol) * (l - phi) / sigma;
                    else
                        rhs = sin_tol * std::exp((near - l) / lambda);
                    const double tol = std::asin(std::clamp(rhs, 0.0, 1.0)) + delta;
                    if (alpha > tol)
                        r = kBreakCollinear;
                }
            }
        }
        return r;
    };
    auto log_break = [&](std::size_t i, int r) {
        if (log && log->should_log(spdlog::level::debug))
            log->debug("break before point {} (line of data {}): {}, step {:.6g}", i + 2, i + 2,
                       kReasonName[r], dist2d(pts[i], pts[i + 1]));
    };
    const std::size_t steps = n ? n - 1 : 0;
    const bool debug = log && log->should_log(spdlog::level::debug);
    if (steps < 200000 || debug || std::thread::hardware_concurrency() < 2) {
        std::size_t s = 0; // current path start
        for (std::size_t i = 0; i < steps; ++i) {
            const int r = decide(i, s);
            reason[i] = static_cast<std::uint8_t>(r);
            if (r != kJoin) {
                s = i + 1;
                log_break(i, r);
            }
        }
    } else {
        // Two halves side by side; the second assumes no break within k steps before its
        // first (s = 0). Then from its first step on, with the true s, until its assumption
        // and the truth give the same window: from there on every decision is the same.
        const std::size_t mid = steps / 2;
        run_side_by_side(
            [&] {
                std::size_t s = 0;
                for (std::size_t i = 0; i < mid; ++i) {
                    const int r = decide(i, s);
                    reason[i] = static_cast<std::uint8_t>(r);
                    if (r != kJoin)
                        s = i + 1;
                }
            },
            [&] {
                std::size_t s = 0;
                for (std::size_t i = mid; i < steps; ++i) {
                    const int r = decide(i, s);
                    reason[i] = static_cast<std::uint8_t>(r);
                    if (r != kJoin)
                        s = i + 1;
                }
            });
        std::size_t s = 0; // the true start at mid
        for (std::size_t i = mid; i-- > 0;)
            if (reason[i] != kJoin) {
                s = i + 1;
                break;
            }
        const std::size_t kk = static_cast<std::size_t>(k);
        std::size_t s_assumed = 0; // the second half's start at i
        for (std::size_t i = mid; i < steps; ++i) {
            const bool same_window = s == s_assumed || (s + kk <= i && s_assumed + kk <= i);
            if (same_window)
                break;
            if (reason[i] != kJoin)
                s_assumed = i + 1;
            const int r = decide(i, s);
            reason[i] = static_cast<std::uint8_t>(r);
            if (r != kJoin)
                s = i + 1;
        }
    }

    // --- crossing check ---
    std::uint64_t n_crossings = 0, n_candidates = 0;
    if (opt.crossing_check && n >= 4) {
        std::vector<std::array<double, 2>> xy(n);
        for (std::size_t i = 0; i < n; ++i)
            xy[i] = {pts[i][0] - minx, pts[i][1] - miny};
        // The longest of up to two joined steps on each side of step i (same path), 0 if none.
        auto neighbour_step = [&](std::size_t i) {
            double m = 0;
            for (std::size_t d = 1; d <= 2; ++d) {
                if (i >= d && reason[i - d] == kJoin && (d == 1 || reason[i - 1] == kJoin))
                    m = std::max(m, dist2d(pts[i - d], pts[i - d + 1]));
                if (i + d + 1 < n && reason[i + d - 1] == kJoin &&
                    (d == 1 || reason[i + 1] == kJoin))
                    m = std::max(m, dist2d(pts[i + d], pts[i + d + 1]));
            }
            return m;
        };
        std::vector<geom::Seg> segs;
        segs.reserve(n - 1);
        std::vector<std::uint32_t> query;
        // Provisional path id per point, to skip crossings of nearby edges of one path (a
        // noisy path on a steep wall, with x-y steps below the noise, crosses itself).
        std::vector<std::uint32_t> pid(n, 0);
        for (std::size_t i = 0; i + 1 < n; ++i)
            pid[i + 1] = pid[i] + (reason[i] != kJoin);
        for (std::size_t i = 0; i + 1 < n; ++i) {
            if (reason[i] != kJoin)
                continue;
            const double l = dist2d(pts[i], pts[i + 1]);
            if (l == 0)
                continue;
            if (l > phi && l > kLongFactor * neighbour_step(i))
                query.push_back(static_cast<std::uint32_t>(segs.size()));
            segs.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(i + 1)});
        }
        n_candidates = query.size();
        std::vector<std::uint8_t> remove(segs.size(), 0);
        if (!query.empty()) {
            geom::find_segment_crossings(
                xy, segs, query, [&](std::uint32_t qi, std::uint32_t j, geom::CrossingKind) {
                    const std::uint32_t a0 = segs[qi][0], b0 = segs[j][0];
                    if (pid[a0] == pid[b0] && (a0 > b0 ? a0 - b0 : b0 - a0) <= kSelfCrossingGap)
                        return;
                    ++n_crossings;
                    const auto& A0 = pts[segs[qi][0]];
                    const auto& A1 = pts[segs[qi][1]];
                    const auto& B0 = pts[segs[j][0]];
                    const auto& B1 = pts[segs[j][1]];
                    const double ax = A1[0] - A0[0], ay = A1[1] - A0[1];
                    const double bx = B1[0] - B0[0], by = B1[1] - B0[1];
                    const double den = ax * by - ay * bx;
                    if (den == 0)
                        return; // collinear touch: no single crossing point
                    const double t =
                        std::clamp(((B0[0] - A0[0]) * by - (B0[1] - A0[1]) * bx) / den, 0.0, 1.0);
                    const double u =
                        std::clamp(((B0[0] - A0[0]) * ay - (B0[1] - A0[1]) * ax) / den, 0.0, 1.0);
                    const double za = A0[2] + t * (A1[2] - A0[2]);
                    const double zb = B0[2] + u * (B1[2] - B0[2]);
                    const double la = std::hypot(ax, ay), lb = std::hypot(bx, by);
                    const double zt = (za / la + zb / lb) / (1.0 / la + 1.0 / lb);
                    if (std::fabs(za - zt) > tau)
                        remove[qi] = 1;
                    const double lbp = dist2d(B0, B1);
                    if (lbp > phi && std::fabs(zb - zt) > tau)
                        remove[j] = 1;
                });
        }
        for (std::size_t e = 0; e < segs.size(); ++e)
            if (remove[e])
                reason[segs[e][0]] = kBreakCrossing;
    }

    // --- paths ---
    res.path_start.push_back(0);
    for (std::size_t i = 0; i + 1 < n; ++i) {
        ++counts[reason[i]];
        if (reason[i] != kJoin)
            res.path_start.push_back(static_cast<std::uint32_t>(i + 1));
    }
    if (n == 0)
        res.path_start.clear();
    const std::size_t n_paths = res.path_start.size();
    std::vector<std::uint32_t> lens(n_paths);
    for (std::size_t p = 0; p < n_paths; ++p) {
        const std::size_t e = p + 1 < n_paths ? res.path_start[p + 1] : n;
        lens[p] = static_cast<std::uint32_t>(e - res.path_start[p]);
    }
    // Within-path statistics: what the later stages need (their windows and weights are about
    // the spacing along a path; the all-pairs figures include every carriage return).
    double in_phi = 0, in_sigma = 0, in_phi_z = 0, in_sigma_z = 0;
    {
        double a = 0, a2 = 0, b = 0, b2 = 0;
        std::size_t m = 0;
        for (std::size_t i = 0; i + 1 < n; ++i) {
            if (reason[i] != kJoin)
                continue;
            const double l = dist2d(pts[i], pts[i + 1]);
            const double dz = std::fabs(pts[i + 1][2] - pts[i][2]);
            a += l;
            a2 += l * l;
            b += dz;
            b2 += dz * dz;
            ++m;
        }
        if (m) {
            const double dm = static_cast<double>(m);
            in_phi = a / dm;
            in_sigma = std::sqrt(std::max(0.0, a2 / dm - in_phi * in_phi));
            in_phi_z = b / dm;
            in_sigma_z = std::sqrt(std::max(0.0, b2 / dm - in_phi_z * in_phi_z));
        }
    }
    // median in-path step ("spacing")
    double spacing = 0;
    {
        std::vector<double> st;
        st.reserve(n / stride + 1);
        for (std::size_t i = 0; i + 1 < n; i += stride)
            if (reason[i] == kJoin)
                st.push_back(dist2d(pts[i], pts[i + 1]));
        spacing = median_of(st);
    }
    std::vector<std::uint32_t> sorted = lens;
    std::sort(sorted.begin(), sorted.end());
    auto q = [&](double f) -> std::uint32_t {
        if (sorted.empty())
            return 0;
        return sorted[std::min(
            sorted.size() - 1,
            static_cast<std::size_t>(f * static_cast<double>(sorted.size() - 1) + 0.5))];
    };
    std::size_t singles = 0;
    for (auto v : lens)
        singles += v == 1;

    H.set_stat("points", std::to_string(n));
    H.set_stat("paths", std::to_string(n_paths));
    H.set_stat("phi", in_phi);
    H.set_stat("sigma", in_sigma);
    H.set_stat("phi_z", in_phi_z);
    H.set_stat("sigma_z", in_sigma_z);
    H.set_stat("phi_all", phi);
    H.set_stat("sigma_all", sigma);
    H.set_stat("phi_z_all", phi_z);
    H.set_stat("sigma_z_all", sigma_z);
    H.set_stat("spacing", spacing);
    H.set_stat("sigma_xy", sigma_xy);
    H.set_stat("precision", precision);
    H.set_stat("tau", tau);
    H.set_stat("path_points_min", std::to_string(q(0.0)));
    H.set_stat("path_points_median", std::to_string(q(0.5)));
    H.set_stat("path_points_max", std::to_string(q(1.0)));
    if (z_plate) {
        H.set_stat("z_plate", *z_plate);
        H.set_stat("inf_points", std::to_string(n_inf));
        H.set_stat("inf_fraction", n ? static_cast<double>(n_inf) / static_cast<double>(n) : 0.0);
        H.columns = {"x", "y", "z", "inf"};
    }
    const bool outline = opt.outline == SplitOptions::Outline::On ||
                         (opt.outline == SplitOptions::Outline::Auto &&
                          ((opt.plate_auto && !z_plate) || opt.scanner_frame));
    if (outline && n) {
        res.outline = geom::mark_outline(pts, res.path_start, res.inf, spacing > 0 ? spacing : phi,
                                         precision, opt.outline_opt);
        H.columns = {"x", "y", "z", "inf", "steiner"};
        H.set_stat("outline", std::string("scan"));
        H.set_stat("jump_sigmas", opt.outline_opt.jump_sigmas);
        H.set_stat("jump_slope", opt.outline_opt.jump_slope);
        H.set_stat("jump_local", opt.outline_opt.jump_local);
        H.set_stat("virtual_points", std::to_string(res.outline.points.size()));
        if (log)
            log->info("outline without a plate: {} jumps, {} gaps, {} path ends, {} isolated "
                      "points made ∞-points; {} virtual ∞-points",
                      res.outline.jumps, res.outline.gaps, res.outline.ends, res.outline.isolated,
                      res.outline.points.size());
    }

    auto& R = res.report;
    R["points"] = static_cast<unsigned long long>(n);
    R["paths"] = static_cast<unsigned long long>(n_paths);
    R["phi"] = in_phi;
    R["sigma"] = in_sigma;
    R["phi_z"] = in_phi_z;
    R["sigma_z"] = in_sigma_z;
    R["phi_all"] = phi;
    R["sigma_all"] = sigma;
    R["phi_z_all"] = phi_z;
    R["sigma_z_all"] = sigma_z;
    R["spacing"] = spacing;
    R["sigma_xy"] = sigma_xy;
    R["precision"] = precision;
    R["precision_estimated"] = !precision_given;
    R["tau"] = tau;
    if (z_plate)
        R["z_plate"] = *z_plate;
    else
        R["z_plate"] = nullptr;
    R["inf_points"] = static_cast<unsigned long long>(n_inf);
    R["inf_fraction"] = n ? static_cast<double>(n_inf) / static_cast<double>(n) : 0.0;
    if (outline && n) {
        auto& o = R["outline"];
        o["jumps"] = static_cast<unsigned long long>(res.outline.jumps);
        o["gaps"] = static_cast<unsigned long long>(res.outline.gaps);
        o["path_ends"] = static_cast<unsigned long long>(res.outline.ends);
        o["isolated_points"] = static_cast<unsigned long long>(res.outline.isolated);
        o["virtual_points"] = static_cast<unsigned long long>(res.outline.points.size());
        o["virtual_points_covered"] = static_cast<unsigned long long>(res.outline.covered);
    }
    auto& br = R["breaks"];
    br["distance"] = static_cast<unsigned long long>(counts[kBreakDistance]);
    br["reversal"] = static_cast<unsigned long long>(counts[kBreakReversal]);
    br["not_collinear"] = static_cast<unsigned long long>(counts[kBreakCollinear]);
    br["turn"] = static_cast<unsigned long long>(counts[kBreakTurn]);
    br["crossing"] = static_cast<unsigned long long>(counts[kBreakCrossing]);
    R["crossing_check"]["candidate_edges"] = static_cast<unsigned long long>(n_candidates);
    R["crossing_check"]["crossings"] = static_cast<unsigned long long>(n_crossings);
    auto& pl = R["path_length"];
    pl["min"] = q(0.0);
    pl["p10"] = q(0.1);
    pl["median"] = q(0.5);
    pl["p90"] = q(0.9);
    pl["max"] = q(1.0);
    pl["single_point_paths"] = static_cast<unsigned long long>(singles);

    if (log) {
        log->info("{} points, {} paths; over all pairs phi={:.6g} sigma={:.6g} phi_z={:.6g} "
                  "sigma_z={:.6g}; within paths phi={:.6g} sigma={:.6g} phi_z={:.6g} "
                  "sigma_z={:.6g}",
                  n, n_paths, phi, sigma, phi_z, sigma_z, in_phi, in_sigma, in_phi_z, in_sigma_z);
        log->info("sigma_xy={:.6g} precision={:.6g}{} tau={:.6g}", sigma_xy, precision,
                  precision_given ? "" : " (estimated)", tau);
        if (z_plate)
            log->info("z_plate={:.6g}: {} ∞-points ({:.1f}%)", *z_plate, n_inf,
                      n ? 100.0 * static_cast<double>(n_inf) / static_cast<double>(n) : 0.0);
        log->info("breaks: distance {}, reversal {}, not collinear {}, turn {}, crossing {}",
                  counts[kBreakDistance], counts[kBreakReversal], counts[kBreakCollinear],
                  counts[kBreakTurn], counts[kBreakCrossing]);
    }
    return res;
}

} // namespace scanpath
