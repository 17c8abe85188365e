// Acceptance 2 of issue 4: bend-detect on generated scans (synth::generate_scan) with true
// crease curves. Paths are the true scan lines (the splitter is tested elsewhere), ∞-points
// from the truth, statistics φ, σ, φ_z, σ_z over the within-path steps of the raw scan.
//   - every place where a path crosses a true crease (in plan) should get a feature point of
//     the crease's kind within two sample spacings (3D) of the crossing: ≥ 95%;
//   - on the smooth parts (the piston's bowl, the torus surface) ≤ 2% of points are marked.
// Crossings a profile cannot show are not counted, and reported: grazing ones (the path runs
// within 20° of the crease in plan, so the profile turns by a fraction of the crease angle),
// ones within 3 spacings of a path end, and ones within 3 spacings of a crossing of another
// crease on the same path (too close to tell apart at this sampling). Repeated crossings of one
// crease within 3 spacings (a noisy path wobbling across it) count as one place.
#include "scanpath/geom/bend_selection.hpp"
#include "scanpath/geom/profile_stats.hpp"
#include "scanpath/stages/bend_detect.hpp"
#include "scanpath/stages/path_filter.hpp"
#include "scanpath/synth/synth.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <sstream>

using namespace scanpath;
using namespace scanpath::geom;
namespace sy = scanpath::synth;

