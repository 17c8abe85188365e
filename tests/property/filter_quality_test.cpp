// Acceptance 1 of issue 4: path-filter quality on generated profiles with σ = 0.025 mm noise
// (geom/profile_synth.hpp: flat runs, slopes, a 1 mm step, creases of 30° and 20°).
#include "scanpath/geom/profile_stats.hpp"
#include "scanpath/geom/profile_synth.hpp"
#include "scanpath/stages/path_filter.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace scanpath;
using namespace scanpath::geom;

namespace {

struct Run {
    Path raw, filtered, plain;
    std::vector<double> truth_z, truth_x;
};

Run run_profile(std::uint64_t seed, double spacing, double noise_z, double noise_xy) {
    Run r;
    TestProfileSpec spec;
    spec.spacing = spacing;
    spec.noise_z = noise_z;
    spec.noise_xy = noise_xy;
    spec.x0 = spacing / 2; // the step at x = 20 falls between two samples
    spec.seed = seed;
    r.raw = make_test_profile(spec, &r.truth_z, &r.truth_x);
    ProfileStatsAccumulator acc;
    acc.add_path(r.raw.points);
    const ProfileStats st = acc.result();
    PathFilterOptions opt;
    PathFilterScratch scratch;
    r.filtered = r.raw;
    filter_path(r.filtered, make_path_filter_params(opt, st), scratch);
    opt.plain = true;
    r.plain = r.raw;
    filter_path(r.plain, make_path_filter_params(opt, st), scratch);
    return r;
}

double flat_rms(const Path& p, const Run& r, double margin) {
    double s = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < p.points.size(); ++i) {
        const double x = r.truth_x[i];
        for (const auto& [a, b] : test_profile_truth().flats)
            if (x >= a + margin && x <= b - margin) {
                const double e = p.points[i].z - r.truth_z[i];
                s += e * e;
                ++n;
            }
    }
    return std::sqrt(s / static_cast<double>(n));
}

// 10–90 % rise width of the step, by linear interpolation along x.
double rise_width(const Path& p) {
    const auto& t = test_profile_truth();
    const double lo = test_profile_height(t.step_x - 0.01);
    const double h = t.step_height;
    auto crossing = [&](double level) {
        // the last upward crossing of `level` before the step + 1 mm, starting 1 mm before it
        double best = t.step_x;
        for (std::size_t i = 1; i < p.points.size(); ++i) {
            const auto &a = p.points[i - 1], &b = p.points[i];
            if (a.x < t.step_x - 1 || b.x > t.step_x + 1)
                continue;
            if (a.z < level && b.z >= level)
                best = a.x + (level - a.z) / (b.z - a.z) * (b.x - a.x);
        }
        return best;
    };
    return crossing(lo + 0.9 * h) - crossing(lo + 0.1 * h);
}

// Crease position: best continuous two-piece linear (hinge) fit within ±2 mm of the truth.
double hinge_position(const Path& p, double c_true, double spacing) {
    double best_c = c_true, best_sse = 1e300;
    for (double c = c_true - 0.5; c <= c_true + 0.5 + 1e-12; c += spacing / 20) {
        // z = a + b (x − c) + d max(0, x − c): normal equations 3×3
        double A[3][3] = {}, B[3] = {};
        for (const auto& q : p.points) {
            if (std::fabs(q.x - c_true) > 2.0)
                continue;
            const double f[3] = {1, q.x - c, std::max(0.0, q.x - c)};
            for (int i = 0; i < 3; ++i) {
                B[i] += f[i] * q.z;
                for (int j = 0; j < 3; ++j)
                    A[i][j] += f[i] * f[j];
            }
        }
        // solve by Cramer's rule
        auto det3 = [](double M[3][3]) {
            return M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) -
                   M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
                   M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
        };
        const double D = det3(A);
        if (std::fabs(D) < 1e-300)
            continue;
        double sol[3];
        for (int k = 0; k < 3; ++k) {
            double M[3][3];
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j)
                    M[i][j] = j == k ? B[i] : A[i][j];
            sol[k] = det3(M) / D;
        }
        double sse = 0;
        for (const auto& q : p.points) {
            if (std::fabs(q.x - c_true) > 2.0)
                continue;
            const double m = sol[0] + sol[1] * (q.x - c) + sol[2] * std::max(0.0, q.x - c);
            sse += (q.z - m) * (q.z - m);
        }
        if (sse < best_sse) {
            best_sse = sse;
            best_c = c;
        }
    }
    return best_c;
}

} // namespace

