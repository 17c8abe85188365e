#include "scanpath/stages/scanpath_split.hpp"
#include "scanpath/synth/rng.hpp"
#include "scanpath/synth/synth.hpp"

#include <catch2/catch.hpp>
#include <spdlog/sinks/null_sink.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <set>

using namespace scanpath;
using P3 = std::array<double, 3>;

namespace {

struct PR {
    double precision, recall;
    std::size_t predicted, truth;
};

PR score(const std::vector<std::uint32_t>& path_start, const std::vector<std::uint32_t>& path_id) {
    std::set<std::uint32_t> pred(path_start.begin(), path_start.end());
    pred.erase(0);
    std::set<std::uint32_t> truth;
    for (std::size_t i = 1; i < path_id.size(); ++i)
        if (path_id[i] != path_id[i - 1])
            truth.insert(static_cast<std::uint32_t>(i));
    std::size_t tp = 0;
    for (auto b : pred)
        tp += truth.count(b);
    return {pred.empty() ? 1.0 : double(tp) / double(pred.size()),
            truth.empty() ? 1.0 : double(tp) / double(truth.size()), pred.size(), truth.size()};
}

std::vector<std::uint32_t> starts_of(const std::vector<P3>& pts, SplitOptions opt = {}) {
    return split_paths(pts, opt).path_start;
}

} // namespace

TEST_CASE("split_paths: generated scans reach precision and recall 0.99", "[stages][split]") {
    using synth::Object;
    using synth::Strategy;
    const auto object = GENERATE(Object::Cylinders, Object::TorusCut, Object::Roof, Object::Piston);
    const auto strategy = GENERATE(Strategy::Raster, Strategy::ZigZag, Strategy::Oblique);
    const double noise = GENERATE(0.0, 0.025);
    synth::ScanSpec spec;
    spec.object = object;
    spec.strategy = strategy;
    spec.target_points = 50000;
    spec.noise_xy = spec.noise_z = noise;
    spec.seed = 17;
    const auto scan = synth::generate_scan(spec);
    REQUIRE(scan.points.size() >= 50000);
    const auto res = split_paths(scan.points, SplitOptions{});
    const PR pr = score(res.path_start, scan.path_id);
    INFO(synth::to_string(object) << " " << synth::to_string(strategy) << " noise " << noise
                                  << ": predicted " << pr.predicted << ", true " << pr.truth);
    CHECK(pr.precision >= 0.99);
    CHECK(pr.recall >= 0.99);
}

TEST_CASE("split_paths: a second raster crossing at 90 degrees splits only at true breaks",
          "[stages][split]") {
    const double noise = GENERATE(0.0, 0.025);
    const bool nonuniform = GENERATE(false, true);
    synth::ScanSpec spec;
    spec.object = GENERATE(synth::Object::Cylinders, synth::Object::Piston);
    spec.strategy = synth::Strategy::CrossRaster;
    spec.target_points = 60000;
    spec.noise_xy = spec.noise_z = noise;
    spec.nonuniform = nonuniform;
    spec.seed = 5;
    const auto scan = synth::generate_scan(spec);
    const auto res = split_paths(scan.points, SplitOptions{});
    const PR pr = score(res.path_start, scan.path_id);
    INFO("noise " << noise << " nonuniform " << nonuniform << ": predicted " << pr.predicted
                  << ", true " << pr.truth);
    CHECK(pr.precision == 1.0);
    CHECK(pr.recall >= 0.99);
}

TEST_CASE("split_paths: noisy oblique scans of curved and L-shaped outlines reach 0.995",
          "[stages][split]") {
    // The class of issue 17 item 4: 0.025 mm noise, oblique lines at several angles, the
    // rectangular scan region and two discs (every line starts and ends inside the scan). Seed
    // 7 on the box at 50 deg, and seed 1 on the discs at 70 deg, gave false breaks before
    // 2026-12-20 (a carriage return taken as the reference chord; a self-crossing on a wall).
    synth::ScanSpec spec;
    spec.object = GENERATE(synth::Object::CTorus, synth::Object::TorusCut, synth::Object::Cylinders,
                           synth::Object::Roof);
    spec.angle_deg = GENERATE(15.0, 30.0, 50.0, 70.0);
    spec.clip_radius = GENERATE(0.0, 25.0, 40.0);
    spec.nonuniform = spec.clip_radius == 40.0;
    spec.strategy = synth::Strategy::Oblique;
    spec.target_points = 50000;
    spec.noise_xy = spec.noise_z = 0.025;
    spec.seed = spec.clip_radius > 0 ? 1 : 7;
    const auto scan = synth::generate_scan(spec);
    const PR pr = score(starts_of(scan.points), scan.path_id);
    INFO(synth::to_string(spec.object)
         << " angle " << spec.angle_deg << " disc " << spec.clip_radius << ": predicted "
         << pr.predicted << ", true " << pr.truth);
    CHECK(pr.precision >= 0.995);
    CHECK(pr.recall >= 0.995);
}

