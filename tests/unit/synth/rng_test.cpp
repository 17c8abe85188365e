// rng_test.cpp: the portable uniform and Gaussian mappings of synth/rng.hpp.
#include "scanpath/synth/rng.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using scanpath::synth::Rng;

TEST_CASE("Rng::uniform01: the top 53 bits of mt19937_64 as a fraction", "[synth]") {
    Rng r(5);
    std::mt19937_64 ref(5);
    double sum = 0;
    for (int i = 0; i < 100000; ++i) {
        const double u = r.uniform01();
        REQUIRE(u >= 0.0);
        REQUIRE(u < 1.0);
        REQUIRE(u == static_cast<double>(ref() >> 11) / 9007199254740992.0);
        sum += u;
    }
    CHECK(sum / 100000 == Approx(0.5).margin(0.005));
}

TEST_CASE("Rng::gaussian: zero mean and unit variance from Box-Muller pairs", "[synth]") {
    Rng r(11);
    const int n = 200000;
    double s1 = 0, s2 = 0, s4 = 0;
    int beyond3 = 0;
    for (int i = 0; i < n; ++i) {
        const double g = r.gaussian();
        REQUIRE(std::isfinite(g));
        s1 += g;
        s2 += g * g;
        s4 += g * g * g * g;
        beyond3 += std::abs(g) > 3;
    }
    CHECK(s1 / n == Approx(0).margin(0.01));
    CHECK(s2 / n == Approx(1).epsilon(0.01));
    CHECK(s4 / n == Approx(3).epsilon(0.05)); // kurtosis of a normal
    CHECK(beyond3 == Approx(0.0027 * n).epsilon(0.15));

    // The first two values are the cos and sin branches of one (u1, u2) pair.
    Rng a(3);
    std::mt19937_64 ref(3);
    const double u1 = 1.0 - static_cast<double>(ref() >> 11) * 0x1.0p-53;
    const double u2 = static_cast<double>(ref() >> 11) * 0x1.0p-53;
    const double rad = std::sqrt(-2 * std::log(u1));
    CHECK(a.gaussian() == rad * std::cos(6.283185307179586 * u2));
    CHECK(a.gaussian() == rad * std::sin(6.283185307179586 * u2));
}

TEST_CASE("splitmix64: distinct streams from nearby seeds", "[synth]") {
    using scanpath::synth::splitmix64;
    CHECK(splitmix64(1) != splitmix64(2));
    CHECK(splitmix64(0) == 0xE220A8397B1DCDAFULL); // published first output for state 0
}
