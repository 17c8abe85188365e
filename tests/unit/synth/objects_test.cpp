// objects_test.cpp: geometry of the synthetic objects (synth/objects.hpp).
#include "scanpath/synth/objects.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace scanpath::synth;
using namespace scanpath::synth::detail;

namespace {
const Curve& by_label(const std::vector<Curve>& cs, const std::string& label) {
    for (const Curve& c : cs) {
        if (c.label == label) {
            return c;
        }
    }
    FAIL("no curve " << label);
    return cs.front();
}
double len3(const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return std::sqrt(std::pow(b[0] - a[0], 2) + std::pow(b[1] - a[1], 2) +
                     std::pow(b[2] - a[2], 2));
}
} // namespace

TEST_CASE("wall_slope: tan of the wall angle", "[synth]") {
    CHECK(wall_slope() == Approx(std::tan(84.0 * 3.141592653589793 / 180)));
    CHECK(wall_slope() > 9);
}

TEST_CASE("densify: no edge longer than max_step and original vertices kept", "[synth]") {
    const std::vector<std::array<double, 3>> sq{{0, 0, 0}, {1, 0, 0}, {1, 1, 1}};
    const auto open = densify(sq, false, 0.3);
    REQUIRE(open.front() == sq.front());
    REQUIRE(open.back() == sq.back());
    for (std::size_t i = 1; i < open.size(); ++i) {
        REQUIRE(len3(open[i - 1], open[i]) <= 0.3 + 1e-12);
    }
    const auto closed = densify(sq, true, 0.3);
    REQUIRE(closed.size() > open.size());
    REQUIRE(len3(closed.back(), closed.front()) <= 0.3 + 1e-12);
    REQUIRE(closed.back() != closed.front());
}

TEST_CASE("make_shape: curves are dense and closed curves do not repeat", "[synth]") {
    const Object o = GENERATE(Object::Cylinders, Object::TorusCut, Object::CTorus, Object::Roof,
                              Object::Piston, Object::Steps);
    const auto shape = make_shape(o);
    for (const auto& list : {shape->creases(), shape->outline()}) {
        for (const Curve& c : list) {
            INFO(to_string(o) << " " << c.label);
            for (std::size_t i = 1; i < c.pts.size(); ++i) {
                REQUIRE(len3(c.pts[i - 1], c.pts[i]) <= kCurveStep + 1e-9);
                REQUIRE(len3(c.pts[i - 1], c.pts[i]) > 1e-9);
            }
            if (c.closed) {
                REQUIRE(len3(c.pts.back(), c.pts.front()) <= kCurveStep + 1e-9);
                REQUIRE(len3(c.pts.back(), c.pts.front()) > 1e-9);
            }
        }
    }
}

TEST_CASE("make_shape: the scan region holds the footprint with plate around it", "[synth]") {
    const Object o = GENERATE(Object::Cylinders, Object::TorusCut, Object::CTorus, Object::Roof,
                              Object::Piston, Object::Steps);
    const auto shape = make_shape(o);
    const Rect r = shape->scan_region();
    for (const Curve& c : shape->outline()) {
        for (const auto& p : c.pts) {
            REQUIRE(p[0] > r.x0 + 1);
            REQUIRE(p[0] < r.x1 - 1);
            REQUIRE(p[1] > r.y0 + 1);
            REQUIRE(p[1] < r.y1 - 1);
        }
    }
    // The region's border is plate.
    for (int i = 0; i <= 100; ++i) {
        const double f = i / 100.0;
        REQUIRE(shape->height(r.x0 + f * (r.x1 - r.x0), r.y0) == 0);
        REQUIRE(shape->height(r.x0 + f * (r.x1 - r.x0), r.y1) == 0);
        REQUIRE(shape->height(r.x0, r.y0 + f * (r.y1 - r.y0)) == 0);
        REQUIRE(shape->height(r.x1, r.y0 + f * (r.y1 - r.y0)) == 0);
    }
}