TEST_CASE("split_paths: noisy oblique scans sampled at 3 sigma_xy reach 0.995", "[stages][split]") {
    // 500k points: steps of 0.076-0.090 mm against σ_xy = 0.025 mm. A point thrown back by
    // the noise made a false break about once in 50k steps before 2026-12-20 (roof 0.9834).
    synth::ScanSpec spec;
    spec.object = GENERATE(synth::Object::CTorus, synth::Object::TorusCut, synth::Object::Cylinders,
                           synth::Object::Roof);
    spec.strategy = synth::Strategy::Oblique;
    spec.target_points = 500000;
    spec.noise_xy = spec.noise_z = 0.025;
    const auto scan = synth::generate_scan(spec);
    const PR pr = score(starts_of(scan.points), scan.path_id);
    INFO(synth::to_string(spec.object) << ": predicted " << pr.predicted << ", true " << pr.truth);
    CHECK(pr.precision >= 0.995);
    CHECK(pr.recall >= 0.995);
}

namespace {

// A run of `count` points of a scan line: x = x0 + dx·m, z = z0 + dz·m (m = 0, 1, ...).
struct Run {
    int count;
    double x0, dx, z0, dz;
};

// 40 raster lines along +x, 0.5 apart, each made of `runs`, with noise σ = 0.025 in x, y and
// z (seeded): the split must find every line start and no other break.
void check_exact_breaks(std::uint64_t seed, const std::vector<Run>& runs) {
    synth::Rng rng(seed);
    std::vector<P3> pts;
    std::vector<std::uint32_t> truth;
    for (std::uint32_t j = 0; j < 40; ++j)
        for (const Run& r : runs)
            for (int m = 0; m < r.count; ++m) {
                const double dx = 0.025 * rng.gaussian(), dy = 0.025 * rng.gaussian();
                pts.push_back(
                    {r.x0 + r.dx * m + dx, 0.5 * j + dy, r.z0 + r.dz * m + 0.025 * rng.gaussian()});
                truth.push_back(j);
            }
    const PR pr = score(starts_of(pts), truth);
    INFO("seed " << seed << ": predicted " << pr.predicted << ", true " << pr.truth);
    CHECK(pr.precision == 1.0);
    CHECK(pr.recall == 1.0);
}

} // namespace

TEST_CASE("split_paths: a line ending down a steep wall keeps its last step onto the plate",
          "[stages][split]") {
    // Along the top, down a wall whose x-y steps (0.01) are below the noise, one step onto
    // the plate, then the carriage return. No chord back is long against the noise at the
    // last step, and the chord ahead starts with the carriage return: judged against it the
    // last step looked like a reversal (half of the breaks were false before 2026-12-20).
    check_exact_breaks(GENERATE(1, 2, 3, 4, 5),
                       {{16, 0, 0.2, 5, 0}, {8, 3.01, 0.01, 4.4, -0.6}, {1, 3.38, 0, 0, 0}});
}

TEST_CASE("split_paths: a noisy line climbing a steep wall is not cut where it crosses itself",
          "[stages][split]") {
    // Along the plate, a long step onto the wall's foot, up the wall with x-y steps of 0.005
    // (20 points inside the noise), along the top. The wall's edges cross the long step more
    // than 10 points later at a z far from its own: the crossing check cut it before
    // 2026-12-20.
    check_exact_breaks(GENERATE(1, 2, 3, 4, 5),
                       {{16, 0, 0.2, 0, 0}, {20, 3.4, 0.005, 0, 0.25}, {9, 3.7, 0.2, 5, 0}});
}

