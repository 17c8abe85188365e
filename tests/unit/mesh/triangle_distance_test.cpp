#include "scanpath/mesh/triangle_distance.hpp"

#include <catch2/catch.hpp>

using namespace scanpath::mesh;

TEST_CASE("closest_point_on_triangle: regions", "[mesh]") {
    const V3 a{0, 0, 0}, b{2, 0, 0}, c{0, 2, 0};
    // Above the interior: straight down.
    V3 q = closest_point_on_triangle({0.5, 0.5, 3}, a, b, c);
    CHECK(q.x == Approx(0.5));
    CHECK(q.y == Approx(0.5));
    CHECK(q.z == 0);
    CHECK(point_triangle_dist2({0.5, 0.5, 3}, a, b, c) == Approx(9));
    // Vertex regions.
    q = closest_point_on_triangle({-1, -1, 1}, a, b, c);
    CHECK((q.x == 0 && q.y == 0));
    q = closest_point_on_triangle({5, -1, 0}, a, b, c);
    CHECK((q.x == 2 && q.y == 0));
    q = closest_point_on_triangle({-1, 5, 0}, a, b, c);
    CHECK((q.x == 0 && q.y == 2));
    // Edge regions: ab, ac, bc.
    q = closest_point_on_triangle({1, -3, 0}, a, b, c);
    CHECK(q.x == Approx(1));
    CHECK(q.y == Approx(0));
    q = closest_point_on_triangle({-3, 1, 0}, a, b, c);
    CHECK(q.x == Approx(0));
    CHECK(q.y == Approx(1));
    q = closest_point_on_triangle({2, 2, 1}, a, b, c);
    CHECK(q.x == Approx(1));
    CHECK(q.y == Approx(1));
    CHECK(point_triangle_dist2({2, 2, 1}, a, b, c) == Approx(3));
}

TEST_CASE("closest_point_on_triangle: degenerate triangles", "[mesh]") {
    // A point "triangle".
    const V3 p{1, 2, 3};
    CHECK(point_triangle_dist2({1, 2, 5}, p, p, p) == Approx(4));
    // A segment (collinear corners).
    const V3 a{0, 0, 0}, b{1, 0, 0}, c{2, 0, 0};
    CHECK(point_triangle_dist2({1.5, 1, 0}, a, b, c) == Approx(1));
    CHECK(point_triangle_dist2({3, 0, 0}, a, b, c) == Approx(1));
}