TEST_CASE("Cylinders: flat tops and steep walls with feet on the plate", "[synth]") {
    const auto s = make_shape(Object::Cylinders);
    CHECK(s->height(25, 28) == 15);
    CHECK(s->height(25 + 11.9, 28) == 15);
    CHECK(s->height(68, 50) == 25);
    const double wall = s->height(25 + 12.5, 28);
    CHECK(wall == Approx(15 - 0.5 * wall_slope()));
    CHECK(s->height(25 + 12 + 15 / wall_slope() + 0.01, 28) == 0);
    CHECK(s->height(5, 5) == 0);
}

TEST_CASE("TorusCut: half torus with a cut face at x = 75 and a hole", "[synth]") {
    const auto s = make_shape(Object::TorusCut);
    CHECK(s->height(50 - 30, 45) == Approx(10)); // tube top
    CHECK(s->height(50, 45 + 30) == Approx(10));
    CHECK(s->height(50, 45) == 0); // hole: plate
    CHECK(s->height(50 + 25, 45 + 16.583123951777) == Approx(10).epsilon(1e-6));
    CHECK(s->height(50 + 30, 45) == 0); // beyond the cut face
    CHECK(s->height(50 + 25.5, 45) == Approx(std::sqrt(75.0) - 0.5 * wall_slope()));
    // Smooth part: the height changes continuously across the tube.
    double prev = s->height(50 - 39.9, 45), worst = 0;
    for (int i = 1; i <= 1000; ++i) {
        const double z = s->height(50 - 39.9 + 19.8 * i / 1000.0, 45);
        worst = std::max(worst, std::abs(z - prev));
        prev = z;
    }
    CHECK(worst < 0.2);
}

TEST_CASE("CTorus: whole ring cut open by a 60 deg gap; hole and gap are plate", "[synth]") {
    const auto s = make_shape(Object::CTorus);
    const double pi = 3.141592653589793;
    CHECK(s->height(50 - 30, 40) == Approx(10)); // tube top, opposite the gap
    CHECK(s->height(50, 40 + 30) == Approx(10));
    CHECK(s->height(50, 40 - 30) == Approx(10));
    CHECK(s->height(50, 40) == 0);      // the hole
    CHECK(s->height(50 + 30, 40) == 0); // the middle of the gap
    // Just inside the ring at 31 deg the torus; 1 mm into the gap at 30 deg the steep wall.
    const double a = 31 * pi / 180;
    CHECK(s->height(50 + 30 * std::cos(a), 40 + 30 * std::sin(a)) == Approx(10));
    const double b = 30 * pi / 180;
    const double wall = s->height(50 + 30 * std::cos(b) + 0.5 * std::sin(b),
                                  40 + 30 * std::sin(b) - 0.5 * std::cos(b));
    CHECK(wall == Approx(10 - 0.5 * wall_slope()));
    // One closed outline; a grid point is on the object when it is inside it.
    const auto outline = s->outline();
    REQUIRE(outline.size() == 1);
    REQUIRE(outline[0].closed);
    const auto& poly = outline[0].pts;
    auto inside = [&](double x, double y) {
        bool in = false;
        for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
            const auto& p = poly[i];
            const auto& q = poly[j];
            if ((p[1] > y) != (q[1] > y) && x < p[0] + (q[0] - p[0]) * (y - p[1]) / (q[1] - p[1])) {
                in = !in;
            }
        }
        return in;
    };
    int mismatches = 0, on_object = 0;
    for (int i = 0; i <= 200; ++i) {
        for (int j = 0; j <= 200; ++j) {
            const double x = 5 + 90.0 * i / 200, y = -5 + 90.0 * j / 200;
            const bool obj = s->height(x, y) > 0;
            on_object += obj ? 1 : 0;
            mismatches += obj != inside(x, y) ? 1 : 0;
        }
    }
    CHECK(on_object > 5000);
    CHECK(mismatches <= 2); // grid points between an arc and its chord (sagitta 5e-4 mm)
    const auto cr = s->creases();
    CHECK(by_label(cr, "cut-edge-a").kind == kUpper);
    CHECK(by_label(cr, "cut-foot-b").kind == kLower);
    CHECK(by_label(cr, "torus-inner-foot").kind == kLower);
}