TEST_CASE("path_filter: flat-run noise drops by at least 40% (sigma 0.025 mm)", "[property]") {
    const double spacing = GENERATE(0.05, 0.1, 0.2);
    double raw = 0, filt = 0;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        const Run r = run_profile(seed, spacing, 0.025, 0);
        raw += flat_rms(r.raw, r, 0.5);
        filt += flat_rms(r.filtered, r, 0.5);
    }
    INFO("spacing " << spacing << ": flat RMS raw " << raw / 20 << ", filtered " << filt / 20
                    << ", drop " << 100 * (1 - filt / raw) << "%");
    CHECK(filt <= 0.6 * raw);
}

TEST_CASE("path_filter: a step keeps its rise width, the plain low-pass smears it", "[property]") {
    const double spacing = GENERATE(0.05, 0.1, 0.2);
    double raw = 0, filt = 0, plain = 0;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        const Run r = run_profile(seed, spacing, 0.025, 0);
        raw += rise_width(r.raw);
        filt += rise_width(r.filtered);
        plain += rise_width(r.plain);
    }
    INFO("spacing " << spacing << ": 10-90% rise width raw " << raw / 20 << ", filtered "
                    << filt / 20 << ", plain low-pass " << plain / 20);
    CHECK(filt <= 1.2 * raw);
    CHECK(plain > 1.2 * raw);
    CHECK(plain > filt);
}

TEST_CASE("path_filter: creases move by less than one sample spacing", "[property]") {
    // The crease position is estimated by a hinge fit (continuous two-piece line) within ±2 mm;
    // the filter's movement is the change of that estimate from the raw to the filtered
    // profile. The estimate's own error against the truth is bounded too (noise included).
    const double spacing = GENERATE(0.05, 0.1, 0.2);
    double worst = 0, sum = 0, worst_truth_raw = 0, worst_truth = 0;
    int n = 0;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        const Run r = run_profile(seed, spacing, 0.025, 0);
        for (const auto& c : test_profile_truth().creases) {
            const double hr = hinge_position(r.raw, c.x, spacing);
            const double hf = hinge_position(r.filtered, c.x, spacing);
            const double d = std::fabs(hf - hr);
            worst = std::max(worst, d);
            worst_truth_raw = std::max(worst_truth_raw, std::fabs(hr - c.x));
            worst_truth = std::max(worst_truth, std::fabs(hf - c.x));
            sum += d;
            ++n;
        }
    }
    INFO("spacing " << spacing << ": crease shift by the filter mean " << sum / n << ", max "
                    << worst << "; max error vs truth raw " << worst_truth_raw << ", filtered "
                    << worst_truth);
    CHECK(worst < spacing);
    CHECK(worst_truth <= worst_truth_raw + spacing);
}

TEST_CASE("path_filter: noise-free creases and slopes are kept exactly or nearly", "[property]") {
    const double spacing = GENERATE(0.05, 0.1, 0.2);
    const Run r = run_profile(1, spacing, 0, 0);
    double worst = 0;
    for (const auto& c : test_profile_truth().creases)
        worst = std::max(worst, std::fabs(hinge_position(r.filtered, c.x, spacing) - c.x));
    INFO("spacing " << spacing << ": noise-free crease shift " << worst);
    CHECK(worst < 0.5 * spacing);
    // linear parts away from creases and the step are unchanged (symmetric windows)
    for (std::size_t i = 0; i < r.raw.points.size(); ++i) {
        const double x = r.truth_x[i];
        bool near = std::fabs(x - test_profile_truth().step_x) < 2 * spacing;
        for (const auto& c : test_profile_truth().creases)
            near = near || std::fabs(x - c.x) < 2 * spacing;
        if (!near)
            REQUIRE(r.filtered.points[i].z == Approx(r.raw.points[i].z).margin(1e-9));
    }
}

TEST_CASE("path_filter: x-y noise on a straight path drops, ends stay", "[property]") {
    // dense sampling (spacing 0.02 mm ≤ d_a) with x-y noise 0.005 mm: the gravitation filter
    // is active; the perpendicular (y) scatter must drop and the ends must not move.
    double raw = 0, filt = 0;
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        TestProfileSpec spec;
        spec.spacing = 0.02;
        spec.noise_xy = 0.005;
        spec.seed = seed;
        Path p = make_test_profile(spec);
        ProfileStatsAccumulator acc;
        acc.add_path(p.points);
        PathFilterOptions opt;
        opt.z = false;
        PathFilterScratch scratch;
        Path f = p;
        filter_path(f, make_path_filter_params(opt, acc.result()), scratch);
        REQUIRE(f.points.front().x == p.points.front().x);
        REQUIRE(f.points.back().y == p.points.back().y);
        for (std::size_t i = 0; i < p.points.size(); ++i) {
            raw += p.points[i].y * p.points[i].y;
            filt += f.points[i].y * f.points[i].y;
            REQUIRE(f.points[i].z == p.points[i].z);
        }
    }
    INFO("y RMS raw " << std::sqrt(raw) << " filtered " << std::sqrt(filt));
    CHECK(filt < 0.8 * raw);
}
