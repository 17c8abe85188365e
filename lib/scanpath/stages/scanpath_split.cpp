// scanpath_split.cpp — SPEC §1. Where we go beyond [A] (all documented in --help/docs):
//  * the reference direction is the chord back to the nearest of the last k points that is at
//    least 40 σ_xy away (the last segment on noise-free data); where that chord is shorter
//    than 8 σ_xy (a path start, a steep wall) the chord over the following points (SPEC: "at
//    a path start compare with the following segment instead") — but not when the next step
//    is 1.5 times longer and breaks against the chord back through this one (the chord ahead
//    would start with the carriage return: SPEC's rule deviated from, docs/split.md); a
//    reference still shorter than 8 σ_xy gives no direction, the distance alone decides;
//  * a step longer than φ that turns back against a resolved chord back is not a break when
//    its end point lies within 8 σ_xy of the segment over it and the step over it passes (one
//    point thrown back by the noise, at steps of about 3 σ_xy);
//  * the angular tolerance of (2a)/(2b) is widened by 5·√2·σ_xy·(1/l + 1/L);
//  * a turn of more than --turn-angle (60°) of a step l ≤ φ starts a new path when step and
//    reference are both longer than 8 σ_xy (reversals of zig-zag lines, 90° corners of
//    serpentines whose line step equals the in-line spacing);
//  * the crossing check only removes edges longer than φ and 1.5 times their neighbours
//    (those rule 1 did not vouch for), and skips crossings of one path with itself that the
//    noise explains (fewer than 10 points apart, or the path between them within 8 σ_xy);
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
#include <tuple>
#include <utility>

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
// At most this many points are walked to see whether a self-crossing stays in a noise blob.
constexpr std::uint32_t kBlobWalk = 640;
// The crossing check considers an edge only when it is this much longer than its neighbours; the
// look-ahead takes the next step for the break only when it is this much longer than the step.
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

