// synth_test.cpp: generate_scan — determinism, density, path truth, strategies, noise.
#include "scanpath/core/errors.hpp"
#include "scanpath/synth/synth.hpp"
#include "scanpath/synth/truth_io.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

using namespace scanpath::synth;

namespace {

const std::vector<Object> kObjects{Object::Cylinders, Object::TorusCut, Object::CTorus,
                                   Object::Roof,      Object::Piston,   Object::Steps,
                                   Object::Plane};

ScanSpec spec_of(Object o, Strategy s, std::size_t n = 20000) {
    ScanSpec sp;
    sp.object = o;
    sp.strategy = s;
    sp.target_points = n;
    return sp;
}

double dist_xy(const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return std::hypot(b[0] - a[0], b[1] - a[1]);
}

// Indices [first, last] of each path.
std::vector<std::pair<std::size_t, std::size_t>> path_ranges(const Scan& s) {
    std::vector<std::pair<std::size_t, std::size_t>> r;
    for (std::size_t i = 0; i < s.points.size(); ++i) {
        if (i == 0 || s.path_id[i] != s.path_id[i - 1]) {
            r.emplace_back(i, i);
        }
        r.back().second = i;
    }
    return r;
}

// Proper crossing of segments ab and cd in the x-y plane.
bool segments_cross(const std::array<double, 3>& a, const std::array<double, 3>& b,
                    const std::array<double, 3>& c, const std::array<double, 3>& d) {
    auto orient = [](const std::array<double, 3>& p, const std::array<double, 3>& q,
                     const std::array<double, 3>& r) {
        return (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]);
    };
    const double o1 = orient(a, b, c), o2 = orient(a, b, d);
    const double o3 = orient(c, d, a), o4 = orient(c, d, b);
    return o1 * o2 < 0 && o3 * o4 < 0;
}

} // namespace

TEST_CASE("generate_scan: same seed gives the same bytes", "[synth]") {
    const Strategy st = GENERATE(Strategy::Raster, Strategy::Meander, Strategy::CrossRaster);
    ScanSpec sp = spec_of(Object::Roof, st, 10000);
    sp.noise_xy = 0.025;
    sp.noise_z = 0.025;
    sp.nonuniform = true;
    sp.seed = 7;
    const Scan a = generate_scan(sp);
    const Scan b = generate_scan(sp);
    REQUIRE(a.points.size() == b.points.size());
    REQUIRE(std::memcmp(a.points.data(), b.points.data(), a.points.size() * sizeof(a.points[0])) ==
            0);
    REQUIRE(a.path_id == b.path_id);
    REQUIRE(a.inf == b.inf);
    REQUIRE(points_xyz_text(a) == points_xyz_text(b));
    REQUIRE(truth_text(a) == truth_text(b));

    sp.seed = 8;
    const Scan c = generate_scan(sp);
    REQUIRE(points_xyz_text(c) != points_xyz_text(a));
}

TEST_CASE("generate_scan: golden checksum of a small noisy scan", "[synth]") {
    // Guards cross-machine determinism: a change here means every benchmark scan changed.
    // Update deliberately (docs/generator.md, "Noise and determinism").
    ScanSpec sp = spec_of(Object::Cylinders, Strategy::ZigZag, 2000);
    sp.noise_xy = 0.01;
    sp.noise_z = 0.02;
    sp.nonuniform = true;
    sp.seed = 42;
    const std::string text = points_xyz_text(generate_scan(sp));
    std::uint64_t h = 1469598103934665603ULL; // FNV-1a
    for (const unsigned char c : text) {
        h = (h ^ c) * 1099511628211ULL;
    }
    CHECK(text.size() == 115491);
    CHECK(h == 0x6610c0a67d6b23dfULL);
}

TEST_CASE("generate_scan: point count within 15% of the target", "[synth]") {
    const Object o = GENERATE(from_range(kObjects));
    const Strategy st = GENERATE(Strategy::Raster, Strategy::ZigZag, Strategy::Oblique,
                                 Strategy::Meander, Strategy::CrossRaster);
    const bool nonuniform = GENERATE(false, true);
    const Sampling sampling = GENERATE(Sampling::ArcLength, Sampling::Projected);
    ScanSpec sp = spec_of(o, st, 20000);
    sp.nonuniform = nonuniform;
    sp.sampling = sampling;
    const Scan s = generate_scan(sp);
    INFO(to_string(o) << " " << to_string(st) << " nonuniform=" << nonuniform << " "
                      << to_string(sampling) << " n=" << s.points.size());
    CHECK(static_cast<double>(s.points.size()) >= 0.85 * 20000);
    CHECK(static_cast<double>(s.points.size()) <= 1.15 * 20000);
    CHECK(s.spacing > 0);
    CHECK(s.line_spacing == Approx(2.5 * s.spacing));
}