TEST_CASE("split_paths: serpentine whose line step equals the in-line spacing", "[stages][split]") {
    std::vector<P3> pts;
    std::vector<std::uint32_t> truth;
    for (int line = 0; line < 6; ++line)
        for (int k = 0; k < 8; ++k) {
            const int j = line % 2 ? 7 - k : k;
            pts.push_back({line * 50.0, j * 50.0, 6.5 + 0.001 * ((k * 7 + line) % 5)});
            truth.push_back(static_cast<std::uint32_t>(line));
        }
    const PR pr = score(starts_of(pts), truth);
    CHECK(pr.precision == 1.0);
    CHECK(pr.recall == 1.0);
    SplitOptions literal;
    literal.break_on_turn = false;
    CHECK(starts_of(pts, literal).size() == 1); // the paper's rule 1 alone joins everything
}

TEST_CASE("split_paths: a U-turn sampled by several points stays one path", "[stages][split]") {
    std::vector<P3> pts;
    for (int k = 0; k < 20; ++k)
        pts.push_back({k * 0.2, 0, 0});
    for (int a = 1; a < 12; ++a) { // semicircle of radius 0.5 sampled every 15 degrees
        const double t = -M_PI / 2 + a * M_PI / 12;
        pts.push_back({3.8 + 0.5 * std::cos(t), 0.5 + 0.5 * std::sin(t), 0});
    }
    for (int k = 0; k < 20; ++k)
        pts.push_back({3.8 - k * 0.2, 1.0, 0});
    CHECK(starts_of(pts).size() == 1);
}

TEST_CASE("split_paths: reversal and carriage return break, repeated points do not",
          "[stages][split]") {
    std::vector<P3> pts;
    for (int k = 0; k < 10; ++k)
        pts.push_back({k * 0.2, 0, 1});
    pts.push_back(pts.back()); // repeated point
    for (int k = 0; k < 10; ++k)
        pts.push_back({k * 0.2, 0.5, 1}); // carriage return
    for (int k = 0; k < 10; ++k)
        pts.push_back({1.8 - k * 0.2, 0.6, 1}); // short reversal
    const auto s = starts_of(pts);
    REQUIRE(s.size() == 3);
    CHECK(s[1] == 11);
    CHECK(s[2] == 21);
}

TEST_CASE("split_paths: crossing check removes a long wrong edge", "[stages][split]") {
    // Path A along x at z = 0 with a long forward gap; path B along y at z = 5 crossing the
    // gap. The gap edge is collinear (kept by rule 2) but its z at the crossing is far off.
    std::vector<P3> pts;
    for (int k = 0; k < 10; ++k)
        pts.push_back({k * 0.2, 0, 0});
    for (int k = 0; k < 10; ++k)
        pts.push_back({2.6 + k * 0.2, 0, 0});
    SplitOptions opt;
    opt.lambda_mm = 1e6; // make the gap pass rule 2b
    const std::size_t base = pts.size();
    for (int k = 0; k < 10; ++k)
        pts.push_back({2.2, -1 + k * 0.2, 5});
    auto res = split_paths(pts, opt);
    REQUIRE(res.path_start.size() >= 3);
    CHECK(res.path_start[1] == 10);
    CHECK(res.path_start[2] == base);
    opt.crossing_check = false;
    CHECK(split_paths(pts, opt).path_start[1] == base);
}

TEST_CASE("split_paths: statistics and degenerate input", "[stages][split]") {
    CHECK(split_paths({}, {}).path_start.empty());
    auto one = split_paths({{1, 2, 3}}, {});
    CHECK(one.path_start.size() == 1);
    std::vector<P3> same(50, P3{5, 5, 5});
    SplitOptions opt;
    opt.plate_auto = true;
    auto s = split_paths(same, opt);
    CHECK(s.path_start.size() == 1);
    CHECK(s.header.stat_number("phi") == 0.0);
    std::vector<P3> line;
    for (int k = 0; k < 5; ++k)
        line.push_back({k * 1.0, 0, k * 2.0});
    auto r = split_paths(line, {});
    CHECK(*r.header.stat_number("phi") == 1.0);
    CHECK(*r.header.stat_number("phi_all") == 1.0);
    CHECK(*r.header.stat_number("sigma") == 0.0);
    CHECK(*r.header.stat_number("phi_z") == 2.0);
}

