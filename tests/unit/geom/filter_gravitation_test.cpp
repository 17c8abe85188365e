#include "scanpath/geom/filter_gravitation.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace scanpath;
using namespace scanpath::geom;

namespace {
std::vector<PathPoint> line_xy(std::size_t n, double dx, double amp) {
    std::vector<PathPoint> p(n);
    for (std::size_t i = 0; i < n; ++i) {
        p[i].x = static_cast<double>(i) * dx;
        p[i].y = (i % 2 ? amp : -amp);
        p[i].z = static_cast<double>(i);
    }
    return p;
}
} // namespace

TEST_CASE("phi_dist: ramps from 1 at d_a to 0 at d_b", "[geom]") {
    CHECK(phi_dist(0.0, 0.025, 0.075) == 1);
    CHECK(phi_dist(0.025, 0.025, 0.075) == 1);
    CHECK(phi_dist(0.05, 0.025, 0.075) == Approx(0.5));
    CHECK(phi_dist(0.075, 0.025, 0.075) == 0);
    CHECK(phi_dist(1.0, 0.025, 0.075) == 0);
}

TEST_CASE("filter_gravitation_xy: dense zig-zag collapses, ends fixed, z untouched", "[geom]") {
    auto in = line_xy(9, 0.01, 0.001); // steps ≈ 0.01 ≤ d_a
    auto out = in;
    GravitationParams prm;
    prm.phi = 0.01; // ν ≈ 0.5: m + (p − m)/2 is the straight line for a ±amp zig-zag
    filter_gravitation_xy(in, 0, in.size(), prm, out);
    CHECK(out.front().y == in.front().y);
    CHECK(out.back().y == in.back().y);
    for (std::size_t i = 1; i + 1 < in.size(); ++i) {
        CHECK(std::fabs(out[i].y) < 0.02 * 0.001);
        CHECK(out[i].z == in[i].z);
    }
}

TEST_CASE("filter_gravitation_xy: sparse points (steps ≥ d_b) do not move", "[geom]") {
    auto in = line_xy(9, 0.2, 0.01);
    auto out = in;
    GravitationParams prm;
    prm.phi = 0.2;
    filter_gravitation_xy(in, 0, in.size(), prm, out);
    for (std::size_t i = 0; i < in.size(); ++i) {
        CHECK(out[i].x == in[i].x);
        CHECK(out[i].y == in[i].y);
    }
}

TEST_CASE("filter_gravitation_xy: a point close to its neighbours is attracted, not moved",
          "[geom]") {
    // l1 + l2 ≤ φ gives ν = 1: the point stays where it is
    auto in = line_xy(5, 0.01, 0.002);
    auto out = in;
    GravitationParams prm;
    prm.phi = 1.0;
    filter_gravitation_xy(in, 0, in.size(), prm, out);
    for (std::size_t i = 0; i < in.size(); ++i)
        CHECK(out[i].y == in[i].y);
}

TEST_CASE("filter_gravitation_xy: plain Laplacian takes the neighbours' midpoint", "[geom]") {
    auto in = line_xy(5, 0.2, 0.01);
    auto out = in;
    GravitationParams prm;
    prm.plain = true;
    filter_gravitation_xy(in, 0, in.size(), prm, out);
    for (std::size_t i = 1; i + 1 < in.size(); ++i) {
        CHECK(out[i].x == Approx(0.5 * (in[i - 1].x + in[i + 1].x)));
        CHECK(out[i].y == Approx(0.5 * (in[i - 1].y + in[i + 1].y)));
    }
}

TEST_CASE("filter_gravitation_xy: only the run is written", "[geom]") {
    auto in = line_xy(9, 0.01, 0.001);
    auto out = in;
    GravitationParams prm;
    prm.phi = 0.01;
    filter_gravitation_xy(in, 2, 6, prm, out);
    for (std::size_t i : {0, 1, 2, 5, 6, 7, 8})
        CHECK(out[i].y == in[i].y);
    CHECK(out[3].y != in[3].y);
}

TEST_CASE("filter_gravitation_xy: the shift limit keeps a point beside a long step in place",
          "[geom]") {
    // a reduced path: a close pair at a bend, then a 10 mm chord; without the limit the middle
    // point jumps almost to the midpoint of its neighbours (ν = φ / 10.02 is small)
    std::vector<PathPoint> in(3);
    in[1].x = 0.02;
    in[2].x = 10.02;
    in[2].y = 4;
    GravitationParams prm;
    prm.phi = 0.2;
    auto free_run = in;
    filter_gravitation_xy(in, 0, 3, prm, free_run);
    CHECK(std::hypot(free_run[1].x - in[1].x, free_run[1].y - in[1].y) > 4);
    prm.max_shift = 0.03;
    auto limited = in;
    filter_gravitation_xy(in, 0, 3, prm, limited);
    const double dx = limited[1].x - in[1].x, dy = limited[1].y - in[1].y;
    CHECK(std::hypot(dx, dy) == Approx(0.03));
    // the direction is the unlimited one's
    CHECK(dx * (free_run[1].y - in[1].y) - dy * (free_run[1].x - in[1].x) ==
          Approx(0).margin(1e-12));
}

TEST_CASE("filter_gravitation_xy: a shift within the limit is bit for bit the unlimited one",
          "[geom]") {
    auto in = line_xy(9, 0.01, 0.001);
    GravitationParams prm;
    prm.phi = 0.01;
    auto a = in, b = in;
    filter_gravitation_xy(in, 0, in.size(), prm, a);
    prm.max_shift = 1;
    filter_gravitation_xy(in, 0, in.size(), prm, b);
    for (std::size_t i = 0; i < in.size(); ++i) {
        CHECK(a[i].x == b[i].x);
        CHECK(a[i].y == b[i].y);
    }
}