TEST_CASE("generate_scan: path ids start at 0 and step by 0 or 1", "[synth]") {
    const Object o = GENERATE(from_range(kObjects));
    const Strategy st = GENERATE(Strategy::Raster, Strategy::ZigZag, Strategy::Oblique,
                                 Strategy::Meander, Strategy::CrossRaster);
    const Scan s = generate_scan(spec_of(o, st, 5000));
    REQUIRE(s.points.size() == s.path_id.size());
    REQUIRE(s.points.size() == s.inf.size());
    REQUIRE(s.path_id.front() == 0);
    bool ok = true;
    for (std::size_t i = 1; i < s.path_id.size(); ++i) {
        const auto d = static_cast<long long>(s.path_id[i]) - s.path_id[i - 1];
        ok = ok && (d == 0 || d == 1);
    }
    REQUIRE(ok);
    for (const auto& [a, b] : path_ranges(s)) {
        REQUIRE(b > a); // every path has at least two points
    }
    REQUIRE(s.path_count() == path_ranges(s).size());
}

TEST_CASE("generate_scan: inf flags are exactly height == z_plate (noise-free)", "[synth]") {
    const Object o = GENERATE(from_range(kObjects));
    const Scan s = generate_scan(spec_of(o, Strategy::Oblique, 10000));
    std::size_t n_inf = 0;
    bool consistent = true, on_surface = true;
    for (std::size_t i = 0; i < s.points.size(); ++i) {
        const auto& p = s.points[i];
        const double h = s.height(p[0], p[1]);
        consistent = consistent && (s.inf[i] == 1) == (h == s.z_plate) &&
                     (s.inf[i] == 0) == s.on_object(p[0], p[1]);
        on_surface = on_surface && p[2] == h;
        n_inf += s.inf[i];
    }
    INFO(to_string(o));
    REQUIRE(consistent);
    REQUIRE(on_surface);
    if (o == Object::Plane) {
        REQUIRE(n_inf == 0);
    } else { // plate margin around every object, and some of the object
        REQUIRE(n_inf > s.points.size() / 20);
        REQUIRE(n_inf < s.points.size());
    }
}

TEST_CASE("generate_scan: creases and outline lie on the surface", "[synth]") {
    const Object o = GENERATE(from_range(kObjects));
    const Scan s = generate_scan(spec_of(o, Strategy::Raster, 1000));
    INFO(to_string(o));
    if (o == Object::Plane) {
        REQUIRE(s.creases.empty());
        REQUIRE(s.outline.empty());
        return;
    }
    REQUIRE(!s.creases.empty());
    REQUIRE(!s.outline.empty());
    int upper = 0, lower = 0;
    for (const Curve& c : s.creases) {
        INFO(c.label);
        REQUIRE(c.pts.size() >= 2);
        REQUIRE((c.kind == kUpper || c.kind == kLower));
        (c.kind == kUpper ? upper : lower)++;
        double worst = 0;
        for (const auto& p : c.pts) {
            worst = std::max(worst, std::abs(s.height(p[0], p[1]) - p[2]));
        }
        CHECK(worst < 1e-5);
    }
    CHECK(upper > 0);
    CHECK(lower > 0);
    for (const Curve& c : s.outline) {
        INFO(c.label);
        REQUIRE(c.kind == kBoundary);
        REQUIRE(c.closed);
        for (const auto& p : c.pts) {
            REQUIRE(p[2] == 0);
            REQUIRE(s.height(p[0], p[1]) < 1e-5);
        }
    }
}