namespace {

struct Seg {
    std::array<double, 3> a, b;
    int kind;
    int curve;
};

// uniform grid over the crease segments in plan
class SegGrid {
public:
    SegGrid(const std::vector<sy::Curve>& curves, double cell) : cell_(cell) {
        for (std::size_t c = 0; c < curves.size(); ++c) {
            const auto& cv = curves[c];
            const std::size_t n = cv.pts.size();
            for (std::size_t i = 0; i + 1 < n + (cv.closed ? 1 : 0); ++i) {
                Seg s{cv.pts[i], cv.pts[(i + 1) % n], cv.kind, static_cast<int>(c)};
                const std::size_t id = segs_.size();
                segs_.push_back(s);
                for (long gx = key(std::min(s.a[0], s.b[0])); gx <= key(std::max(s.a[0], s.b[0]));
                     ++gx)
                    for (long gy = key(std::min(s.a[1], s.b[1]));
                         gy <= key(std::max(s.a[1], s.b[1])); ++gy)
                        cells_[{gx, gy}].push_back(id);
            }
        }
    }
    long key(double v) const { return static_cast<long>(std::floor(v / cell_)); }
    // segments whose cells meet the box
    void query(double x0, double y0, double x1, double y1, std::vector<std::size_t>& out) const {
        out.clear();
        for (long gx = key(x0); gx <= key(x1); ++gx)
            for (long gy = key(y0); gy <= key(y1); ++gy) {
                auto it = cells_.find({gx, gy});
                if (it != cells_.end())
                    out.insert(out.end(), it->second.begin(), it->second.end());
            }
        std::sort(out.begin(), out.end());
        out.erase(std::unique(out.begin(), out.end()), out.end());
    }
    const Seg& seg(std::size_t i) const { return segs_[i]; }

private:
    double cell_;
    std::vector<Seg> segs_;
    std::map<std::pair<long, long>, std::vector<std::size_t>> cells_;
};

double dist3_point_seg(const std::array<double, 3>& p, const Seg& s) {
    double d[3], e[3];
    double dd = 0, t = 0;
    for (int k = 0; k < 3; ++k) {
        d[k] = s.b[k] - s.a[k];
        e[k] = p[k] - s.a[k];
        dd += d[k] * d[k];
        t += d[k] * e[k];
    }
    t = dd > 0 ? std::clamp(t / dd, 0.0, 1.0) : 0.0;
    double r = 0;
    for (int k = 0; k < 3; ++k)
        r += (e[k] - t * d[k]) * (e[k] - t * d[k]);
    return std::sqrt(r);
}

struct Eval {
    int crossings = 0, counted = 0, detected = 0, wrong_kind = 0;
    int grazing = 0, near_end = 0, crowded = 0;
    int smooth = 0, smooth_marked = 0;       // the object's named smooth part
    int elsewhere = 0, elsewhere_marked = 0; // all surface points ≥ margin from creases
    std::string missed;
};

Eval evaluate(sy::Object obj, sy::Strategy strat, double noise, std::uint64_t seed = 1) {
    sy::ScanSpec spec;
    spec.object = obj;
    spec.strategy = strat;
    spec.spacing = 0.25;
    spec.line_spacing = 1.0;
    spec.noise_xy = noise;
    spec.noise_z = noise;
    spec.seed = seed;
    const sy::Scan scan = sy::generate_scan(spec);
    const double sp = scan.spacing;

    // true paths
    std::vector<Path> paths;
    for (std::size_t i = 0; i < scan.points.size(); ++i) {
        if (i == 0 || scan.path_id[i] != scan.path_id[i - 1])
            paths.emplace_back();
        PathPoint q;
        q.x = scan.points[i][0];
        q.y = scan.points[i][1];
        q.z = scan.points[i][2];
        q.inf = scan.inf[i] != 0;
        paths.back().points.push_back(q);
    }
    ProfileStatsAccumulator acc;
    for (const auto& p : paths)
        acc.add_path(p.points);
    const ProfileStats st = acc.result();
    if (noise > 0) {
        const PathFilterParams fp = make_path_filter_params(PathFilterOptions{}, st);
        PathFilterScratch s;
        for (auto& p : paths)
            filter_path(p, fp, s);
    }
    const BendParams bp = make_bend_params(BendDetectOptions{}, st);
    BendValuations vals;
    for (auto& p : paths)
        detect_bends(p.points, bp, vals);

    const SegGrid grid(scan.creases, 2.0);
    Eval ev;
    std::ostringstream miss;
    std::vector<std::size_t> cand;
    for (const auto& path : paths) {
        const auto& P = path.points;
        // crossings along this path: (point index of the segment start, t, segment)
        struct X {
            std::size_t i;
            double w; // arc position (3D) along the path
            std::array<double, 3> at;
            int kind;
            double plan_angle_deg;
            int curve;
        };
        std::vector<X> xs;
        double w3 = 0;
        for (std::size_t i = 0; i + 1 < P.size(); ++i) {
            const auto &a = P[i], &b = P[i + 1];
            const double seg3 = std::sqrt((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y) +
                                          (b.z - a.z) * (b.z - a.z));
            grid.query(std::min(a.x, b.x), std::min(a.y, b.y), std::max(a.x, b.x),
                       std::max(a.y, b.y), cand);
            for (std::size_t id : cand) {
                const Seg& s = grid.seg(id);
                const double rx = b.x - a.x, ry = b.y - a.y;
                const double sx = s.b[0] - s.a[0], sy2 = s.b[1] - s.a[1];
                const double den = rx * sy2 - ry * sx;
                if (den == 0)
                    continue;
                const double qx = s.a[0] - a.x, qy = s.a[1] - a.y;
                const double t = (qx * sy2 - qy * sx) / den;
                const double u = (qx * ry - qy * rx) / den;
                if (t < 0 || t >= 1 || u < 0 || u >= 1)
                    continue;
                const double ang =
                    std::fabs(std::asin(std::clamp(
                        std::fabs(den) / (std::hypot(rx, ry) * std::hypot(sx, sy2)), 0.0, 1.0))) *
                    57.29577951308232;
                X x{i,
                    w3 + t * seg3,
                    {s.a[0] + u * sx, s.a[1] + u * sy2, s.a[2] + u * (s.b[2] - s.a[2])},
                    s.kind,
                    ang,
                    s.curve};
                xs.push_back(x);
            }
            w3 += seg3;
        }
        std::sort(xs.begin(), xs.end(), [](const X& l, const X& r) { return l.w < r.w; });
        // a noisy path may cross one crease curve several times within a few samples: one place
        {
            std::vector<X> merged;
            for (const X& x : xs)
                if (merged.empty() || merged.back().curve != x.curve ||
                    x.w - merged.back().w >= 3 * sp)
                    merged.push_back(x);
            xs.swap(merged);
        }
        for (std::size_t k = 0; k < xs.size(); ++k) {
            const X& x = xs[k];
            ++ev.crossings;
            if (x.plan_angle_deg < 20) {
                ++ev.grazing;
                continue;
            }
            if (x.w < 3 * sp || x.w > w3 - 3 * sp) {
                ++ev.near_end;
                continue;
            }
            const bool crowded = (k > 0 && x.w - xs[k - 1].w < 3 * sp) ||
                                 (k + 1 < xs.size() && xs[k + 1].w - x.w < 3 * sp);
            if (crowded) {
                ++ev.crowded;
                continue;
            }
            ++ev.counted;
            bool ok = false, other = false;
            for (std::size_t j = x.i > 40 ? x.i - 40 : 0; j < std::min(P.size(), x.i + 42); ++j) {
                if (P[j].feature == FeatureKind::None)
                    continue;
                const double d = std::sqrt((P[j].x - x.at[0]) * (P[j].x - x.at[0]) +
                                           (P[j].y - x.at[1]) * (P[j].y - x.at[1]) +
                                           (P[j].z - x.at[2]) * (P[j].z - x.at[2]));
                if (d > 2 * sp)
                    continue;
                if (static_cast<int>(P[j].feature) == x.kind)
                    ok = true;
                else
                    other = true;
            }
            ev.detected += ok;
            ev.wrong_kind += !ok && other;
            if (!ok && ev.missed.size() < 600)
                miss << (x.kind > 0 ? "U" : "L") << "(" << x.at[0] << "," << x.at[1] << ","
                     << x.at[2] << ") ";
        }
        // false marks away from creases
        const double margin = 4 * sp;
        for (const auto& q : P) {
            if (q.inf)
                continue;
            grid.query(q.x - margin, q.y - margin, q.x + margin, q.y + margin, cand);
            double dmin = 1e300;
            for (std::size_t id : cand)
                dmin = std::min(dmin, dist3_point_seg({q.x, q.y, q.z}, grid.seg(id)));
            if (dmin < margin)
                continue;
            const bool marked = q.feature != FeatureKind::None;
            ++ev.elsewhere;
            ev.elsewhere_marked += marked;
            bool smooth_part = false;
            if (obj == sy::Object::Piston)
                smooth_part = std::hypot(q.x - 50, q.y - 40) < 20; // the bowl
            if (obj == sy::Object::TorusCut)
                smooth_part = true; // the torus surface (cut face excluded by the margin)
            if (smooth_part) {
                ++ev.smooth;
                ev.smooth_marked += marked;
            }
        }
    }
    ev.missed = miss.str();
    return ev;
}

const char* name(sy::Object o) {
    return std::string_view(sy::to_string(o)).data();
}

} // namespace