TEST_CASE("split_paths: header statistics are within paths, all-pairs ones kept",
          "[stages][split]") {
    std::vector<P3> pts;
    for (int line = 0; line < 3; ++line)
        for (int k = 0; k < 10; ++k)
            pts.push_back({k * 0.25, line * 0.5, line * 1.0 + (k % 2) * 0.1});
    const auto r = split_paths(pts, {});
    REQUIRE(r.path_start.size() == 3);
    CHECK(*r.header.stat_number("phi") == Approx(0.25));
    CHECK(*r.header.stat_number("sigma") == Approx(0.0).margin(1e-12));
    CHECK(*r.header.stat_number("phi_z") == Approx(0.1));
    CHECK(*r.header.stat_number("phi_all") > 0.35); // includes the two carriage returns
}

TEST_CASE("estimate_plate: finds the plate under generated objects", "[stages][split]") {
    synth::ScanSpec spec;
    spec.object = GENERATE(synth::Object::Cylinders, synth::Object::Piston, synth::Object::Roof);
    spec.target_points = 20000;
    spec.noise_xy = spec.noise_z = 0.025;
    const auto scan = synth::generate_scan(spec);
    SplitOptions opt;
    opt.plate_auto = true;
    const auto res = split_paths(scan.points, opt);
    const auto zp = res.header.stat_number("z_plate");
    REQUIRE(zp);
    CHECK(*zp > 0.05); // above the plate's noise
    CHECK(*zp < 0.5);
    std::size_t agree = 0;
    for (std::size_t i = 0; i < scan.points.size(); ++i)
        agree += res.inf[i] == scan.inf[i];
    CHECK(double(agree) / double(scan.points.size()) > 0.99);
    // No plate under a tilted plane.
    spec.object = synth::Object::Plane;
    const auto plane = synth::generate_scan(spec);
    CHECK_FALSE(estimate_plate(plane.points, 0.025));
}

TEST_CASE("estimate_plate: a plate spread over two histogram bins is found", "[stages][split]") {
    // 60% plate points: z uniform in [-0.05, 0.05] (about two bins of 4 x precision), 40% on
    // an object at z 10. The lowest bin holds ~ half the plate: the plate's own spread is not
    // "points below the plate" (a 1M-point scan with 10 um noise failed this way).
    std::vector<std::array<double, 3>> pts;
    for (int i = 0; i < 100000; ++i) {
        const double u = static_cast<double>((i * 7919) % 100000) / 100000.0;
        pts.push_back({static_cast<double>(i % 300), static_cast<double>(i / 300),
                       i % 5 < 3 ? -0.05 + 0.1 * u : 10.0});
    }
    const auto zp = estimate_plate(pts, 0.012);
    REQUIRE(zp);
    CHECK(*zp > 0.0); // above the plate's middle
    CHECK(*zp < 0.3);
}

TEST_CASE("split_paths: the two-thread decision pass gives the sequential breaks",
          "[stages][split]") {
    // Short raster lines (a break every few points), so that breaks fall within the
    // reference window before the half-way point and the second half must be redone from
    // there; a debug logger makes split_paths decide everything on one thread.
    auto null_log = std::make_shared<spdlog::logger>(
        "split-test", std::make_shared<spdlog::sinks::null_sink_mt>());
    null_log->set_level(spdlog::level::debug);
    for (int line_len : {3, 7, 12})
        for (int shift : {0, 1, 2, 5})
            for (int refs : {1, 4, 40}) {
                std::vector<P3> pts;
                synth::Rng rng(static_cast<std::uint64_t>(line_len * 100 + shift));
                const std::size_t n = 200000 + static_cast<std::size_t>(shift);
                for (std::size_t i = 0; i < n; ++i) {
                    const std::size_t line =
                        (i + static_cast<std::size_t>(shift)) / static_cast<std::size_t>(line_len);
                    const std::size_t at =
                        (i + static_cast<std::size_t>(shift)) % static_cast<std::size_t>(line_len);
                    const double x = (line % 2 ? line_len - 1.0 - double(at) : double(at)) * 0.1;
                    pts.push_back(
                        {x + 0.002 * rng.gaussian(), double(line) * 0.3, 0.01 * rng.gaussian()});
                }
                SplitOptions opt;
                opt.reference_points = refs;
                const auto two = split_paths(pts, opt).path_start;
                const auto one = split_paths(pts, opt, null_log.get()).path_start;
                INFO("line " << line_len << " shift " << shift << " refs " << refs);
                CHECK(two.size() > n / static_cast<std::size_t>(2 * line_len));
                CHECK(two == one);
            }
}