TEST_CASE("generate_scan: raster lines run +x and step +y with long carriage returns", "[synth]") {
    const Scan s = generate_scan(spec_of(Object::Cylinders, Strategy::Raster, 10000));
    const auto paths = path_ranges(s);
    REQUIRE(paths.size() > 20);
    for (std::size_t k = 0; k < paths.size(); ++k) {
        const auto [a, b] = paths[k];
        for (std::size_t i = a + 1; i <= b; ++i) {
            REQUIRE(s.points[i][1] == s.points[a][1]);    // constant y
            REQUIRE(s.points[i][0] > s.points[i - 1][0]); // +x
        }
        if (k > 0) {
            const auto& prev_end = s.points[paths[k - 1].second];
            REQUIRE(s.points[a][1] == Approx(prev_end[1] + s.line_spacing));
            REQUIRE(dist_xy(prev_end, s.points[a]) > 50 * s.spacing);
        }
    }
}

TEST_CASE("generate_scan: zig-zag reverses with line_spacing steps between lines", "[synth]") {
    const Scan s = generate_scan(spec_of(Object::Steps, Strategy::ZigZag, 10000));
    const auto paths = path_ranges(s);
    REQUIRE(paths.size() > 20);
    for (std::size_t k = 0; k < paths.size(); ++k) {
        const auto [a, b] = paths[k];
        const double dir = s.points[b][0] - s.points[a][0];
        REQUIRE((k % 2 == 0 ? dir > 0 : dir < 0));
        if (k > 0) {
            const auto& prev_end = s.points[paths[k - 1].second];
            REQUIRE(dist_xy(prev_end, s.points[a]) == Approx(s.line_spacing).epsilon(1e-9));
        }
    }
}

TEST_CASE("generate_scan: meander connectors are paths of their own", "[synth]") {
    const Scan s = generate_scan(spec_of(Object::Piston, Strategy::Meander, 10000));
    const auto paths = path_ranges(s);
    REQUIRE(paths.size() > 20);
    REQUIRE(paths.size() % 2 == 1); // line, connector, line, ..., line
    const double ls = s.line_spacing;
    for (std::size_t k = 1; k + 1 < paths.size(); k += 2) {
        const auto [a, b] = paths[k]; // a connector
        const auto& corner = s.points[paths[k - 1].second];
        // It runs perpendicular to the lines (+y) from the corner, for ls, sampled.
        REQUIRE(b - a + 1 >= 2);
        for (std::size_t i = a; i <= b; ++i)
            REQUIRE(s.points[i][0] == Approx(corner[0]).margin(1e-9));
        REQUIRE(s.points[a][1] > corner[1]);
        REQUIRE(s.points[a][1] - corner[1] <= 1.5 * s.spacing + 1e-9);
        REQUIRE(s.points[b][1] == Approx(corner[1] + ls)); // ends at the next line's corner
        // The next line goes along x, opposite to the previous line.
        const auto [c, d] = paths[k + 1];
        const double prev_dir = corner[0] - s.points[paths[k - 1].first][0];
        const double dir = s.points[d][0] - s.points[c][0];
        REQUIRE(dir * prev_dir < 0);
        REQUIRE(s.points[c][1] == Approx(corner[1] + ls));
    }
}

TEST_CASE("generate_scan: oblique lines run at angle_deg", "[synth]") {
    const double angle = GENERATE(30.0, -20.0, 65.0);
    ScanSpec sp = spec_of(Object::Plane, Strategy::Oblique, 10000);
    sp.angle_deg = angle;
    const Scan s = generate_scan(sp);
    for (const auto& [a, b] : path_ranges(s)) {
        const double ang =
            std::atan2(s.points[b][1] - s.points[a][1], s.points[b][0] - s.points[a][0]) * 180 /
            3.141592653589793;
        REQUIRE(ang == Approx(angle).margin(1e-6));
    }
}