namespace {

// Mean and standard deviation of the x-y step length and of |Δz| over a set of steps.
struct StepStats {
    double phi = 0, sigma = 0, phi_z = 0, sigma_z = 0;
};

// Adds up step i -> i + 1 into the running sums of StepStats.
struct StepSums {
    double l = 0, l2 = 0, z = 0, z2 = 0;
    std::size_t m = 0;
    void add(const P3& a, const P3& b) {
        const double s = dist2d(a, b);
        const double dz = std::fabs(b[2] - a[2]);
        l += s;
        l2 += s * s;
        z += dz;
        z2 += dz * dz;
        ++m;
    }
    StepStats over(double np) const {
        StepStats st;
        st.phi = l / np;
        st.sigma = std::sqrt(std::max(0.0, l2 / np - st.phi * st.phi));
        st.phi_z = z / np;
        st.sigma_z = std::sqrt(std::max(0.0, z2 / np - st.phi_z * st.phi_z));
        return st;
    }
};

// Global statistics (SPEC §1, literally: over all consecutive pairs, carriage returns included).
StepStats all_pairs_stats(const std::vector<P3>& pts) {
    const std::size_t n = pts.size();
    StepSums s;
    for (std::size_t i = 0; i + 1 < n; ++i)
        s.add(pts[i], pts[i + 1]);
    return s.over(n > 1 ? static_cast<double>(n - 1) : 1.0);
}

// The x-y bounding box's lower corner and diagonal (1 when empty).
struct Extent {
    double minx = 0, miny = 0, scale = 1;
};

Extent xy_extent(const std::vector<P3>& pts) {
    double minx = std::numeric_limits<double>::infinity(), maxx = -minx, miny = minx, maxy = -minx;
    for (const auto& p : pts) {
        minx = std::min(minx, p[0]);
        maxx = std::max(maxx, p[0]);
        miny = std::min(miny, p[1]);
        maxy = std::max(maxy, p[1]);
    }
    return {minx, miny, pts.empty() ? 1.0 : std::hypot(maxx - minx, maxy - miny)};
}

// The z range of the points (0 when empty).
double z_range(const std::vector<P3>& pts) {
    if (pts.empty())
        return 0;
    double zlo = pts[0][2], zhi = pts[0][2];
    for (const auto& p : pts) {
        zlo = std::min(zlo, p[2]);
        zhi = std::max(zhi, p[2]);
    }
    return zhi - zlo;
}

// The noise figures the same-path rule and the later stages use.
struct Noise {
    double sigma_xy = 0, precision = 0, tau = 0;
    bool precision_given = false;
};

// Robust noise estimates from triples of near steps (sub-sampled with a fixed stride): σ_xy
// from the middle point's offset from the chord, the precision from its z residual against the
// chord's interpolated z; each the median absolute value over kMedAbsToSigma.
std::pair<double, double> median_residuals(const std::vector<P3>& pts, double near,
                                           std::size_t stride) {
    const std::size_t n = pts.size();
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
    const double sigma_xy = median_of(off) / kMedAbsToSigma;
    return {sigma_xy, median_of(rz) / kMedAbsToSigma};
}

// σ_xy and the precision (estimated unless given, floored against the scan's size) and τ.
Noise noise_estimates(const std::vector<P3>& pts, const SplitOptions& opt, double near,
                      double scale, std::size_t stride) {
    Noise nz;
    std::tie(nz.sigma_xy, nz.precision) = median_residuals(pts, near, stride);
    if (opt.sigma_xy)
        nz.sigma_xy = *opt.sigma_xy;
    nz.sigma_xy = std::max(nz.sigma_xy, 1e-12 * scale);
    nz.precision_given = opt.precision.has_value();
    if (nz.precision_given)
        nz.precision = *opt.precision;
    nz.precision = std::max(nz.precision, 1e-9 * std::max(z_range(pts), scale));
    nz.tau = opt.tds_epsilon ? 4.0 * *opt.tds_epsilon : opt.tau_factor * nz.precision;
    return nz;
}

// The plate level: given, or estimated (--plate auto), with a note when none is found.
std::optional<double> plate_level(const std::vector<P3>& pts, const SplitOptions& opt,
                                  double precision, spdlog::logger* log) {
    std::optional<double> z_plate = opt.z_plate;
    if (!opt.plate_auto)
        return z_plate;
    z_plate = estimate_plate(pts, precision);
    if (!z_plate && log) {
        if (opt.outline == SplitOptions::Outline::Off)
            log->warn("--plate auto: no plate level found (no dominant lowest z level with "
                      "the object above it); no ∞-points");
        else
            log->info("--plate auto: no plate level found; the outline is marked from the "
                      "scan lines instead (depth jumps, gaps, path ends)");
    }
    return z_plate;
}

// ∞-points: every point at or below the plate level; returns their number.
std::size_t mark_inf_points(const std::vector<P3>& pts, std::optional<double> z_plate,
                            std::vector<std::uint8_t>& inf) {
    std::size_t n_inf = 0;
    if (z_plate)
        for (std::size_t i = 0; i < pts.size(); ++i) {
            inf[i] = pts[i][2] <= *z_plate;
            n_inf += inf[i];
        }
    return n_inf;
}

// A reference direction (rx, ry) of length L; have = false when there is none.
struct Reference {
    double rx = 0, ry = 0, L = 0;
    bool have = false;
};

// The same-path rule (SPEC §1 (1), (2a), (2b), with the turn and noise widening above): the
// decision for the step i -> i + 1, given the start s of the current path (s enters only
// through the reference chord's window [max(s, i - k), i)).
class SamePathRule {
public:
    SamePathRule(const std::vector<P3>& pts, const SplitOptions& opt, const StepStats& all,
                 double sigma_xy)
        : pts_(pts), opt_(opt), n_(pts.size()), phi_(all.phi), sigma_(all.sigma),
          near_(all.phi + all.sigma), sigma_xy_(sigma_xy),
          sin_tol_(std::sin(opt.tolerance_deg * kDeg)), lambda_(opt.lambda_mm / opt.mm_per_unit),
          turn_(opt.turn_angle_deg * kDeg), l_min_(40.0 * sigma_xy),
          resolved_(opt.resolve_factor * sigma_xy), k_(std::max(1, opt.reference_points)) {}

    int window() const { return k_; }