TEST_CASE("Roof: oblique ridges and a lower valley with eaves at 12 mm", "[synth]") {
    const auto s = make_shape(Object::Roof);
    const auto cr = s->creases();
    const Curve& ridge = by_label(cr, "ridge-a");
    REQUIRE(ridge.kind == kUpper);
    const auto& a = ridge.pts.front();
    const auto& b = ridge.pts.back();
    const double ang = std::atan2(b[1] - a[1], b[0] - a[0]) * 180 / 3.141592653589793;
    CHECK(ang == Approx(25));
    CHECK(a[2] == Approx(12 + 10 * std::tan(35 * 3.141592653589793 / 180)));
    const Curve& valley = by_label(cr, "valley");
    CHECK(valley.kind == kLower);
    // Across the valley the surface is higher on both sides (concave).
    const auto& m = valley.pts[valley.pts.size() / 2];
    const double ux = std::cos(70 * 3.141592653589793 / 180),
                 uy = std::sin(70 * 3.141592653589793 / 180);
    const double z0 = s->height(m[0], m[1]);
    CHECK(s->height(m[0] + 0.5 * uy, m[1] - 0.5 * ux) > z0);
    CHECK(s->height(m[0] - 0.5 * uy, m[1] + 0.5 * ux) > z0);
    // Across a ridge the surface is lower on both sides (convex).
    const auto& r = ridge.pts[ridge.pts.size() / 2];
    const double nx = -std::sin(25 * 3.141592653589793 / 180),
                 ny = std::cos(25 * 3.141592653589793 / 180);
    CHECK(s->height(r[0] + 0.5 * nx, r[1] + 0.5 * ny) < r[2]);
    CHECK(s->height(r[0] - 0.5 * nx, r[1] - 0.5 * ny) < r[2]);
    CHECK(by_label(cr, "eave").pts.front()[2] == 12);
}

TEST_CASE("Piston: 79.9 mm diameter with chamfer and bowl and pockets", "[synth]") {
    const auto s = make_shape(Object::Piston);
    const auto cr = s->creases();
    const Curve& rim = by_label(cr, "chamfer-edge");
    const auto& p = rim.pts.front();
    CHECK(2 * std::hypot(p[0] - 50, p[1] - 40) == Approx(79.9));
    CHECK(s->height(50 + 30, 40) == 30);                    // crown
    CHECK(s->height(50, 40) == Approx(30 - 9));             // bowl bottom
    CHECK(s->height(50 + 10, 40) < 30);                     // inside the bowl
    CHECK(s->height(50 - 14, 40 + 25) == Approx(30 - 1.2)); // pocket floor
    CHECK(s->height(50 + 39.5, 40) == Approx(30 - 0.55));   // on the chamfer
    int upper = 0, lower = 0;
    for (const Curve& c : cr) {
        (c.kind == kUpper ? upper : lower)++;
    }
    CHECK(upper == 5); // crown edge, chamfer edge, bowl lip, two pocket rims
    CHECK(lower == 3); // foot, two pocket floors
}

TEST_CASE("Steps: risers and a slope with kinds from the profile turn", "[synth]") {
    const auto s = make_shape(Object::Steps);
    CHECK(s->height(15, 40) == 6);
    CHECK(s->height(35, 40) == 12);
    CHECK(s->height(50, 40) == 18);
    CHECK(s->height(64, 40) == Approx(18 - 8 * 10.0 / 16)); // on the slope
    CHECK(s->height(85, 40) == 4);
    const auto cr = s->creases();
    CHECK(by_label(cr, "profile-1").kind == kLower); // riser foot
    CHECK(by_label(cr, "profile-2").kind == kUpper); // riser top
    CHECK(by_label(cr, "profile-5").kind == kUpper); // slope start (going down)
    CHECK(by_label(cr, "profile-6").kind == kLower); // slope end
}
