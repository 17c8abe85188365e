// exp_table_test.cpp: exp_table against the C library's exp (within 2 ulp) and at the edges.
#include "scanpath/core/exp_table.hpp"
#include "scanpath/synth/rng.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace scanpath;

namespace {
double ulps(double a, double b) {
    return std::fabs(a - b) / (std::nextafter(std::fabs(b), INFINITY) - std::fabs(b));
}
} // namespace

TEST_CASE("exp_table: within 2 ulp of std::exp over the whole finite range", "[core]") {
    synth::Rng rng(7);
    double worst = 0;
    for (int i = 0; i < 200000; ++i) {
        // most draws where bend-detect uses it (-5, 0], the rest over (-708, 709)
        const double x = i % 4 ? -5 * rng.uniform01() : -708 + 1417 * rng.uniform01();
        worst = std::max(worst, ulps(exp_table(x), std::exp(x)));
    }
    // points next to the table's steps and the rounding boundaries
    for (int k = -2000; k <= 2000; ++k) {
        const double x = k * 0.6931471805599453 / 128;
        for (double y : {std::nextafter(x, -INFINITY), x, std::nextafter(x, INFINITY)})
            worst = std::max(worst, ulps(exp_table(y), std::exp(y)));
    }
    CHECK(worst <= 2.0);
    CHECK(exp_table(0.0) == 1.0);
    CHECK(exp_table(-0.0) == 1.0);
    CHECK(exp_table(1.0) == Approx(2.718281828459045).epsilon(1e-15));
}

TEST_CASE("exp_table: the edges of the range go to the C library", "[core]") {
    CHECK(exp_table(-800.0) == 0.0);
    CHECK(exp_table(-745.0) == std::exp(-745.0)); // subnormal
    CHECK(std::isinf(exp_table(800.0)));
    CHECK(std::isnan(exp_table(std::numeric_limits<double>::quiet_NaN())));
    CHECK(exp_table(-std::numeric_limits<double>::infinity()) == 0.0);
    // either side of the switch to the C library
    CHECK(ulps(exp_table(-707.9), std::exp(-707.9)) <= 2.0);
    CHECK(ulps(exp_table(708.9), std::exp(708.9)) <= 2.0);
}
