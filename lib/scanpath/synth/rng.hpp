// rng.hpp: portable, seeded random numbers for the synthetic scan generator.
//
// std::uniform_real_distribution and std::normal_distribution are implementation-defined and
// differ between standard libraries, so a seed would not give the same scan everywhere. This
// file maps std::mt19937_64 (whose output sequence the standard fixes) to [0,1) and to N(0,1)
// itself.
//
// Determinism: uniform01 is exact integer arithmetic; gaussian uses std::log, std::sqrt,
//              std::cos, std::sin (sqrt is exact IEEE; the others agree across glibc versions
//              in practice, but are not guaranteed correctly rounded by every libm).
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

namespace scanpath::synth {

// splitmix64: decorrelates derived seeds (e.g. one stream for noise, one for spacing).
// Ref: Steele, Lea, Flood, "Fast splittable pseudorandom number generators", OOPSLA 2014.
inline std::uint64_t splitmix64(std::uint64_t x) {
    x += 0x9E3779B97F4A7C15ULL;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
    return x ^ (x >> 31);
}

class Rng {
public:
    explicit Rng(std::uint64_t seed) : engine_(seed) {}

    // Uniform on [0, 1): the top 53 bits of one 64-bit draw, times 2^-53.
    double uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

    // Uniform on [lo, hi).
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }

    // Standard normal by the Box-Muller transform; values come in pairs (cos, then sin branch).
    double gaussian() {
        if (has_spare_) {
            has_spare_ = false;
            return spare_;
        }
        constexpr double kTwoPi = 6.283185307179586476925286766559;
        const double u1 = 1.0 - uniform01(); // (0, 1]: log stays finite
        const double u2 = uniform01();
        const double r = std::sqrt(-2.0 * std::log(u1));
        const double a = kTwoPi * u2;
        spare_ = r * std::sin(a);
        has_spare_ = true;
        return r * std::cos(a);
    }

private:
    std::mt19937_64 engine_;
    double spare_ = 0;
    bool has_spare_ = false;
};

} // namespace scanpath::synth