TEST_CASE("generate_scan: cross-raster's two passes cross each other", "[synth]") {
    ScanSpec sp = spec_of(Object::Cylinders, Strategy::CrossRaster, 8000);
    sp.angle_deg = 0;
    const Scan s = generate_scan(sp);
    const auto paths = path_ranges(s);
    std::vector<std::size_t> pass1, pass2;
    for (std::size_t k = 0; k < paths.size(); ++k) {
        const auto [a, b] = paths[k];
        const double dx = s.points[b][0] - s.points[a][0], dy = s.points[b][1] - s.points[a][1];
        if (std::abs(dy) < 1e-9 && dx > 0) {
            pass1.push_back(k);
        } else if (std::abs(dx) < 1e-9 && dy > 0) {
            pass2.push_back(k);
        }
    }
    REQUIRE(pass1.size() + pass2.size() == paths.size());
    REQUIRE(!pass1.empty());
    REQUIRE(!pass2.empty());
    REQUIRE(pass1.back() < pass2.front()); // first pass completes before the second starts
    // A middle line of each pass, as polylines, cross.
    const auto [a1, b1] = paths[pass1[pass1.size() / 2]];
    const auto [a2, b2] = paths[pass2[pass2.size() / 2]];
    int crossings = 0;
    for (std::size_t i = a1; i < b1; ++i) {
        for (std::size_t j = a2; j < b2; ++j) {
            crossings += segments_cross(s.points[i], s.points[i + 1], s.points[j], s.points[j + 1]);
        }
    }
    REQUIRE(crossings == 1);
}

TEST_CASE("generate_scan: arc-length and projected steps equal the spacing", "[synth]") {
    const Sampling sampling = GENERATE(Sampling::ArcLength, Sampling::Projected);
    ScanSpec sp = spec_of(Object::Cylinders, Strategy::Raster, 10000);
    sp.sampling = sampling;
    const Scan s = generate_scan(sp);
    std::vector<double> steps;
    double min_xy = 1e9;
    for (const auto& [a, b] : path_ranges(s)) {
        for (std::size_t i = a + 1; i < b; ++i) { // last step of a line is the end rule's
            const auto& p = s.points[i - 1];
            const auto& q = s.points[i];
            const double d3 = std::sqrt(std::pow(q[0] - p[0], 2) + std::pow(q[1] - p[1], 2) +
                                        std::pow(q[2] - p[2], 2));
            steps.push_back(sampling == Sampling::ArcLength ? d3 : dist_xy(p, q));
            min_xy = std::min(min_xy, dist_xy(p, q));
        }
    }
    std::sort(steps.begin(), steps.end());
    const double median = steps[steps.size() / 2];
    CHECK(median == Approx(s.spacing).epsilon(0.01));
    // 3D chords across a crease are shorter than the arc, never longer.
    CHECK(steps.back() <= s.spacing * 1.0001);
    if (sampling == Sampling::ArcLength) {
        CHECK(min_xy < 0.2 * s.spacing); // steep walls: tiny x-y steps
    } else {
        CHECK(min_xy == Approx(s.spacing));
    }
}

TEST_CASE("generate_scan: nonuniform spacing varies by tens of percent", "[synth]") {
    const bool nonuniform = GENERATE(false, true);
    ScanSpec sp = spec_of(Object::Plane, Strategy::Raster, 10000);
    sp.nonuniform = nonuniform;
    sp.sampling = Sampling::Projected;
    const Scan s = generate_scan(sp);
    double lo = 1e9, hi = 0;
    for (const auto& [a, b] : path_ranges(s)) {
        for (std::size_t i = a + 1; i < b; ++i) {
            const double d = dist_xy(s.points[i - 1], s.points[i]);
            lo = std::min(lo, d);
            hi = std::max(hi, d);
        }
    }
    if (nonuniform) {
        CHECK(lo < 0.75 * s.spacing);
        CHECK(hi > 1.25 * s.spacing);
        CHECK(hi < 1.6 * s.spacing);
    } else {
        CHECK(lo == Approx(s.spacing));
        CHECK(hi == Approx(s.spacing));
    }
}

TEST_CASE("generate_scan: noise has the requested sigma and leaves the truth alone", "[synth]") {
    ScanSpec sp = spec_of(Object::TorusCut, Strategy::Oblique, 20000);
    const Scan clean = generate_scan(sp);
    sp.noise_xy = 0.025;
    sp.noise_z = 0.05;
    const Scan noisy = generate_scan(sp);
    REQUIRE(noisy.points.size() == clean.points.size());
    REQUIRE(noisy.path_id == clean.path_id);
    REQUIRE(noisy.inf == clean.inf);
    double sx = 0, sy = 0, sz = 0, mx = 0;
    const auto n = static_cast<double>(clean.points.size());
    for (std::size_t i = 0; i < clean.points.size(); ++i) {
        const double dx = noisy.points[i][0] - clean.points[i][0];
        sx += dx * dx;
        sy += std::pow(noisy.points[i][1] - clean.points[i][1], 2);
        sz += std::pow(noisy.points[i][2] - clean.points[i][2], 2);
        mx += dx;
    }
    CHECK(std::sqrt(sx / n) == Approx(0.025).epsilon(0.03));
    CHECK(std::sqrt(sy / n) == Approx(0.025).epsilon(0.03));
    CHECK(std::sqrt(sz / n) == Approx(0.05).epsilon(0.03));
    CHECK(std::abs(mx / n) < 0.001);
    // inf points sit at the plate level plus noise.
    for (std::size_t i = 0; i < noisy.points.size(); ++i) {
        if (noisy.inf[i]) {
            REQUIRE(std::abs(noisy.points[i][2] - noisy.z_plate) < 6 * 0.05);
        }
    }
}

