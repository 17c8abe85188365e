// Property tests of the scan-line reduction schemes (SPEC §2, issue 3 acceptance 1):
// output ⊆ input in order, first and last kept, the deviation bounds of TDS/ATDSO/ATDSZ, the
// kinetic ATDSO/ATDSZ identical to the literal O(k^2) algorithm, ∞-runs handled.
#include "scanpath/geom/reduce_scanline.hpp"
#include "scanpath/stages/tds_reduce.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

using scanpath::PathPoint;
using namespace scanpath::geom;

namespace {

// Uniform [0,1) from mt19937_64 with our own mapping (never std::*_distribution).
struct Rng {
    std::mt19937_64 g;
    explicit Rng(std::uint64_t seed) : g(seed) {}
    double u() { return static_cast<double>(g() >> 11) * (1.0 / 9007199254740992.0); }
    double sym() { return 2 * u() - 1; }
    std::size_t below(std::size_t n) {
        return static_cast<std::size_t>(u() * static_cast<double>(n));
    }
};

PathPoint P(double x, double y, double z) {
    PathPoint p;
    p.x = x;
    p.y = y;
    p.z = z;
    return p;
}

// Paths of several kinds; kind chosen by the seed.
//  0 random walk in 3D (folds back, arbitrary)
//  1 smooth profile z = A sin(w) over a straight x-y line, noise
//  2 scan line over a step / ridge object (flat runs, walls with tiny x-y steps)
//  3 random walk with repeated points and vertical moves (same x-y)
//  4 circle arc in x-y with a slope, large coordinate offset
//  5 x-y random walk over a gentle plane (long runs whose chord swings around p_0)
std::vector<PathPoint> make_path(std::uint64_t seed, int kind, std::size_t n) {
    Rng r(seed * 7919 + static_cast<std::uint64_t>(kind));
    std::vector<PathPoint> v;
    double x = r.sym() * 10, y = r.sym() * 10, z = r.sym();
    const double noise = kind == 0 ? 0 : 0.002 * r.u();
    for (std::size_t i = 0; i < n; ++i) {
        switch (kind) {
        case 0:
            x += r.sym();
            y += r.sym();
            z += r.sym() * 0.3;
            v.push_back(P(x, y, z));
            break;
        case 1: {
            const double w = 0.1 * static_cast<double>(i);
            v.push_back(P(w + noise * r.sym(), 0.5 * w + noise * r.sym(),
                          std::sin(w * 0.7) * 2 + noise * r.sym()));
            break;
        }
        case 2: {
            const double w = 0.05 * static_cast<double>(i);
            double h = 0;
            const double c = std::fmod(w, 4.0);
            if (c > 1 && c < 1.05)
                h = (c - 1) / 0.05 * 3; // steep wall
            else if (c >= 1.05 && c < 2.5)
                h = 3;
            else if (c >= 2.5 && c < 3.5)
                h = 3 - (c - 2.5) * 2; // slope
            else if (c >= 3.5)
                h = 1;
            v.push_back(P(w + noise * r.sym(), 2 + noise * r.sym(), h + noise * r.sym()));
            break;
        }
        case 3: {
            const double c = r.u();
            if (c < 0.2) {
                // repeat
            } else if (c < 0.35) {
                z += r.sym(); // vertical move
            } else {
                x += 0.2 + r.u() * 0.3;
                y += 0.1 * r.sym();
                z += 0.05 * r.sym();
            }
            v.push_back(P(x, y, z));
            break;
        }
        case 5:
            x += r.sym();
            y += r.sym();
            v.push_back(P(x, y, 0.05 * x - 0.02 * y + 0.01 * r.sym()));
            break;
        default: {
            const double t = 0.02 * static_cast<double>(i);
            v.push_back(P(1e5 + 20 * std::cos(t) + noise * r.sym(),
                          -3e5 + 20 * std::sin(t) + noise * r.sym(),
                          100 + 0.3 * t + noise * r.sym()));
            break;
        }
        }
    }
    return v;
}

void check_subset(const std::vector<std::size_t>& keep, std::size_t n) {
    REQUIRE(!keep.empty());
    REQUIRE(keep.front() == 0);
    REQUIRE(keep.back() == n - 1);
    for (std::size_t k = 1; k < keep.size(); ++k)
        REQUIRE(keep[k] > keep[k - 1]);
}

bool same_xyz(const PathPoint& a, const PathPoint& b) {
    return a.x == b.x && a.y == b.y && a.z == b.z;
}

const double kEps[] = {0.0, 1e-4, 0.003, 0.01, 0.1, 0.5, 2.0};

} // namespace