TEST_CASE("bend_detect: generated scans, crease crossings found with the right kind",
          "[property]") {
    const auto obj =
        GENERATE(sy::Object::Cylinders, sy::Object::Roof, sy::Object::Piston, sy::Object::TorusCut);
    const auto strat = GENERATE(sy::Strategy::Raster, sy::Strategy::Oblique);
    const double noise = GENERATE(0.0, 0.01);
    const Eval e = evaluate(obj, strat, noise);
    INFO(name(obj) << " " << sy::to_string(strat) << " noise " << noise << ": " << e.detected << "/"
                   << e.counted << " crossings found ("
                   << 100.0 * e.detected / std::max(1, e.counted) << "%), wrong kind "
                   << e.wrong_kind << "; not counted: grazing " << e.grazing << ", path end "
                   << e.near_end << ", crowded " << e.crowded << " of " << e.crossings
                   << "; marked away from creases " << e.elsewhere_marked << "/" << e.elsewhere
                   << ", smooth part " << e.smooth_marked << "/" << e.smooth
                   << "\nmissed: " << e.missed);
    CHECK(e.counted > 20);
    CHECK(e.detected >= 0.95 * e.counted);
    if (e.smooth > 0)
        CHECK(e.smooth_marked <= 0.02 * e.smooth);
}