    int decide(std::size_t i, std::size_t s) const {
        const P3& a = pts_[i];
        const P3& b = pts_[i + 1];
        const double l = dist2d(a, b);
        if (!(l > 0))
            return kJoin;
        // Reference direction: the chord back to the nearest of the last k points that is at
        // least l_min away (else the farthest of them); when that is not long against the noise
        // (a path start, or steps below the noise on a steep wall), the chord over the
        // following points if it is longer — unless the step after this one is the next
        // break, so that chord would look across it. A chord that is still not long against
        // the noise gives no direction: only the distance decides.
        Reference ref = i > s ? reference_back(i, s) : Reference{};
        const bool back = ref.have && ref.L >= resolved_;
        // (--literal: neither exception, the paper's rule with the chords.)
        if (!back) {
            if (opt_.noise_aware && next_step_breaks(i, s, l))
                ref = Reference{};
            else if (const Reference ahead = reference_ahead(i); ahead.L > ref.L)
                ref = ahead;
        }
        if (!ref.have || (opt_.noise_aware && ref.L < resolved_))
            return l <= near_ ? kJoin : kBreakDistance;
        const int r = classify(a, b, l, ref);
        if (r == kBreakReversal && l > phi_ && back && stray_point(i, ref))
            return kJoin;
        return r;
    }

private:
    static constexpr double kDeg = M_PI / 180.0;

    // The chord back from point i to the nearest of the window's points at least l_min away.
    Reference reference_back(std::size_t i, std::size_t s) const {
        const P3& a = pts_[i];
        const std::size_t k = static_cast<std::size_t>(k_);
        const std::size_t lo = i >= s + k ? i - k : s;
        Reference ref;
        for (std::size_t j = i; j-- > lo;) {
            const double d = dist2d(pts_[j], a);
            if (d > ref.L) {
                ref = {a[0] - pts_[j][0], a[1] - pts_[j][1], d, true};
                if (d >= l_min_)
                    break;
            }
        }
        return ref;
    }

    // Whether the step i + 1 -> i + 2 is the next break: kLongFactor times longer than step i
    // (length l) and breaking against the chord back through point i + 1, step i taken as
    // joined (of two steps of about one length, neither is singled out). A path
    // that ends on a steep wall (x-y steps below the noise) with one step onto the plate, or a
    // short line at a corner of an oblique scan, has no resolved chord back at its last
    // steps; the chord ahead then starts with the carriage return, and judged against it the
    // last in-line step would look like a reversal.
    bool next_step_breaks(std::size_t i, std::size_t s, double l) const {
        if (i + 2 >= n_)
            return false;
        const P3& b = pts_[i + 1];
        const P3& c = pts_[i + 2];
        const double lc = dist2d(b, c);
        if (!(lc > kLongFactor * l))
            return false;
        const Reference back = reference_back(i + 1, s);
        if (!back.have || back.L < resolved_)
            return false;
        return classify(b, c, lc, back) != kJoin;
    }

    // Whether point i + 1, reached by a step backwards, is one point thrown off by the noise:
    // it lies within 8 σ_xy of the segment from point i to point i + 2, and that step passes
    // the rule against the same chord back (the path went on as if point i + 1 were not
    // there). With x-y noise of a third of the spacing, one step in some thousands turns
    // back by chance.
    bool stray_point(std::size_t i, const Reference& ref) const {
        if (!opt_.noise_aware || i + 2 >= n_)
            return false;
        const P3 &a = pts_[i], &b = pts_[i + 1], &c = pts_[i + 2];
        const double lc = dist2d(a, c);
        if (!(lc > 0) || segment_distance(b, a, c) > resolved_)
            return false;
        return classify(a, c, lc, ref) == kJoin;
    }

    // The x-y distance of p from the segment a-c (a != c).
    static double segment_distance(const P3& p, const P3& a, const P3& c) {
        const double ux = c[0] - a[0], uy = c[1] - a[1];
        const double t =
            std::clamp(((p[0] - a[0]) * ux + (p[1] - a[1]) * uy) / (ux * ux + uy * uy), 0.0, 1.0);
        return std::hypot(p[0] - a[0] - t * ux, p[1] - a[1] - t * uy);
    }

    // The chord forward from point i + 1 over the following points, not across a likely
    // break (a long step or a reversal).
    Reference reference_ahead(std::size_t i) const {
        const P3& b = pts_[i + 1];
        const std::size_t hi = std::min(n_ - 1, i + 1 + static_cast<std::size_t>(k_));
        Reference ref;
        for (std::size_t j = i + 2; j <= hi; ++j) {
            const double st = dist2d(pts_[j - 1], pts_[j]);
            if (j > i + 2 && st > 2.0 * near_)
                break;
            if (ref.L > 0 &&
                ref.rx * (pts_[j][0] - pts_[j - 1][0]) + ref.ry * (pts_[j][1] - pts_[j - 1][1]) < 0)
                break;
            const double d = dist2d(b, pts_[j]);
            if (d > ref.L) {
                ref = {pts_[j][0] - b[0], pts_[j][1] - b[1], d, true};
                if (d >= l_min_)
                    break;
            }
        }
        return ref;
    }

