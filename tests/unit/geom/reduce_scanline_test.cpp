#include "scanpath/geom/reduce_scanline.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using scanpath::PathPoint;
using namespace scanpath::geom;

namespace {

PathPoint P(double x, double y, double z) {
    PathPoint p;
    p.x = x;
    p.y = y;
    p.z = z;
    return p;
}

using Reducer = void (*)(const std::vector<PathPoint>&, std::size_t, std::size_t, double,
                         std::vector<std::size_t>&);

std::vector<std::size_t> run(Reducer f, const std::vector<PathPoint>& pts, double eps) {
    std::vector<std::size_t> k;
    f(pts, 0, pts.size(), eps, k);
    return k;
}

using V = std::vector<std::size_t>;

} // namespace

TEST_CASE("line_distance, segment_distance, vertical_deviation: basic values", "[geom][reduce]") {
    const PathPoint a = P(0, 0, 0), b = P(2, 0, 0);
    CHECK(line_distance(P(1, 1, 0), a, b) == Approx(1));
    CHECK(line_distance(P(5, 0, 3), a, b) == Approx(3));
    CHECK(segment_distance(P(5, 0, 3), a, b) == Approx(std::sqrt(18.0))); // beyond: to b
    CHECK(segment_distance(P(-3, 4, 0), a, b) == Approx(5));              // behind: to a
    CHECK(segment_distance(P(1, 0, 0.5), a, b) == Approx(0.5));
    CHECK(line_distance(P(3, 4, 0), a, a) == Approx(5)); // degenerate axis: to the point
    const PathPoint c = P(2, 0, 2);
    CHECK(vertical_deviation(P(1, 5, 1.5), a, c) == Approx(0.5)); // x-y offset ignored
    CHECK(vertical_deviation(P(3, 0, 0), a, c) == Approx(2));     // clamped to the end
    CHECK(vertical_deviation(P(0, 0, 1), a, P(0, 0, 3)) == 0);    // vertical chord: in range
    CHECK(vertical_deviation(P(0, 0, 4), a, P(0, 0, 3)) == Approx(1));
}

TEST_CASE("reduce_tds: hand example", "[geom][reduce]") {
    // flat, flat, bump, then a 45° ramp
    const std::vector<PathPoint> pts = {P(0, 0, 0), P(1, 0, 0), P(2, 0, 0.001), P(3, 0, 0),
                                        P(4, 0, 1), P(5, 0, 2), P(6, 0, 3)};
    CHECK(run(reduce_tds, pts, 0.01) == V{0, 3, 6});
    CHECK(run(reduce_tds, pts, 0.0) == V{0, 1, 2, 3, 6});
    CHECK(run(reduce_tds, pts, 10) == V{0, 6});
}

TEST_CASE("reduce_tds: the axis skips repeated points", "[geom][reduce]") {
    const std::vector<PathPoint> pts = {P(0, 0, 0), P(0, 0, 0), P(0, 0, 0),
                                        P(1, 0, 0), P(2, 0, 0), P(3, 0, 1)};
    CHECK(run(reduce_tds, pts, 0.01) == V{0, 4, 5});
    const std::vector<PathPoint> same = {P(1, 1, 1), P(1, 1, 1), P(1, 1, 1)};
    CHECK(run(reduce_tds, same, 0.01) == V{0, 2});
}

TEST_CASE("reduce_*: short runs", "[geom][reduce]") {
    const std::vector<PathPoint> one = {P(1, 2, 3)}, two = {P(0, 0, 0), P(1, 0, 0)};
    for (Reducer f : {Reducer(reduce_tds), Reducer(reduce_atdso), Reducer(reduce_atdsz),
                      Reducer(reduce_atdso_reference), Reducer(reduce_atdsz_reference)}) {
        CHECK(run(f, one, 0.1) == V{0});
        CHECK(run(f, two, 0.1) == V{0, 1});
    }
    std::vector<std::size_t> k;
    reduce_ulreg(one, 0, 1, 0.01, 0, k);
    CHECK(k == V{0});
    k.clear();
    reduce_ulreg(two, 0, 2, 0.01, 0, k);
    CHECK(k == V{0, 1});
}

TEST_CASE("reduce_atdso: keeps the corner of an L", "[geom][reduce]") {
    std::vector<PathPoint> pts;
    for (int i = 0; i <= 10; ++i)
        pts.push_back(P(i, 0, 0));
    for (int i = 1; i <= 10; ++i)
        pts.push_back(P(10, i, 0));
    CHECK(run(reduce_atdso, pts, 0.01) == V{0, 10, 20});
    CHECK(run(reduce_atdso_reference, pts, 0.01) == V{0, 10, 20});
    // ATDSZ sees no vertical deviation on a flat L
    CHECK(run(reduce_atdsz, pts, 0.01) == V{0, 20});
}

