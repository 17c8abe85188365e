#include "scanpath/geom/bend_valuation.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace scanpath;
using namespace scanpath::geom;

namespace {
// profile along x: z(x) sampled at x = 0, dx, 2dx, …
template <class F> std::vector<PathPoint> sample(F f, int n, double dx, double scale = 1) {
    std::vector<PathPoint> p(n);
    for (int i = 0; i < n; ++i) {
        const double x = i * dx;
        p[i].x = x * scale;
        p[i].y = 3 * scale;
        p[i].z = f(x) * scale;
    }
    return p;
}
BendParams params(double scale = 1) {
    BendParams P;
    P.mm_per_unit = 1.0 / scale;
    P.max_gap = 0.25 * scale;
    P.max_dz = 0.05 * scale;
    return P;
}
} // namespace

TEST_CASE("f_bigangle, f_bigcurv: the fuzzy sets of [A]", "[geom]") {
    CHECK(f_bigangle(10) == 0);
    CHECK(f_bigangle(-37.5) == Approx(0.5));
    CHECK(f_bigangle(65) == 1);
    CHECK(f_bigangle(170) == 1);
    CHECK(f_bigcurv(0.1) == 0);
    CHECK(f_bigcurv(-0.55) == Approx(0.5));
    CHECK(f_bigcurv(2) == 1);
    CHECK(fuzzy_or(0.5, 0.5) == 0.75);
}

TEST_CASE("bend_valuations: [A]'s slope curvature saturates on a noisy steep wall", "[geom]") {
    std::vector<PathPoint> p;
    double x = 0;
    for (int i = 0; i < 40; ++i) {
        x += 0.026 + (i % 2 ? 0.012 : -0.012); // x–y noise on the tiny steps of a wall
        p.push_back(PathPoint{x, 0, 0.25 * i});
    }
    BendParams P = params();
    P.max_dz = 0.1;
    BendValuations a, s;
    bend_valuations(p, P, a);
    P.curvature = CurvatureMode::Slope;
    bend_valuations(p, P, s);
    int sat_slope = 0, sat_angle = 0;
    for (std::size_t i = 2; i + 2 < p.size(); ++i) {
        sat_slope += std::fabs(s.uv[i]) >= 0.8;
        sat_angle += std::fabs(a.uv[i]) >= 0.8;
    }
    CHECK(sat_slope > 30);
    CHECK(sat_angle == 0);
}

TEST_CASE("bend_valuations: a straight profile has no valuation", "[geom]") {
    BendValuations v;
    bend_valuations(sample([](double x) { return 0.3 * x; }, 20, 0.2), params(), v);
    for (std::size_t i = 0; i < 20; ++i) {
        CHECK(v.av[i] == 0);
        CHECK(v.cv[i] == 0);
        CHECK(v.uv[i] == 0);
        CHECK(v.nv_up[i] == 0);
        CHECK(v.nv_low[i] == 0);
    }
}

TEST_CASE("bend_valuations: a ridge is upper, a valley lower", "[geom]") {
    // 45° up then 45° down: a 90° turn at x = 2
    auto ridge = sample([](double x) { return 2 - std::fabs(x - 2); }, 21, 0.2);
    BendValuations v;
    bend_valuations(ridge, params(), v);
    CHECK(v.av[10] == Approx(0.9)); // min(0.9, F(90°))
    CHECK(v.cv[10] == Approx(0.8)); // lines of the two slopes: δ = 90°
    CHECK(v.uv[10] == Approx(0.8)); // c = 2 / 0.4: saturates
    CHECK(v.nv(10) > 0.99);
    CHECK(v.av[9] == 0);
    auto valley = sample([](double x) { return std::fabs(x - 2); }, 21, 0.2);
    bend_valuations(valley, params(), v);
    CHECK(v.av[10] == Approx(-0.9));
    CHECK(v.cv[10] == Approx(-0.8));
    CHECK(v.uv[10] == Approx(-0.8));
    CHECK(v.nv(10) < -0.99);
}

TEST_CASE("bend_valuations: a bend between two samples is shared (second angle)", "[geom]") {
    // flat, then at x = 1.025 (between samples 0.05 apart) a 60° rise: p_20 and p_21 each turn
    // about 30°, the angle between p_19p_20 and p_21p_22 is 60°
    const double s = std::tan(60 * 3.141592653589793 / 180);
    auto p = sample([&](double x) { return x < 1.025 ? 0.0 : (x - 1.025) * s; }, 40, 0.05);
    BendValuations v;
    BendParams P = params();
    P.max_dz = 0.01;
    bend_valuations(p, P, v);
    // r_2nd = min(0.9, F(60°)) = 0.909 → 0.9, shared in proportion to α_20, α_21
    const double r2 = 0.9;
    CHECK(std::fabs(v.av[20]) + std::fabs(v.av[21]) == Approx(r2).margin(0.05));
    CHECK(v.av[20] < 0); // both lower: the profile bends upwards
    CHECK(v.av[21] < 0);
    // with steps above the 0.1 mm limit the second angle is off
    P.second_max_step_mm = 0.04;
    bend_valuations(p, P, v);
    CHECK(std::fabs(v.av[20]) ==
          Approx(f_bigangle(std::atan(0.025 * s / 0.05) * 57.29577951308232)));
}

