// scene_test.cpp: ray casting against spheres and rectangles (synth/scene.hpp).
#include "scanpath/synth/scene.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace scanpath::synth;

TEST_CASE("ray_sphere_entry: a ray hits a far sphere at the analytic range", "[synth]") {
    const V3 c{7000, 0, 0};
    const double r = 50;
    // on the axis: the near pole
    CHECK(ray_sphere_entry({0, 0, 0}, {1, 0, 0}, c, r) == Approx(6950).epsilon(1e-14));
    // off the axis by angle a: t = D cos a - sqrt(r^2 - D^2 sin^2 a)
    const double a = GENERATE(0.001, 0.004, 0.007);
    const V3 d{std::cos(a), std::sin(a), 0};
    const double want =
        7000 * std::cos(a) - std::sqrt(r * r - 7000.0 * 7000 * std::sin(a) * std::sin(a));
    CHECK(ray_sphere_entry({0, 0, 0}, d, c, r) == Approx(want).epsilon(1e-12));
    // the hit point is on the sphere
    const double t = ray_sphere_entry({0, 0, 0}, d, c, r);
    CHECK(v_norm(v_sub(v_mul(d, t), c)) == Approx(r).epsilon(1e-10));
}

TEST_CASE("ray_sphere_entry: misses, and no hit from inside or behind", "[synth]") {
    const V3 c{100, 0, 0};
    CHECK(std::isinf(ray_sphere_entry({0, 0, 0}, v_unit({1, 0.6, 0}), c, 50)));
    CHECK(std::isinf(ray_sphere_entry({100, 0, 0}, {1, 0, 0}, c, 50))); // inside
    CHECK(std::isinf(ray_sphere_entry({0, 0, 0}, {-1, 0, 0}, c, 50)));  // behind
}

TEST_CASE("RayScene::cast: the nearest face wins; rectangle borders are inside", "[synth]") {
    RayScene s;
    const int wall = s.add_rect("wall", {10, -5, -5}, {0, 10, 0}, {0, 0, 10}, {-1, 0, 0});
    const int ball = s.add_sphere("ball", {6, 0, 0}, 1);
    s.set_adjacent(wall, ball);
    const Hit h = s.cast({0, 0, 0}, {1, 0, 0});
    CHECK(h.face == ball);
    CHECK(h.t == Approx(5));
    const Hit w = s.cast({0, 3, 0}, {1, 0, 0});
    CHECK(w.face == wall);
    CHECK(w.t == Approx(10));
    CHECK(s.cast({0, 5, 5}, {1, 0, 0}).face == wall); // the corner
    CHECK_FALSE(s.cast({0, 5.001, 0}, {1, 0, 0}).hit());
    CHECK(s.continuous(wall, ball));
    CHECK(s.continuous(ball, ball));
    const int other = s.add_sphere("other", {0, 20, 0}, 1);
    CHECK_FALSE(s.continuous(wall, other));
    CHECK(s.distance({10, 0, 8}) == Approx(3));
    CHECK(s.distance({6, 0, 2}) == Approx(1));
}
