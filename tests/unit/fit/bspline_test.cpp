#include "scanpath/fit/bspline.hpp"

#include <catch2/catch.hpp>

#include <cmath>

#include "unit/fit/fit_test_util.hpp"

using namespace scanpath::fit;

TEST_CASE("uniform_knots: clamped and valid", "[fit]") {
    const auto k = uniform_knots(8, 3);
    REQUIRE(k.size() == 12);
    CHECK(k[3] == 0.0);
    CHECK(k[4] == 0.2);
    CHECK(k[8] == 1.0);
    CHECK(valid_knots(k, 8, 3));
    CHECK_FALSE(valid_knots(k, 7, 3));
    auto bad = k;
    bad[5] = bad[4] - 0.01; // decreasing
    CHECK_FALSE(valid_knots(bad, 8, 3));
    auto tooMany = uniform_knots(8, 2);
    tooMany[3] = tooMany[4] = tooMany[5] = 0.4; // multiplicity 3 > p
    CHECK_FALSE(valid_knots(tooMany, 8, 2));
}

TEST_CASE("find_span: knots[s] <= u < knots[s+1], u = 1 in the last span", "[fit]") {
    const std::vector<double> k{0, 0, 0, 0, 0.25, 0.5, 0.5, 0.75, 1, 1, 1, 1};
    const int n = 8, p = 3;
    CHECK(find_span(k, n, p, 0.0) == 3);
    CHECK(find_span(k, n, p, 0.3) == 4);
    CHECK(find_span(k, n, p, 0.5) == 6);
    CHECK(find_span(k, n, p, 0.99) == 7);
    CHECK(find_span(k, n, p, 1.0) == 7);
    CHECK(find_span(k, n, p, 1.5) == 7);
    CHECK(find_span(k, n, p, -1.0) == 3);
}

TEST_CASE("basis_derivs: partition of unity, derivatives sum to zero, match differences", "[fit]") {
    std::mt19937_64 g(7);
    const int p = GENERATE(1, 2, 3, 5);
    const int n = 9;
    const auto k = testing::random_knots(n, p, g);
    for (int t = 0; t < 50; ++t) {
        const double u = testing::unit(g);
        const int s = find_span(k, n, p, u);
        std::array<BasisRow, 3> b{}, bp{}, bm{};
        basis_derivs(k, p, s, u, 2, b);
        double sum0 = 0, sum1 = 0, sum2 = 0;
        for (int r = 0; r <= p; ++r) {
            CHECK(b[0][r] >= 0);
            sum0 += b[0][r];
            sum1 += b[1][r];
            sum2 += b[2][r];
        }
        CHECK(sum0 == Approx(1.0).epsilon(1e-14));
        CHECK(std::abs(sum1) < 1e-9);
        CHECK(std::abs(sum2) < 1e-7);
        // first derivative against a central difference within the span
        const double h = 1e-6;
        if (u - h > k[s] && u + h < k[s + 1]) {
            basis_derivs(k, p, s, u + h, 0, bp);
            basis_derivs(k, p, s, u - h, 0, bm);
            for (int r = 0; r <= p; ++r)
                CHECK(b[1][r] == Approx((bp[0][r] - bm[0][r]) / (2 * h)).margin(1e-4));
        }
    }
}

TEST_CASE("evaluate_derivs: rational derivatives match finite differences", "[fit]") {
    const Domain dom{0, 0, 10, 20};
    const bool rational = GENERATE(false, true);
    const Surface s = testing::random_surface(6, 7, 3, 2, dom, 11, rational);
    std::mt19937_64 g(3);
    const double h = 1e-5;
    for (int t = 0; t < 30; ++t) {
        const double u = 0.05 + 0.9 * testing::unit(g), v = 0.05 + 0.9 * testing::unit(g);
        const SurfacePoint d = evaluate_derivs(s, u, v);
        const Vec3 e = evaluate(s, u, v);
        CHECK(d.s.z == Approx(e.z).epsilon(1e-13));
        const Vec3 du = (1 / (2 * h)) * (evaluate(s, u + h, v) - evaluate(s, u - h, v));
        const Vec3 dv = (1 / (2 * h)) * (evaluate(s, u, v + h) - evaluate(s, u, v - h));
        CHECK(d.su.z == Approx(du.z).margin(1e-4 * (1 + std::abs(du.z))));
        CHECK(d.sv.z == Approx(dv.z).margin(1e-4 * (1 + std::abs(dv.z))));
        CHECK(d.su.x == Approx(du.x).margin(1e-4 * (1 + std::abs(du.x))));
        const SurfacePoint a = evaluate_derivs(s, u + h, v), b = evaluate_derivs(s, u - h, v);
        CHECK(d.suu.z ==
              Approx((a.su.z - b.su.z) / (2 * h)).margin(1e-3 * (1 + std::abs(d.suu.z))));
        CHECK(d.suv.z ==
              Approx((a.sv.z - b.sv.z) / (2 * h)).margin(1e-3 * (1 + std::abs(d.suv.z))));
    }
}

TEST_CASE("evaluate: a non-rational height field keeps x, y affine in u, v (Greville)", "[fit]") {
    const Domain dom{-3, 5, 10, 20};
    const Surface s = testing::random_surface(8, 8, 3, 3, dom, 5);
    for (double u : {0.0, 0.13, 0.5, 0.77, 1.0})
        for (double v : {0.0, 0.4, 1.0}) {
            const Vec3 e = evaluate(s, u, v);
            CHECK(e.x == Approx(dom.x(u)).margin(1e-12));
            CHECK(e.y == Approx(dom.y(v)).margin(1e-12));
        }
}