TEST_CASE("bend_valuations: reinforcement adds same-kind neighbours only", "[geom]") {
    // two upper bends 1 mm apart and far from everything else
    auto p = sample(
        [](double x) {
            if (x < 2)
                return 0.0;
            if (x < 3)
                return -(x - 2) * 0.2; // a gentle downward kink at 2
            return -0.2;
        },
        40, 0.1);
    BendValuations v;
    BendParams P = params();
    P.nbhd_distance = NbhdDistance::Projected; // [A]'s literal distance w
    bend_valuations(p, P, v);
    // the reinforced value follows the formula of SPEC §4 step 5
    for (std::size_t i = 0; i < p.size(); ++i) {
        double keep = 1;
        for (std::size_t j = 0; j < p.size(); ++j)
            if (j != i && v.v_up[j] > 0) {
                const double d = v.w[j] - v.w[i];
                const double g = 0.63 * std::exp(-0.231 * d * d);
                if (g >= 0.01)
                    keep *= 1 - v.v_up[j] * g;
            }
        CHECK(v.nv_up[i] == Approx(fuzzy_or(v.v_up[i], 1 - keep)).margin(1e-12));
    }
}

TEST_CASE("bend_valuations: along a tall steep wall the arc distance keeps the top edge's "
          "reinforcement off the foot region",
          "[geom]") {
    // plate, an 84° wall 20 mm high (80 samples of 0.25 mm along it), a flat top
    std::vector<PathPoint> p;
    const double c = std::cos(84 * 3.141592653589793 / 180),
                 sn = std::sin(84 * 3.141592653589793 / 180);
    double x = 0, z = 0;
    for (int i = 0; i < 20; ++i, x += 0.25)
        p.push_back(PathPoint{x, 0, 0});
    x -= 0.25; // back to the last plate point
    for (int i = 0; i < 80; ++i) {
        x += 0.25 * c;
        z += 0.25 * sn;
        p.push_back(PathPoint{x, 0, z});
    }
    for (int i = 0; i < 20; ++i) {
        x += 0.25;
        p.push_back(PathPoint{x, 0, z});
    }
    BendParams P = params();
    BendValuations arc, proj;
    bend_valuations(p, P, arc);
    P.nbhd_distance = NbhdDistance::Projected;
    bend_valuations(p, P, proj);
    // the wall is 2.1 mm of w: with w the top edge (p_99) reinforces the wall's lower half
    CHECK(proj.nv_up[40] > 0.3);
    CHECK(arc.nv_up[40] == 0); // 15 mm of profile away: beyond the cut-off
    CHECK(arc.nv(19) < -0.9);  // the foot
    CHECK(arc.nv(99) > 0.9);   // the top edge
}

TEST_CASE("bend_valuations: the same scan in metres gives the same valuations", "[geom]") {
    auto f = [](double x) { return x < 1 ? 0.0 : (x < 2 ? (x - 1) * 0.7 : 0.7 - (x - 2) * 0.1); };
    BendValuations mm, m;
    bend_valuations(sample(f, 30, 0.1), params(), mm);
    bend_valuations(sample(f, 30, 0.1, 0.001), params(0.001), m);
    for (std::size_t i = 0; i < 30; ++i) {
        CHECK(m.av[i] == Approx(mm.av[i]).margin(1e-9));
        CHECK(m.cv[i] == Approx(mm.cv[i]).margin(1e-9));
        CHECK(m.uv[i] == Approx(mm.uv[i]).margin(1e-9));
        CHECK(m.nv(i) == Approx(mm.nv(i)).margin(1e-9));
    }
}

TEST_CASE("bend_valuations: inf-points are valued (and reinforce) like any point", "[geom]") {
    auto p = sample([](double x) { return 2 - std::fabs(x - 2); }, 21, 0.2);
    BendValuations plain, with_inf;
    bend_valuations(p, params(), plain);
    p[10].inf = true;
    bend_valuations(p, params(), with_inf);
    for (std::size_t i = 0; i < p.size(); ++i)
        CHECK(with_inf.nv(i) == plain.nv(i));
}

TEST_CASE("bend_valuations: vertical walls and repeated points are handled", "[geom]") {
    std::vector<PathPoint> p(12);
    for (int i = 0; i < 12; ++i) {
        p[i].x = i < 6 ? i * 0.1 : 0.5; // a vertical wall from i = 5 on
        p[i].z = i < 6 ? 0 : (i - 5) * 0.1;
    }
    p[8] = p[7]; // a repeated point
    BendValuations v;
    bend_valuations(p, params(), v);
    CHECK(v.nv(5) < -0.9); // the foot of the wall: lower
    for (std::size_t i = 0; i < p.size(); ++i) {
        CHECK(std::isfinite(v.nv(i)));
        CHECK(std::isfinite(v.uv[i]));
    }
}
