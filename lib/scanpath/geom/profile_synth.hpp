// profile_synth.hpp: a generated test profile with known truth, for the filter and bend tests
// and the benchmark (not a scan simulator: see synth/ for whole scans).
//
// The profile runs along x (y constant) over [0, 40] mm, projected sampling at a constant
// spacing (optionally jittered), z = test_profile_height(x) + Gaussian noise:
//     flat 0 on [0, 8); crease (lower) at 8; slope up at 30° to x = 12; crease (upper) at 12;
//     flat on [12, 20); step up by 1 mm at x = 20; flat on [20, 26); crease (upper) at 26;
//     slope down at 20° to x = 32; crease (lower) at 32; flat on [32, 40].
// Units: mm. Determinism: std::mt19937_64 with our own [0,1) map and Box–Muller.
#pragma once

#include "scanpath/core/types.hpp"

#include <cstdint>
#include <random>
#include <vector>

namespace scanpath::geom {

struct ProfileCrease {
    double x = 0;
    FeatureKind kind = FeatureKind::None;
    double angle_deg = 0; // turning angle of the profile there
};

struct TestProfileTruth {
    std::vector<ProfileCrease> creases;           // in x order
    double step_x = 20, step_height = 1;          // the vertical step
    std::vector<std::pair<double, double>> flats; // flat runs [a, b]
    double length = 40;
};

const TestProfileTruth& test_profile_truth();
double test_profile_height(double x);

struct TestProfileSpec {
    double spacing = 0.1; // mm along x
    double noise_z = 0;   // Gaussian σ in z, mm
    double noise_xy = 0;  // Gaussian σ in x and in y, mm
    double jitter = 0;    // relative uniform jitter of the sample positions (0..0.45)
    double y = 0;
    double x0 = 0; // offset of the first sample (the step falls between samples)
    std::uint64_t seed = 1;
};

// make_test_profile: one path. truth_z (if given) receives the noise-free height at each
// sample's true x; truth_x the true x.
Path make_test_profile(const TestProfileSpec& spec, std::vector<double>* truth_z = nullptr,
                       std::vector<double>* truth_x = nullptr);

// Seeded normal and uniform numbers (exposed for tests that add their own noise).
class ProfileRng {
public:
    explicit ProfileRng(std::uint64_t seed) : engine_(seed) {}
    double uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
    double normal();

private:
    std::mt19937_64 engine_;
    double spare_ = 0;
    bool have_spare_ = false;
};

} // namespace scanpath::geom