TEST_CASE("reduce_atdso: fewer points than TDS on a noisy-start arc", "[geom][reduce]") {
    // TDS's axis comes from the first two points only; ATDSO adapts to the chord.
    std::vector<PathPoint> pts;
    for (int i = 0; i <= 200; ++i) {
        const double t = i * 0.01;
        pts.push_back(P(t, 0, 0.02 * t * t + (i == 1 ? 0.004 : 0)));
    }
    const auto tds = run(reduce_tds, pts, 0.005);
    const auto ao = run(reduce_atdso, pts, 0.005);
    const auto az = run(reduce_atdsz, pts, 0.005);
    CHECK(ao.size() < tds.size());
    CHECK(az.size() < tds.size());
}

TEST_CASE("regression: kinetic ATDSZ must re-test a point when the chord turns past it",
          "[geom][reduce]") {
    // The chord's slope vector g stays the same while the chord reverses its x-y direction:
    // p_1 was 0.5 eps from the chord, but after the reversal it lies behind p_0 and deviates
    // 1.45 eps. Only the x-y rotation bound catches it.
    const double e = 0.01;
    const std::vector<PathPoint> pts = {P(0, 0, 0), P(1.9, 0, 1.45 * e), P(2, 0, 0.99 * e),
                                        P(-2, 0, -0.99 * e), P(-3, 0, -1.5 * e)};
    CHECK(run(reduce_atdsz, pts, e) == run(reduce_atdsz_reference, pts, e));
    CHECK(run(reduce_atdsz, pts, e) == V{0, 2, 4});
}

TEST_CASE("regression: kinetic ATDSO re-tests everything when the chord shrinks",
          "[geom][reduce]") {
    const double e = 0.05;
    const std::vector<PathPoint> pts = {P(0, 0, 0),       P(1, 0, 0),     P(2, 0, 0),  P(3, 0, 0),
                                        P(1.5, 0.001, 0), P(0.5, 0, 0.2), P(0.2, 0, 0)};
    CHECK(run(reduce_atdso, pts, e) == run(reduce_atdso_reference, pts, e));
}

TEST_CASE("reduce_ulreg: straight runs keep their ends, a bend starts a new run",
          "[geom][reduce]") {
    std::vector<PathPoint> line;
    for (int i = 0; i < 50; ++i)
        line.push_back(P(i * 0.1, i * 0.05, 1 + 0.3 * i * 0.1));
    std::vector<std::size_t> k;
    reduce_ulreg(line, 0, line.size(), 1e-6, 0, k);
    CHECK(k == V{0, 49});

    std::vector<PathPoint> vee;
    for (int i = 0; i <= 40; ++i)
        vee.push_back(P(i * 0.1, 0, std::fabs(i - 20) * 0.1));
    k.clear();
    reduce_ulreg(vee, 0, vee.size(), 0.01, 0, k);
    REQUIRE(k.size() >= 3);
    CHECK(k.front() == 0);
    CHECK(k.back() == 40);
    CHECK(k[1] > 20); // the last point read when r fell, past the bend ([W])
    CHECK(k[1] < 26);
}

TEST_CASE("reduce_ulreg: the noise floor keeps flat noisy runs whole", "[geom][reduce]") {
    std::vector<PathPoint> flat;
    for (int i = 0; i < 200; ++i)
        flat.push_back(P(i * 0.1, 0, (i * 7919 % 13) * 0.0001)); // +-0.6 um pseudo-noise
    std::vector<std::size_t> k;
    reduce_ulreg(flat, 0, flat.size(), 0.01, 0, k);
    CHECK(k.size() > 10); // r ~ 0 on noise: a break every few points
    k.clear();
    reduce_ulreg(flat, 0, flat.size(), 0.01, 0.001, k);
    CHECK(k == V{0, 199});
}

TEST_CASE("chord_tolerance: 2 eps for TDS, eps for the chord methods, 0 without a tolerance",
          "[geom]") {
    CHECK(chord_tolerance("tds", 0.01) == 0.02);
    CHECK(chord_tolerance("tds-inf", 0.01) == 0.02);
    CHECK(chord_tolerance("atdso", 0.01) == 0.01);
    CHECK(chord_tolerance("atdsz", 0.01) == 0.01);
    CHECK(chord_tolerance("", 0.01) == 0.01);
    CHECK(chord_tolerance("tds", 0) == 0);
    CHECK(chord_tolerance("tds", std::nan("")) == 0);
}