TEST_CASE("generate_scan: explicit spacing and line spacing are used", "[synth]") {
    ScanSpec sp = spec_of(Object::Steps, Strategy::Raster);
    sp.spacing = 0.5;
    const Scan a = generate_scan(sp);
    CHECK(a.spacing == 0.5);
    CHECK(a.line_spacing == 1.25);
    sp.line_spacing = 2;
    const Scan b = generate_scan(sp);
    CHECK(b.line_spacing == 2);
    CHECK(b.points.front()[1] + 2 == Approx(b.points[path_ranges(b)[1].first][1]));
    sp.spacing = 0; // derive the spacing for the given line spacing
    sp.target_points = 30000;
    const Scan c = generate_scan(sp);
    CHECK(c.line_spacing == 2);
    CHECK(static_cast<double>(c.points.size()) == Approx(30000).epsilon(0.15));
}

TEST_CASE("generate_scan: bad specs throw UsageError", "[synth]") {
    ScanSpec sp;
    sp.target_points = 10;
    CHECK_THROWS_AS(generate_scan(sp), scanpath::UsageError);
    sp = ScanSpec{};
    sp.noise_z = -1;
    CHECK_THROWS_AS(generate_scan(sp), scanpath::UsageError);
    sp = ScanSpec{};
    sp.spacing = 1e-6;
    CHECK_THROWS_AS(generate_scan(sp), scanpath::UsageError);
    CHECK_THROWS_AS(parse_object("cube"), scanpath::UsageError);
    CHECK(parse_object("torus-cut") == Object::TorusCut);
    CHECK(parse_object("c-torus") == Object::CTorus);
    CHECK(parse_strategy("cross-raster") == Strategy::CrossRaster);
    CHECK(parse_sampling("projected") == Sampling::Projected);
}

TEST_CASE("piston_wfig2: about 11314 points of the piston", "[synth]") {
    const ScanSpec sp = piston_wfig2();
    REQUIRE(sp.object == Object::Piston);
    // tactile: commanded x-y (no x-y noise), 5 um z noise
    CHECK(sp.noise_xy == 0);
    CHECK(sp.noise_z == 0.005);
    const Scan s = generate_scan(sp);
    CHECK(static_cast<double>(s.points.size()) == Approx(11314).epsilon(0.03));
    // exact x-y: the points sit on the noise-free scan's x-y positions, only z differs
    ScanSpec clean = sp;
    clean.noise_z = 0;
    const Scan c = generate_scan(clean);
    REQUIRE(c.points.size() == s.points.size());
    double max_dxy = 0, max_dz = 0;
    for (std::size_t i = 0; i < s.points.size(); ++i) {
        max_dxy = std::max({max_dxy, std::fabs(s.points[i][0] - c.points[i][0]),
                            std::fabs(s.points[i][1] - c.points[i][1])});
        max_dz = std::max(max_dz, std::fabs(s.points[i][2] - c.points[i][2]));
    }
    CHECK(max_dxy == 0);
    CHECK(max_dz > 0.01);
    CHECK(max_dz < 0.04);
}

TEST_CASE("generate_scan: 4 million points in a few seconds", "[synth][slow]") {
    ScanSpec sp = spec_of(Object::Cylinders, Strategy::Raster, 4000000);
    sp.noise_xy = sp.noise_z = 0.025;
    const Scan s = generate_scan(sp);
    CHECK(static_cast<double>(s.points.size()) == Approx(4e6).epsilon(0.05));
}