    // Rules (1) turn, (2a) reversal and (2b) collinearity for the step a -> b of length l.
    int classify(const P3& a, const P3& b, double l, const Reference& ref) const {
        const double rx = ref.rx, ry = ref.ry, L = ref.L;
        const double dx = b[0] - a[0], dy = b[1] - a[1];
        const double cosa = (rx * dx + ry * dy) / (L * l);
        const double sina = std::fabs(rx * dy - ry * dx) / (L * l);
        const double alpha = std::atan2(sina, cosa);
        const double delta =
            opt_.noise_aware
                ? std::min(opt_.noise_sigmas * M_SQRT2 * sigma_xy_ * (1.0 / l + 1.0 / L), M_PI / 4)
                : 0.0;
        if (l <= phi_) {
            if (opt_.break_on_turn && l > resolved_ && L > resolved_ && alpha > turn_ + delta)
                return cosa < 0 ? kBreakReversal : kBreakTurn;
            return kJoin;
        }
        if (cosa <= 0)
            return kBreakReversal;
        double rhs;
        if (l <= near_ && sigma_ > 0)
            rhs = 1.0 - (1.0 - sin_tol_) * (l - phi_) / sigma_;
        else
            rhs = sin_tol_ * std::exp((near_ - l) / lambda_);
        const double tol = std::asin(std::clamp(rhs, 0.0, 1.0)) + delta;
        return alpha > tol ? kBreakCollinear : kJoin;
    }

