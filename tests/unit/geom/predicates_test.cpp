#include "scanpath/geom/predicates.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace scanpath::geom;

TEST_CASE("orient2d: exact on near-collinear points", "[geom]") {
    CHECK(orient2d(0, 0, 1, 0, 0.5, 1) == 1);
    CHECK(orient2d(0, 0, 1, 0, 0.5, -1) == -1);
    CHECK(orient2d(0, 0, 1, 1, 2, 2) == 0);
    // The classic failure of naive orientation: points on a line y = x near 0.5, perturbed
    // by ulps. Exact answers must be consistent under cyclic permutation.
    const double b = 0.5;
    for (int i = 0; i < 64; ++i)
        for (int j = 0; j < 64; ++j) {
            const double px = b + i * std::ldexp(1.0, -53), py = b + j * std::ldexp(1.0, -53);
            const int o1 = orient2d(px, py, 12, 12, 24, 24);
            const int o2 = orient2d(12, 12, 24, 24, px, py);
            const int o3 = orient2d(24, 24, px, py, 12, 12);
            REQUIRE(o1 == o2);
            REQUIRE(o2 == o3);
            REQUIRE(o1 == (j > i ? 1 : j < i ? -1 : 0));
        }
}

TEST_CASE("incircle: co-circular grid points are exactly on the circle", "[geom]") {
    CHECK(incircle(0, 0, 1, 0, 1, 1, 0, 1) == 0);
    CHECK(incircle(0, 0, 1, 0, 1, 1, 0.5, 0.5) == 1);
    CHECK(incircle(0, 0, 1, 0, 1, 1, 2, 2) == -1);
    const double s = 0.1; // not exactly representable
    CHECK(incircle(0, 0, 3 * s, 0, 3 * s, 3 * s, 0, 3 * s) ==
          incircle_exact(0, 0, 3 * s, 0, 3 * s, 3 * s, 0, 3 * s));
    std::mt19937_64 rng(3);
    for (int k = 0; k < 10000; ++k) {
        const double ox = 1e6 + static_cast<double>(rng() % 1000) * 0.1;
        const double oy = 1e6 + static_cast<double>(rng() % 1000) * 0.1;
        // a unit grid cell offset far from the origin: always co-circular
        REQUIRE(incircle(ox, oy, ox + 1, oy, ox + 1, oy + 1, ox, oy + 1) == 0);
    }
}