TEST_CASE("reduce_atdso: removed points within eps (3D) of their chord", "[property][reduce]") {
    const auto seed = GENERATE(range(1u, 41u));
    for (int kind = 0; kind < 6; ++kind) {
        const auto pts = make_path(seed, kind, 150 + seed * 5);
        for (double eps : kEps) {
            std::vector<std::size_t> keep;
            reduce_atdso(pts, 0, pts.size(), eps, keep);
            check_subset(keep, pts.size());
            for (std::size_t k = 0; k + 1 < keep.size(); ++k)
                for (std::size_t j = keep[k] + 1; j < keep[k + 1]; ++j)
                    REQUIRE(segment_distance(pts[j], pts[keep[k]], pts[keep[k + 1]]) <= eps);
        }
    }
}

TEST_CASE("reduce_atdsz: removed points within eps vertically of their chord",
          "[property][reduce]") {
    const auto seed = GENERATE(range(1u, 41u));
    for (int kind = 0; kind < 6; ++kind) {
        const auto pts = make_path(seed, kind, 150 + seed * 5);
        for (double eps : kEps) {
            std::vector<std::size_t> keep;
            reduce_atdsz(pts, 0, pts.size(), eps, keep);
            check_subset(keep, pts.size());
            for (std::size_t k = 0; k + 1 < keep.size(); ++k)
                for (std::size_t j = keep[k] + 1; j < keep[k + 1]; ++j)
                    REQUIRE(vertical_deviation(pts[j], pts[keep[k]], pts[keep[k + 1]]) <= eps);
        }
    }
}

TEST_CASE("reduce_tds: removed points within eps of the run axis, 2 eps of an advancing chord",
          "[property][reduce]") {
    const auto seed = GENERATE(range(1u, 41u));
    std::size_t advancing = 0, removed_total = 0;
    for (int kind = 0; kind < 6; ++kind) {
        const auto pts = make_path(seed, kind, 150 + seed * 5);
        for (double eps : kEps) {
            std::vector<std::size_t> keep;
            reduce_tds(pts, 0, pts.size(), eps, keep);
            check_subset(keep, pts.size());
            for (std::size_t k = 0; k + 1 < keep.size(); ++k) {
                const std::size_t a = keep[k], b = keep[k + 1];
                std::size_t ax = a + 1; // the run's axis point
                while (ax < pts.size() && same_xyz(pts[ax], pts[a]))
                    ++ax;
                if (b == pts.size() - 1 && ax > b)
                    continue;
                REQUIRE(ax <= b);
                // the run's last point is inside the cylinder too (unless it ends the path)
                if (b != pts.size() - 1)
                    REQUIRE(line_distance(pts[b], pts[a], pts[ax]) <= eps);
                for (std::size_t j = a + 1; j < b; ++j) {
                    ++removed_total;
                    REQUIRE(line_distance(pts[j], pts[a], pts[ax]) <= eps);
                    // advancing: the point's and the run end's feet lie in order on the axis
                    const double ux = pts[ax].x - pts[a].x, uy = pts[ax].y - pts[a].y,
                                 uz = pts[ax].z - pts[a].z;
                    auto t = [&](const PathPoint& q) {
                        return (q.x - pts[a].x) * ux + (q.y - pts[a].y) * uy +
                               (q.z - pts[a].z) * uz;
                    };
                    const double tj = t(pts[j]), tb = t(pts[b]);
                    const bool last_inside =
                        b != pts.size() - 1 || line_distance(pts[b], pts[a], pts[ax]) <= eps;
                    if (tj >= 0 && tj <= tb && last_inside) {
                        ++advancing;
                        REQUIRE(segment_distance(pts[j], pts[a], pts[b]) <=
                                2 * eps * (1 + 1e-9) + 1e-12);
                    }
                }
            }
        }
    }
    // the 2 eps check must actually have been exercised
    REQUIRE(advancing > removed_total / 3);
}

TEST_CASE("reduce_ulreg: subset in order with first and last point", "[property][reduce]") {
    const auto seed = GENERATE(range(1u, 41u));
    for (int kind = 0; kind < 6; ++kind) {
        const auto pts = make_path(seed, kind, 150 + seed * 5);
        for (double gamma : {0.0, 1e-4, 1e-3, 0.01, 0.1, 1.0})
            for (double nf : {0.0, 0.001, 0.1}) {
                std::vector<std::size_t> keep;
                reduce_ulreg(pts, 0, pts.size(), gamma, nf, keep);
                check_subset(keep, pts.size());
                if (gamma >= 1.0)
                    REQUIRE(keep.size() == 2); // 1 - |r| <= 1 always
            }
    }
}

