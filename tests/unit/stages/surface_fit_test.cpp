#include "scanpath/core/errors.hpp"
#include "scanpath/stages/surface_fit.hpp"

#include <catch2/catch.hpp>

#include <cmath>

#include "unit/fit/fit_test_util.hpp"

using namespace scanpath;

namespace {

// Points of a smooth bump z = 3 exp(−r²/400) over a 80 × 60 raster, one path per row.
std::vector<Path> bump_paths(int nx, int ny, bool with_inf = false) {
    std::vector<Path> paths;
    for (int j = 0; j < ny; ++j) {
        Path p;
        for (int i = 0; i < nx; ++i) {
            PathPoint q;
            q.x = 80.0 * i / (nx - 1);
            q.y = 60.0 * j / (ny - 1);
            const double r2 = (q.x - 40) * (q.x - 40) + (q.y - 30) * (q.y - 30);
            q.z = 3 * std::exp(-r2 / 400);
            q.inf = with_inf && r2 > 900;
            if (q.inf)
                q.z = -1;
            p.points.push_back(q);
        }
        paths.push_back(p);
    }
    return paths;
}

} // namespace

TEST_CASE("collect_points: inf-points are left out and counted", "[fit]") {
    const auto fp = collect_points(bump_paths(30, 20, true));
    CHECK(fp.inf_points > 0);
    CHECK(fp.pts.size() + fp.inf_points == 600);
    for (const auto& p : fp.pts)
        CHECK(p.z >= 0);
}

TEST_CASE("fit_domain: collinear, coincident or too few points are a data error", "[fit]") {
    std::vector<fit::Vec3> line;
    for (int k = 0; k < 50; ++k)
        line.push_back({1.0 * k, 2.0 * k + 1, 0.1 * k});
    CHECK_THROWS_AS(fit_domain(line), InputError);
    std::vector<fit::Vec3> same(10, fit::Vec3{1, 2, 3});
    CHECK_THROWS_AS(fit_domain(same), InputError);
    CHECK_THROWS_AS(fit_domain({{0, 0, 0}, {1, 1, 0}}), InputError);
    const auto d = fit_domain({{0, 0, 0}, {2, 0, 0}, {0, 4, 1}});
    CHECK(d.sx == 2);
    CHECK(d.sy == 4);
}

TEST_CASE("place_knots: adaptive knots are valid and follow the density", "[fit]") {
    std::vector<double> t, w;
    for (int k = 0; k < 1000; ++k) { // dense near 0
        const double x = static_cast<double>(k) / 999;
        t.push_back(x * x * x);
        w.push_back(1.0);
    }
    const auto k = place_knots(t, w, 10, 3, true);
    CHECK(fit::valid_knots(k, 10, 3));
    CHECK(k[4] < fit::uniform_knots(10, 3)[4]);
    CHECK(place_knots(t, w, 10, 3, false) == fit::uniform_knots(10, 3));
    // all points at one parameter: the minimum gap keeps the knots apart
    const auto c =
        place_knots(std::vector<double>(100, 0.5), std::vector<double>(100, 1.0), 12, 3, true);
    CHECK(fit::valid_knots(c, 12, 3));
}

TEST_CASE("fit_surface: a smooth bump is fitted closely; more control points fit better", "[fit]") {
    const auto fp = collect_points(bump_paths(60, 45));
    SurfaceFitOptions opt;
    opt.n = opt.m = 8;
    const auto coarse = fit_surface(fp, opt);
    opt.n = opt.m = 16;
    const auto fine = fit_surface(fp, opt);
    CHECK(coarse.fit_points.count == fp.pts.size());
    CHECK(coarse.fit_points.max < 0.2);
    CHECK(fine.fit_points.rms < coarse.fit_points.rms);
    CHECK(fine.fit_points.max < 0.01);
    CHECK(fine.fit_points.p95 <= fine.fit_points.max);
    CHECK(fine.fit_points.mean <= fine.fit_points.rms);
}

TEST_CASE("fit_surface: holes, fewer points than controls, adaptive knots and corrections "
          "stay finite",
          "[fit]") {
    auto fp = collect_points(bump_paths(40, 30, true)); // a round part: empty corners
    SurfaceFitOptions opt;
    opt.n = opt.m = 24; // 576 controls, fewer than the points inside the circle? not needed
    opt.adaptive_knots = GENERATE(false, true);
    opt.corrections = GENERATE(0, 2);
    const auto f = fit_surface(fp, opt);
    CHECK(f.lsq.empty_controls > 0);
    for (const auto& c : f.surface.ctrl)
        CHECK(std::isfinite(c.z));
    CHECK(std::isfinite(f.fit_points.max));
    CHECK(f.fit_points.max < 0.1);
    // five points for 64 controls
    FitPoints few;
    few.pts = {{0, 0, 1}, {10, 0, 2}, {0, 10, 3}, {10, 10, 4}, {5, 5, 2.5}};
    few.weight.assign(5, 1.0);
    SurfaceFitOptions o8;
    const auto g = fit_surface(few, o8);
    CHECK(g.fit_points.max < 0.05);
    // without smoothing that is a clear data error
    o8.smooth = 0;
    CHECK_THROWS_AS(fit_surface(few, o8), InputError);
}

TEST_CASE("surface_mesh: trimmed to the footprint, triangles counter-clockwise from +z", "[fit]") {
    const auto fp = collect_points(bump_paths(40, 30, true));
    const auto f = fit_surface(fp, SurfaceFitOptions{});
    StreamHeader h;
    const MeshData m = surface_mesh(f.surface, f.domain, fp, h);
    REQUIRE(!m.faces.empty());
    // no vertex far outside the object's circle (r = 30, one footprint cell of slack)
    for (const auto& v : m.vertices)
        CHECK(std::hypot(v.x - 40, v.y - 30) < 30 + 12);
    for (const auto& t : m.faces) {
        const auto& a = m.vertices[t[0]];
        const auto& b = m.vertices[t[1]];
        const auto& c = m.vertices[t[2]];
        CHECK((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x) > 0);
    }
}

TEST_CASE("fit_surface: parameter correction lowers the 3D distances of a steep bump", "[fit]") {
    // a narrow bump: steep flanks, where vertical and 3D distances differ most
    std::vector<Path> paths;
    for (int j = 0; j < 40; ++j) {
        Path p;
        for (int i = 0; i < 40; ++i) {
            PathPoint q;
            q.x = i;
            q.y = j;
            q.z = 12 * std::exp(-((q.x - 20) * (q.x - 20) + (q.y - 20) * (q.y - 20)) / 40);
            p.points.push_back(q);
        }
        paths.push_back(p);
    }
    const auto fp = collect_points(paths);
    SurfaceFitOptions opt;
    opt.n = opt.m = 10;
    const auto plain = fit_surface(fp, opt);
    opt.parameter_corrections = 5;
    const auto corrected = fit_surface(fp, opt);
    CHECK(corrected.fit_points.sum_squares < 0.8 * plain.fit_points.sum_squares);
    CHECK(corrected.fit_points.mean < plain.fit_points.mean);
    for (const auto& c : corrected.surface.ctrl) {
        CHECK(std::isfinite(c.x));
        CHECK(std::isfinite(c.y));
        CHECK(std::isfinite(c.z));
    }
    // the footprint stays where it was: the net's corners stay near the domain's corners
    const auto& s = corrected.surface;
    CHECK(std::abs(s.ctrl.front().x - 0) < 1.0);
    CHECK(std::abs(s.ctrl.back().x - 39) < 1.0);
}
