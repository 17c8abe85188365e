// fit_test_util.hpp: known surfaces for the fit tests (seeded, deterministic).
#pragma once

#include "scanpath/fit/bspline.hpp"
#include "scanpath/fit/lsq_fit.hpp"

#include <cstdint>
#include <random>
#include <vector>

namespace scanpath::fit::testing {

// Our own mapping of mt19937_64 to [0, 1) (the standard distributions differ between libraries).
inline double unit(std::mt19937_64& g) {
    return static_cast<double>(g() >> 11) * 0x1.0p-53;
}

// Clamped knots of n points, degree p, with random inner knots (sorted, apart by >= 0.02).
inline std::vector<double> random_knots(int n, int p, std::mt19937_64& g) {
    std::vector<double> k = uniform_knots(n, p);
    const int spans = n - p;
    for (int i = 1; i < spans; ++i) {
        const double base = static_cast<double>(i) / spans;
        k[static_cast<std::size_t>(p + i)] = base + (unit(g) - 0.5) * 0.6 / spans;
    }
    return k;
}

// A random non-rational n × m surface of degree p, q over the domain (control heights in
// [-5, 5], non-uniform knots); weights all 1 unless `rational` (then in [0.5, 2]).
inline Surface random_surface(int n, int m, int p, int q, const Domain& dom, std::uint64_t seed,
                              bool rational = false) {
    std::mt19937_64 g(seed);
    auto U = random_knots(n, p, g);
    auto V = random_knots(m, q, g);
    Surface s = make_frame(p, q, U, V, {}, dom);
    for (auto& c : s.ctrl)
        c.z = 10 * unit(g) - 5;
    if (rational)
        for (auto& w : s.w)
            w = 0.5 + 1.5 * unit(g);
    return s;
}

} // namespace scanpath::fit::testing
