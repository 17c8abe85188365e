#include "scanpath/geom/bend_selection.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace scanpath;
using namespace scanpath::geom;

namespace {
BendParams params() {
    BendParams P;
    P.max_gap = 0.25;
    P.max_dz = 0.05;
    return P;
}
std::vector<PathPoint> pts(std::size_t n) {
    std::vector<PathPoint> p(n);
    for (std::size_t i = 0; i < n; ++i)
        p[i].x = 0.1 * static_cast<double>(i);
    return p;
}
BendValuations vals(const std::vector<double>& signed_nv) {
    BendValuations v;
    for (double s : signed_nv) {
        v.nv_up.push_back(s > 0 ? s : 0);
        v.nv_low.push_back(s < 0 ? -s : 0);
    }
    v.v_up = v.nv_up; // own valuations as strong as the reinforced ones
    v.v_low = v.nv_low;
    return v;
}
} // namespace

TEST_CASE("select_bends: one feature per interval, highest fv, kind kept", "[geom]") {
    auto p = pts(10);
    p[3].z = 1.0;
    const auto v = vals({0, 0.6, 0.7, 0.65, 0, -0.8, -0.55, 0.2, 0.9, 0.9});
    const auto f = select_bends(p, v, params());
    REQUIRE(f.size() == 3);
    // interval 1..3 upper: z_u = 1 (p3): fv_2 = 0.9·0.7 + 0.1·exp(−0.693) = 0.68,
    // fv_3 = 0.9·0.65 + 0.1 = 0.685 → p3
    CHECK(f[0].index == 3);
    CHECK(f[0].kind == FeatureKind::Upper);
    CHECK(f[0].fv == Approx(0.9 * 0.65 + 0.1));
    CHECK(f[1].index == 5);
    CHECK(f[1].kind == FeatureKind::Lower);
    CHECK(f[1].begin == 5);
    CHECK(f[1].end == 7);
    CHECK(f[2].index == 8); // tie: the first
}

TEST_CASE("select_bends: two strong bends in one interval give two points (split_gap)", "[geom]") {
    auto p = pts(9);
    auto v = vals({0.9, 0.95, 0.8, 0.7, 0.7, 0.8, 0.95, 0.9, 0});
    v.v_up = {0.3, 0.9, 0.1, 0, 0.1, 0.2, 0.9, 0, 0}; // bends at 1 and 6, weak between
    auto f = select_bends(p, v, params());
    REQUIRE(f.size() == 2);
    CHECK(f[0].index == 1);
    CHECK(f[1].index == 6);
    CHECK(f[0].begin == 0); // both report the whole interval
    CHECK(f[1].end == 8);
    BendParams a = params();
    a.split_gap = 0; // [A]: one per interval
    f = select_bends(p, v, a);
    REQUIRE(f.size() == 1);
    CHECK(f[0].index == 1);
    // a smeared bend (no strong own valuation) keeps one point
    v.v_up = {0.2, 0.2, 0.1, 0, 0.1, 0.2, 0.2, 0, 0};
    CHECK(select_bends(p, v, params()).size() == 1);
}

TEST_CASE("select_bends: a kind change splits an interval, inf-points break it", "[geom]") {
    auto p = pts(6);
    p[4].inf = true;
    const auto f = select_bends(p, vals({0.6, -0.6, 0.6, 0.6, 0.9, 0.7}), params());
    REQUIRE(f.size() == 4);
    CHECK(f[0].index == 0);
    CHECK(f[1].index == 1);
    CHECK(f[2].begin == 2);
    CHECK(f[2].end == 4);
    CHECK(f[3].index == 5);
}

TEST_CASE("detect_bends: an inf-point at the bend leaves the mark to its neighbour", "[geom]") {
    auto p = pts(21);
    for (std::size_t i = 0; i < p.size(); ++i) {
        p[i].z = std::max(0.0, (p[i].x - 1) * 2); // plate, then a steep rise at x = 1
        p[i].inf = p[i].z <= 0;
    }
    BendValuations v;
    detect_bends(p, params(), v);
    CHECK(p[10].feature == FeatureKind::None); // the foot itself is on the plate
    CHECK(p[11].feature == FeatureKind::Lower);
}

TEST_CASE("detect_bends: marks a V profile at its apex, resets old marks", "[geom]") {
    auto p = pts(21);
    for (std::size_t i = 0; i < p.size(); ++i)
        p[i].z = 1 - std::fabs(p[i].x - 1);
    p[2].feature = FeatureKind::Lower;
    p[2].value = 0.5;
    BendValuations v;
    detect_bends(p, params(), v);
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (i == 10) {
            CHECK(p[i].feature == FeatureKind::Upper);
            CHECK(p[i].value > 0.9);
        } else {
            CHECK(p[i].feature == FeatureKind::None);
            CHECK(p[i].value == 0);
        }
    }
}
