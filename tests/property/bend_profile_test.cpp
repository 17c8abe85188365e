// bend-detect on generated profiles (geom/profile_synth.hpp): every crease and both edges of
// the step found with the right kind within two sample spacings, nothing on the flat runs.
#include "scanpath/geom/bend_selection.hpp"
#include "scanpath/geom/profile_stats.hpp"
#include "scanpath/geom/profile_synth.hpp"
#include "scanpath/stages/bend_detect.hpp"
#include "scanpath/stages/path_filter.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>

using namespace scanpath;
using namespace scanpath::geom;

namespace {

struct Expected {
    double x;
    FeatureKind kind;
};

std::vector<Expected> expected(double spacing) {
    std::vector<Expected> e;
    // [A]'s fuzzy sets rate a 20° bend at 0.18: only the 30° creases count as sharp
    for (const auto& c : test_profile_truth().creases)
        if (c.angle_deg >= 30)
            e.push_back({c.x, c.kind});
    const double sx = test_profile_truth().step_x;
    e.push_back({sx - spacing / 2, FeatureKind::Lower}); // foot of the step
    e.push_back({sx + spacing / 2, FeatureKind::Upper}); // its top edge
    return e;
}

struct Outcome {
    int found = 0, total = 0, false_marks = 0, smooth_points = 0;
    std::string log;
};

Outcome detect(double spacing, double noise, std::uint64_t seed, bool filter) {
    TestProfileSpec spec;
    spec.spacing = spacing;
    spec.noise_z = noise;
    spec.x0 = spacing / 2;
    spec.seed = seed;
    Path p = make_test_profile(spec);
    ProfileStatsAccumulator acc;
    acc.add_path(p.points);
    const ProfileStats st = acc.result();
    if (filter) {
        PathFilterScratch s;
        filter_path(p, make_path_filter_params(PathFilterOptions{}, st), s);
    }
    BendDetectOptions opt;
    const BendParams prm = make_bend_params(opt, st);
    BendValuations v;
    detect_bends(p.points, prm, v);
    Outcome o;
    std::ostringstream log;
    const auto exp = expected(spacing);
    for (const auto& e : exp) {
        ++o.total;
        bool ok = false;
        for (const auto& q : p.points)
            ok = ok || (q.feature == e.kind && std::fabs(q.x - e.x) <= 2 * spacing + 1e-9);
        o.found += ok;
        if (!ok)
            log << "missed " << (e.kind == FeatureKind::Upper ? "upper" : "lower") << " at " << e.x
                << "; ";
    }
    for (const auto& q : p.points) {
        bool near = false;
        for (const auto& c : test_profile_truth().creases)
            near = near || std::fabs(q.x - c.x) <= 2 * spacing + 1e-9;
        for (const auto& e : exp)
            near = near || std::fabs(q.x - e.x) <= 2 * spacing + 1e-9;
        if (near)
            continue;
        ++o.smooth_points;
        if (q.feature != FeatureKind::None) {
            ++o.false_marks;
            log << "false " << static_cast<int>(q.feature) << " at " << q.x << "; ";
        }
    }
    o.log = log.str();
    return o;
}

} // namespace

TEST_CASE("bend_detect: noise-free profile, every bend found", "[property]") {
    const double spacing = GENERATE(0.05, 0.1, 0.2, 0.4);
    const Outcome o = detect(spacing, 0, 1, false);
    INFO("spacing " << spacing << ": " << o.log);
    CHECK(o.found == o.total);
    CHECK(o.false_marks == 0);
}

TEST_CASE("bend_detect: noisy profile (0.01 mm) after path-filter", "[property]") {
    // [A]'s constants need the sample spacing well above the noise: at 0.15–0.25 mm (15–25 ×
    // the noise) the acceptance bars hold; at 0.1 mm the turning-angle noise (≈ 10°) lets
    // ~2.5% of the slope points through, and from 0.3 mm on a 30° crease between two samples
    // splits into two ~15° turns and is missed now and then (docs/filter-and-bends.md).
    const double spacing = GENERATE(0.1, 0.15, 0.2, 0.25);
    const double max_false = spacing < 0.12 ? 0.05 : 0.02;
    int found = 0, total = 0, fm = 0, sp = 0;
    std::string log;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        const Outcome o = detect(spacing, 0.01, seed, true);
        found += o.found;
        total += o.total;
        fm += o.false_marks;
        sp += o.smooth_points;
        if (!o.log.empty())
            log += "seed " + std::to_string(seed) + ": " + o.log + "\n";
    }
    INFO("spacing " << spacing << ": found " << found << "/" << total << ", false " << fm << "/"
                    << sp << "\n"
                    << log);
    CHECK(found >= 0.95 * total);
    CHECK(fm <= max_false * sp);
}