    const std::vector<P3>& pts_;
    const SplitOptions& opt_;
    const std::size_t n_;
    const double phi_, sigma_, near_, sigma_xy_, sin_tol_, lambda_, turn_, l_min_, resolved_;
    const int k_;
};

// Decides the steps [from, to) in order, the path start at `from` taken to be s; returns the
// start after the last step.
std::size_t decide_run(const SamePathRule& rule, std::size_t from, std::size_t to, std::size_t s,
                       std::vector<std::uint8_t>& reason) {
    for (std::size_t i = from; i < to; ++i) {
        const int r = rule.decide(i, s);
        reason[i] = static_cast<std::uint8_t>(r);
        if (r != kJoin)
            s = i + 1;
    }
    return s;
}

// One pass over all steps, with each break in the debug log.
void decide_serial(const std::vector<P3>& pts, const SamePathRule& rule,
                   std::vector<std::uint8_t>& reason, spdlog::logger* log) {
    const bool debug = log && log->should_log(spdlog::level::debug);
    std::size_t s = 0; // current path start
    for (std::size_t i = 0; i < reason.size(); ++i) {
        const int r = rule.decide(i, s);
        reason[i] = static_cast<std::uint8_t>(r);
        if (r == kJoin)
            continue;
        s = i + 1;
        if (debug)
            log->debug("break before point {} (line of data {}): {}, step {:.6g}", i + 2, i + 2,
                       kReasonName[r], dist2d(pts[i], pts[i + 1]));
    }
}

// Two halves side by side; the second assumes no break within k steps before its first
// (s = 0). Then from its first step on, with the true s, until its assumption and the truth
// give the same window: from there on every decision is the same as the serial pass's.
void decide_two_halves(const SamePathRule& rule, std::vector<std::uint8_t>& reason) {
    const std::size_t steps = reason.size();
    const std::size_t mid = steps / 2;
    run_side_by_side([&] { decide_run(rule, 0, mid, 0, reason); },
                     [&] { decide_run(rule, mid, steps, 0, reason); });
    std::size_t s = 0; // the true start at mid
    for (std::size_t i = mid; i-- > 0;)
        if (reason[i] != kJoin) {
            s = i + 1;
            break;
        }
    const std::size_t kk = static_cast<std::size_t>(rule.window());
    std::size_t s_assumed = 0; // the second half's start at i
    for (std::size_t i = mid; i < steps; ++i) {
        const bool same_window = s == s_assumed || (s + kk <= i && s_assumed + kk <= i);
        if (same_window)
            break;
        if (reason[i] != kJoin)
            s_assumed = i + 1;
        const int r = rule.decide(i, s);
        reason[i] = static_cast<std::uint8_t>(r);
        if (r != kJoin)
            s = i + 1;
    }
}

// The same-path decision of every step: the break reason per step (kJoin when joined).
std::vector<std::uint8_t> same_path_decisions(const std::vector<P3>& pts, const SamePathRule& rule,
                                              spdlog::logger* log) {
    const std::size_t n = pts.size();
    std::vector<std::uint8_t> reason(n ? n - 1 : 0, kJoin);
    const bool debug = log && log->should_log(spdlog::level::debug);
    if (reason.size() < 200000 || debug || std::thread::hardware_concurrency() < 2)
        decide_serial(pts, rule, reason, log);
    else
        decide_two_halves(rule, reason);
    return reason;
}

struct CrossingCounts {
    std::uint64_t crossings = 0, candidates = 0;
};

// The longest of up to two joined steps on each side of step i (same path), 0 if none.
double neighbour_step(const std::vector<P3>& pts, const std::vector<std::uint8_t>& reason,
                      std::size_t i) {
    const std::size_t n = pts.size();
    double m = 0;
    for (std::size_t d = 1; d <= 2; ++d) {
        if (i >= d && reason[i - d] == kJoin && (d == 1 || reason[i - 1] == kJoin))
            m = std::max(m, dist2d(pts[i - d], pts[i - d + 1]));
        if (i + d + 1 < n && reason[i + d - 1] == kJoin && (d == 1 || reason[i + 1] == kJoin))
            m = std::max(m, dist2d(pts[i + d], pts[i + d + 1]));
    }
    return m;
}

// Where the x-y crossing of A0A1 and B0B1 gives the two edges z values more than τ apart
// from their length-weighted mean: remove_a / remove_b (the latter only for an edge longer
// than φ, which rule 1 did not vouch for).
void crossing_z_test(const P3& A0, const P3& A1, const P3& B0, const P3& B1, double phi, double tau,
                     std::uint8_t& remove_a, std::uint8_t& remove_b) {
    const double ax = A1[0] - A0[0], ay = A1[1] - A0[1];
    const double bx = B1[0] - B0[0], by = B1[1] - B0[1];
    const double den = ax * by - ay * bx;
    if (den == 0)
        return; // collinear touch: no single crossing point
    const double t = std::clamp(((B0[0] - A0[0]) * by - (B0[1] - A0[1]) * bx) / den, 0.0, 1.0);
    const double u = std::clamp(((B0[0] - A0[0]) * ay - (B0[1] - A0[1]) * ax) / den, 0.0, 1.0);
    const double za = A0[2] + t * (A1[2] - A0[2]);
    const double zb = B0[2] + u * (B1[2] - B0[2]);
    const double la = std::hypot(ax, ay), lb = std::hypot(bx, by);
    const double zt = (za / la + zb / lb) / (1.0 / la + 1.0 / lb);
    if (std::fabs(za - zt) > tau)
        remove_a = 1;
    const double lbp = dist2d(B0, B1);
    if (lbp > phi && std::fabs(zb - zt) > tau)
        remove_b = 1;
}

// Whether the crossing of the edges starting at points a0 and b0 is noise on one path: both on
// the same provisional path, and either fewer than kSelfCrossingGap points apart or the path
// between them (points lo + 1 .. hi) stays within `blob` (x-y) of point lo + 1. A noisy path
// climbing a steep wall advances less in x-y than the noise for many points and crosses
// itself, the step onto the wall's foot included.
bool noise_self_crossing(const std::vector<P3>& pts, const std::vector<std::uint32_t>& pid,
                         std::uint32_t a0, std::uint32_t b0, double blob) {
    if (pid[a0] != pid[b0])
        return false;
    const std::uint32_t lo = std::min(a0, b0), hi = std::max(a0, b0);
    if (hi - lo <= kSelfCrossingGap)
        return true;
    if (hi - lo > kBlobWalk)
        return false;
    const P3& c = pts[lo + 1];
    for (std::uint32_t j = lo + 2; j <= hi; ++j)
        if (dist2d(c, pts[j]) > blob)
            return false;
    return true;
}

// The crossing check: joined edges longer than φ and than their neighbours that cross another
// joined edge at a z more than τ away are cut (reason kBreakCrossing); self-crossings that the
// noise explains (noise_self_crossing, blob radius `blob`) are not tested.
CrossingCounts crossing_check(const std::vector<P3>& pts, const Extent& ext, double phi, double tau,
                              double blob, std::vector<std::uint8_t>& reason) {
    const std::size_t n = pts.size();
    CrossingCounts cc;
    std::vector<std::array<double, 2>> xy(n);
    for (std::size_t i = 0; i < n; ++i)
        xy[i] = {pts[i][0] - ext.minx, pts[i][1] - ext.miny};
    std::vector<geom::Seg> segs;
    segs.reserve(n - 1);
    std::vector<std::uint32_t> query;
    // Provisional path id per point, to skip crossings of nearby edges of one path (a noisy
    // path on a steep wall, with x-y steps below the noise, crosses itself).
    std::vector<std::uint32_t> pid(n, 0);
    for (std::size_t i = 0; i + 1 < n; ++i)
        pid[i + 1] = pid[i] + (reason[i] != kJoin);
    for (std::size_t i = 0; i + 1 < n; ++i) {
        if (reason[i] != kJoin)
            continue;
        const double l = dist2d(pts[i], pts[i + 1]);
        if (l == 0)
            continue;
        if (l > phi && l > kLongFactor * neighbour_step(pts, reason, i))
            query.push_back(static_cast<std::uint32_t>(segs.size()));
        segs.push_back({static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(i + 1)});
    }
    cc.candidates = query.size();
    std::vector<std::uint8_t> remove(segs.size(), 0);
    if (!query.empty())
        geom::find_segment_crossings(
            xy, segs, query, [&](std::uint32_t qi, std::uint32_t j, geom::CrossingKind) {
                if (noise_self_crossing(pts, pid, segs[qi][0], segs[j][0], blob))
                    return;
                ++cc.crossings;
                crossing_z_test(pts[segs[qi][0]], pts[segs[qi][1]], pts[segs[j][0]],
                                pts[segs[j][1]], phi, tau, remove[qi], remove[j]);
            });
    for (std::size_t e = 0; e < segs.size(); ++e)
        if (remove[e])
            reason[segs[e][0]] = kBreakCrossing;
    return cc;
}

// Path starts from the break reasons; counts[r] = the number of steps with reason r.
std::vector<std::uint32_t> path_starts(std::size_t n, const std::vector<std::uint8_t>& reason,
                                       std::uint64_t (&counts)[6]) {
    std::vector<std::uint32_t> start{0};
    for (std::size_t i = 0; i + 1 < n; ++i) {
        ++counts[reason[i]];
        if (reason[i] != kJoin)
            start.push_back(static_cast<std::uint32_t>(i + 1));
    }
    if (n == 0)
        start.clear();
    return start;
}

// Within-path statistics: what the later stages need (their windows and weights are about the
// spacing along a path; the all-pairs figures include every carriage return).
StepStats within_path_stats(const std::vector<P3>& pts, const std::vector<std::uint8_t>& reason) {
    StepSums s;
    for (std::size_t i = 0; i + 1 < pts.size(); ++i)
        if (reason[i] == kJoin)
            s.add(pts[i], pts[i + 1]);
    return s.m ? s.over(static_cast<double>(s.m)) : StepStats{};
}

// The median in-path step ("spacing"), sub-sampled with the noise estimates' stride.
double median_spacing(const std::vector<P3>& pts, const std::vector<std::uint8_t>& reason,
                      std::size_t stride) {
    const std::size_t n = pts.size();
    std::vector<double> st;
    st.reserve(n / stride + 1);
    for (std::size_t i = 0; i + 1 < n; i += stride)
        if (reason[i] == kJoin)
            st.push_back(dist2d(pts[i], pts[i + 1]));
    return median_of(st);
}

// Quantiles of the number of points per path.
class PathLengths {
public:
    explicit PathLengths(const std::vector<std::uint32_t>& start, std::size_t n) {
        const std::size_t n_paths = start.size();
        sorted_.resize(n_paths);
        for (std::size_t p = 0; p < n_paths; ++p) {
            const std::size_t e = p + 1 < n_paths ? start[p + 1] : n;
            sorted_[p] = static_cast<std::uint32_t>(e - start[p]);
            singles_ += sorted_[p] == 1;
        }
        std::sort(sorted_.begin(), sorted_.end());
    }
    std::uint32_t q(double f) const {
        if (sorted_.empty())
            return 0;
        return sorted_[std::min(
            sorted_.size() - 1,
            static_cast<std::size_t>(f * static_cast<double>(sorted_.size() - 1) + 0.5))];
    }
    std::size_t singles() const { return singles_; }

private:
    std::vector<std::uint32_t> sorted_;
    std::size_t singles_ = 0;
};

// Everything split_paths measured, for the header, the report and the log.
struct SplitFigures {
    std::size_t n = 0, n_paths = 0, n_inf = 0;
    StepStats all, in;
    double spacing = 0;
    Noise noise;
    std::optional<double> z_plate;
    std::uint64_t counts[6] = {0, 0, 0, 0, 0, 0};
    CrossingCounts crossing;
    bool outline = false;
    double inf_fraction() const {
        return n ? static_cast<double>(n_inf) / static_cast<double>(n) : 0.0;
    }
};

// The header's stats (docs/formats.md, the path stream) and columns.
void write_header(StreamHeader& H, const SplitFigures& f, const PathLengths& lens) {
    H.kind = "paths";
    H.set_stat("points", std::to_string(f.n));
    H.set_stat("paths", std::to_string(f.n_paths));
    H.set_stat("phi", f.in.phi);
    H.set_stat("sigma", f.in.sigma);
    H.set_stat("phi_z", f.in.phi_z);
    H.set_stat("sigma_z", f.in.sigma_z);
    H.set_stat("phi_all", f.all.phi);
    H.set_stat("sigma_all", f.all.sigma);
    H.set_stat("phi_z_all", f.all.phi_z);
    H.set_stat("sigma_z_all", f.all.sigma_z);
    H.set_stat("spacing", f.spacing);
    H.set_stat("sigma_xy", f.noise.sigma_xy);
    H.set_stat("precision", f.noise.precision);
    H.set_stat("tau", f.noise.tau);
    H.set_stat("path_points_min", std::to_string(lens.q(0.0)));
    H.set_stat("path_points_median", std::to_string(lens.q(0.5)));
    H.set_stat("path_points_max", std::to_string(lens.q(1.0)));
    if (f.z_plate) {
        H.set_stat("z_plate", *f.z_plate);
        H.set_stat("inf_points", std::to_string(f.n_inf));
        H.set_stat("inf_fraction", f.inf_fraction());
        H.columns = {"x", "y", "z", "inf"};
    }
}

// The outline without a plate (geom/scan_outline.hpp): virtual ∞-points, the header's
// steiner column and stats.
void outline_step(const std::vector<P3>& pts, const SplitOptions& opt, const SplitFigures& f,
                  SplitResult& res, spdlog::logger* log) {
    res.outline =
        geom::mark_outline(pts, res.path_start, res.inf, f.spacing > 0 ? f.spacing : f.all.phi,
                           f.noise.precision, opt.outline_opt);
    auto& H = res.header;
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

// The report's figures and noise (JSON, --report).
void report_figures(io::Json& R, const SplitFigures& f) {
    using ull = unsigned long long;
    R["points"] = static_cast<ull>(f.n);
    R["paths"] = static_cast<ull>(f.n_paths);
    R["phi"] = f.in.phi;
    R["sigma"] = f.in.sigma;
    R["phi_z"] = f.in.phi_z;
    R["sigma_z"] = f.in.sigma_z;
    R["phi_all"] = f.all.phi;
    R["sigma_all"] = f.all.sigma;
    R["phi_z_all"] = f.all.phi_z;
    R["sigma_z_all"] = f.all.sigma_z;
    R["spacing"] = f.spacing;
    R["sigma_xy"] = f.noise.sigma_xy;
    R["precision"] = f.noise.precision;
    R["precision_estimated"] = !f.noise.precision_given;
    R["tau"] = f.noise.tau;
    if (f.z_plate)
        R["z_plate"] = *f.z_plate;
    else
        R["z_plate"] = nullptr;
    R["inf_points"] = static_cast<ull>(f.n_inf);
    R["inf_fraction"] = f.inf_fraction();
}

// The report's outline, break and path-length counts.
void report_counts(io::Json& R, const SplitFigures& f, const geom::OutlineMarks& ol,
                   const PathLengths& lens) {
    using ull = unsigned long long;
    if (f.outline && f.n) {
        auto& o = R["outline"];
        o["jumps"] = static_cast<ull>(ol.jumps);
        o["gaps"] = static_cast<ull>(ol.gaps);
        o["path_ends"] = static_cast<ull>(ol.ends);
        o["isolated_points"] = static_cast<ull>(ol.isolated);
        o["virtual_points"] = static_cast<ull>(ol.points.size());
        o["virtual_points_covered"] = static_cast<ull>(ol.covered);
    }
    auto& br = R["breaks"];
    br["distance"] = static_cast<ull>(f.counts[kBreakDistance]);
    br["reversal"] = static_cast<ull>(f.counts[kBreakReversal]);
    br["not_collinear"] = static_cast<ull>(f.counts[kBreakCollinear]);
    br["turn"] = static_cast<ull>(f.counts[kBreakTurn]);
    br["crossing"] = static_cast<ull>(f.counts[kBreakCrossing]);
    R["crossing_check"]["candidate_edges"] = static_cast<ull>(f.crossing.candidates);
    R["crossing_check"]["crossings"] = static_cast<ull>(f.crossing.crossings);
    auto& pl = R["path_length"];
    pl["min"] = lens.q(0.0);
    pl["p10"] = lens.q(0.1);
    pl["median"] = lens.q(0.5);
    pl["p90"] = lens.q(0.9);
    pl["max"] = lens.q(1.0);
    pl["single_point_paths"] = static_cast<ull>(lens.singles());
}

// The summary in the info log.
void log_summary(spdlog::logger& log, const SplitFigures& f) {
    const StepStats &a = f.all, &w = f.in;
    log.info("{} points, {} paths; over all pairs phi={:.6g} sigma={:.6g} phi_z={:.6g} "
             "sigma_z={:.6g}; within paths phi={:.6g} sigma={:.6g} phi_z={:.6g} "
             "sigma_z={:.6g}",
             f.n, f.n_paths, a.phi, a.sigma, a.phi_z, a.sigma_z, w.phi, w.sigma, w.phi_z,
             w.sigma_z);
    log.info("sigma_xy={:.6g} precision={:.6g}{} tau={:.6g}", f.noise.sigma_xy, f.noise.precision,
             f.noise.precision_given ? "" : " (estimated)", f.noise.tau);
    if (f.z_plate)
        log.info("z_plate={:.6g}: {} ∞-points ({:.1f}%)", *f.z_plate, f.n_inf,
                 f.n ? 100.0 * static_cast<double>(f.n_inf) / static_cast<double>(f.n) : 0.0);
    log.info("breaks: distance {}, reversal {}, not collinear {}, turn {}, crossing {}",
             f.counts[kBreakDistance], f.counts[kBreakReversal], f.counts[kBreakCollinear],
             f.counts[kBreakTurn], f.counts[kBreakCrossing]);
}

} // namespace

SplitResult split_paths(const std::vector<P3>& pts, const SplitOptions& opt, spdlog::logger* log) {
    SplitResult res;
    SplitFigures f;
    f.n = pts.size();
    SCANPATH_ASSERT(f.n < std::numeric_limits<std::uint32_t>::max(), "too many points");
    res.inf.assign(f.n, 0);
    f.all = all_pairs_stats(pts);
    const Extent ext = xy_extent(pts);
    const std::size_t stride = std::max<std::size_t>(1, f.n / 1000000);
    f.noise = noise_estimates(pts, opt, f.all.phi + f.all.sigma, ext.scale, stride);
    f.z_plate = plate_level(pts, opt, f.noise.precision, log);
    f.n_inf = mark_inf_points(pts, f.z_plate, res.inf);
    std::vector<std::uint8_t> reason =
        same_path_decisions(pts, SamePathRule(pts, opt, f.all, f.noise.sigma_xy), log);
    if (opt.crossing_check && f.n >= 4)
        f.crossing =
            crossing_check(pts, ext, f.all.phi, f.noise.tau,
                           opt.noise_aware ? opt.resolve_factor * f.noise.sigma_xy : 0.0, reason);
    res.path_start = path_starts(f.n, reason, f.counts);
    f.n_paths = res.path_start.size();
    f.in = within_path_stats(pts, reason);
    f.spacing = median_spacing(pts, reason, stride);
    const PathLengths lens(res.path_start, f.n);
    write_header(res.header, f, lens);
    f.outline = opt.outline == SplitOptions::Outline::On ||
                (opt.outline == SplitOptions::Outline::Auto &&
                 ((opt.plate_auto && !f.z_plate) || opt.scanner_frame));
    if (f.outline && f.n)
        outline_step(pts, opt, f, res, log);
    report_figures(res.report, f);
    report_counts(res.report, f, res.outline, lens);
    if (log)
        log_summary(*log, f);
    return res;
}

} // namespace scanpath