TEST_CASE("reduce_atdso/atdsz: kinetic bounds give the literal algorithm's output",
          "[property][reduce]") {
    const auto seed = GENERATE(range(1u, 61u));
    for (int kind = 0; kind < 6; ++kind) {
        const auto pts = make_path(seed, kind, 200 + seed * 7);
        for (double eps : kEps) {
            std::vector<std::size_t> fast, ref;
            reduce_atdso(pts, 0, pts.size(), eps, fast);
            reduce_atdso_reference(pts, 0, pts.size(), eps, ref);
            REQUIRE(fast == ref);
            fast.clear();
            ref.clear();
            reduce_atdsz(pts, 0, pts.size(), eps, fast);
            reduce_atdsz_reference(pts, 0, pts.size(), eps, ref);
            REQUIRE(fast == ref);
        }
    }
}

TEST_CASE("reduce_atdso: kinetic bounds save work on long smooth runs", "[property][reduce]") {
    // A long, gently curved, noise-free line with a tolerance that keeps runs long.
    std::vector<PathPoint> pts;
    for (int i = 0; i < 4000; ++i) {
        const double t = 0.01 * i;
        pts.push_back(P(t, 0.001 * t * t, 0.0005 * t * t));
    }
    auto& C = atds_counters();
    for (int which = 0; which < 2; ++which) {
        C = AtdsCounters{};
        std::vector<std::size_t> fast, ref;
        if (which == 0) {
            reduce_atdso(pts, 0, pts.size(), 0.01, fast);
            reduce_atdso_reference(pts, 0, pts.size(), 0.01, ref);
        } else {
            reduce_atdsz(pts, 0, pts.size(), 0.01, fast);
            reduce_atdsz_reference(pts, 0, pts.size(), 0.01, ref);
        }
        REQUIRE(fast == ref);
        REQUIRE(fast.size() < 40);
        INFO("direct " << C.direct << " literal " << C.reference);
        REQUIRE(C.direct * 10 < C.reference);
    }
}

TEST_CASE("reduce_atdso/atdsz: kinetic bounds save work on long noisy flat runs",
          "[property][reduce]") {
    // The case a naive bound handles badly: the chord direction jitters with the noise.
    Rng r(7);
    std::vector<PathPoint> pts;
    auto g = [&] { return 0.01 * (r.u() + r.u() + r.u() + r.u() - 2) * 1.7; };
    for (int i = 0; i < 3000; ++i)
        pts.push_back(P(0.06 * i + g(), g(), g()));
    auto& C = atds_counters();
    for (int which = 0; which < 2; ++which) {
        C = AtdsCounters{};
        std::vector<std::size_t> fast, ref;
        if (which == 0) {
            reduce_atdso(pts, 0, pts.size(), 0.1, fast);
            reduce_atdso_reference(pts, 0, pts.size(), 0.1, ref);
        } else {
            reduce_atdsz(pts, 0, pts.size(), 0.1, fast);
            reduce_atdsz_reference(pts, 0, pts.size(), 0.1, ref);
        }
        REQUIRE(fast == ref);
        INFO("direct " << C.direct << " literal " << C.reference);
        REQUIRE(C.direct * 50 < C.reference);
    }
}

TEST_CASE("reduce_indices: inf-runs collapse to their ends, surface neighbours kept",
          "[property][reduce]") {
    const auto seed = GENERATE(range(1u, 31u));
    using scanpath::ReduceMethod;
    for (auto m :
         {ReduceMethod::Tds, ReduceMethod::Atdso, ReduceMethod::Atdsz, ReduceMethod::Ulreg}) {
        auto pts = make_path(seed, 1, 300);
        Rng r(seed);
        // random ∞-runs
        std::size_t i = 0;
        while (i < pts.size()) {
            const bool inf = r.u() < 0.4;
            const std::size_t len = 1 + r.below(40);
            for (std::size_t k = i; k < std::min(pts.size(), i + len); ++k)
                pts[k].inf = inf;
            i += len;
        }
        scanpath::ReduceOptions opt;
        opt.method = m;
        opt.epsilon = 0.5;
        opt.gamma = 0.5;
        const auto keep = scanpath::reduce_indices(pts, opt);
        check_subset(keep, pts.size());
        std::vector<bool> kept(pts.size(), false);
        for (auto k : keep)
            kept[k] = true;
        for (std::size_t k = 0; k < pts.size(); ++k) {
            const bool start = k == 0 || pts[k - 1].inf != pts[k].inf;
            const bool stop = k + 1 == pts.size() || pts[k + 1].inf != pts[k].inf;
            if (start || stop)
                REQUIRE(kept[k]); // every run's ends: ∞-run ends and their surface neighbours
            else if (pts[k].inf)
                REQUIRE(!kept[k]); // ∞-run interiors are dropped
        }
    }
}
