// path-filter invariants on seeded random profiles: determinism, streaming = per-path,
// x–y and z filters independent, ∞-points and run ends fixed, units.
#include "scanpath/core/errors.hpp"
#include "scanpath/geom/profile_stats.hpp"
#include "scanpath/geom/profile_synth.hpp"
#include "scanpath/io/path_stream.hpp"
#include "scanpath/stages/path_filter.hpp"

#include <catch2/catch.hpp>
#include <spdlog/sinks/null_sink.h>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "support/temp_file.hpp"

using namespace scanpath;
using namespace scanpath::geom;

namespace {

std::vector<Path> random_paths(std::uint64_t seed, int n_paths, double scale = 1) {
    std::vector<Path> out;
    ProfileRng rng(seed * 7919);
    for (int k = 0; k < n_paths; ++k) {
        TestProfileSpec s;
        s.spacing = 0.02 + 0.3 * rng.uniform01();
        s.noise_z = 0.02 * rng.uniform01();
        s.noise_xy = 0.01 * rng.uniform01();
        s.jitter = 0.4 * rng.uniform01();
        s.y = k;
        s.seed = seed * 100 + static_cast<std::uint64_t>(k);
        Path p = make_test_profile(s);
        p.attrs = {{"path", std::to_string(k)}, {"keep", "me"}};
        for (auto& q : p.points) {
            q.inf = q.z < 0.01 && (static_cast<int>(q.x) % 3 == 0); // a few ∞-runs
            q.x *= scale;
            q.y *= scale;
            q.z *= scale;
        }
        out.push_back(std::move(p));
    }
    return out;
}

std::string to_text(const StreamHeader& h, const std::vector<Path>& paths) {
    const auto f = scanpath::testing::temp_name("pf");
    {
        io::Output out(f);
        io::PathWriter w(out, h);
        for (const auto& p : paths)
            w.write(p);
        w.finish();
        out.commit();
    }
    std::ifstream in(f, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    std::remove(f.c_str());
    return ss.str();
}

std::string run_tool(const std::string& text, const PathFilterOptions& opt) {
    const auto in_name = scanpath::testing::temp_file(text, "pfi");
    const auto out_name = scanpath::testing::temp_name("pfo");
    auto log =
        std::make_shared<spdlog::logger>("t", std::make_shared<spdlog::sinks::null_sink_mt>());
    {
        io::LineReader lr(in_name);
        io::PathReader r(lr);
        io::Output out(out_name);
        run_path_filter(r, out, opt, "path-filter test", *log);
        out.commit();
    }
    std::ifstream in(out_name, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    std::remove(in_name.c_str());
    std::remove(out_name.c_str());
    return ss.str();
}

StreamHeader header_with_stats(const std::vector<Path>& paths) {
    StreamHeader h;
    h.columns = {"x", "y", "z", "inf"};
    ProfileStatsAccumulator acc;
    for (const auto& p : paths)
        acc.add_path(p.points);
    set_profile_stats(h, acc.result());
    h.history.push_back("gen");
    return h;
}

} // namespace

TEST_CASE("path_filter: stream run equals per-path filter_path, and is deterministic",
          "[property]") {
    const auto seed = GENERATE(range(1u, 11u));
    const auto paths = random_paths(seed, 5);
    const StreamHeader h = header_with_stats(paths);
    PathFilterOptions opt;
    opt.iterations = 1 + static_cast<int>(seed % 3);
    const std::string a = run_tool(to_text(h, paths), opt);
    REQUIRE(a == run_tool(to_text(h, paths), opt));
    auto expect = paths;
    const auto prm = make_path_filter_params(opt, *profile_stats_from_header(h));
    PathFilterScratch s;
    for (auto& p : expect)
        filter_path(p, prm, s);
    StreamHeader h2 = h;
    h2.history.push_back("path-filter test");
    REQUIRE(a == to_text(h2, expect));
}

TEST_CASE("path_filter: inf-points and run ends never move; x-y and z filters independent",
          "[property]") {
    const auto seed = GENERATE(range(1u, 21u));
    const auto paths = random_paths(seed, 4);
    const StreamHeader h = header_with_stats(paths);
    const auto st = *profile_stats_from_header(h);
    PathFilterOptions both, xy, z;
    both.d_a_mm = xy.d_a_mm = 0.1; // make the x–y filter active on these spacings
    both.d_b_mm = xy.d_b_mm = 0.3;
    xy.z = false;
    z.xy = false;
    PathFilterScratch s;
    for (const auto& p : paths) {
        Path pb = p, px = p, pz = p;
        filter_path(pb, make_path_filter_params(both, st), s);
        filter_path(px, make_path_filter_params(xy, st), s);
        filter_path(pz, make_path_filter_params(z, st), s);
        const auto& q = p.points;
        for (std::size_t i = 0; i < q.size(); ++i) {
            const bool end = i == 0 || i + 1 == q.size() || q[i - 1].inf || q[i + 1].inf;
            if (q[i].inf || end) {
                REQUIRE(pb.points[i].x == q[i].x);
                REQUIRE(pb.points[i].y == q[i].y);
                REQUIRE(pb.points[i].z == q[i].z);
            }
            REQUIRE(px.points[i].z == q[i].z);
            REQUIRE(pz.points[i].x == q[i].x);
            REQUIRE(pz.points[i].y == q[i].y);
            REQUIRE(pb.points[i].x == px.points[i].x);
            REQUIRE(pb.points[i].y == px.points[i].y);
            REQUIRE(pb.points[i].z == pz.points[i].z);
            REQUIRE(pb.points[i].inf == q[i].inf);
        }
        REQUIRE(pb.attrs == p.attrs);
    }
}

TEST_CASE("path_filter: a scan in metres behaves like the same scan in mm", "[property]") {
    const auto seed = GENERATE(range(1u, 11u));
    const auto mm = random_paths(seed, 3);
    const auto m = random_paths(seed, 3, 0.001);
    PathFilterOptions o_mm, o_m;
    o_m.mm_per_unit = 1000;
    o_mm.d_a_mm = o_m.d_a_mm = 0.1;
    o_mm.d_b_mm = o_m.d_b_mm = 0.3;
    const auto s_mm = *profile_stats_from_header(header_with_stats(mm));
    const auto s_m = *profile_stats_from_header(header_with_stats(m));
    PathFilterScratch s;
    for (std::size_t k = 0; k < mm.size(); ++k) {
        Path a = mm[k], b = m[k];
        filter_path(a, make_path_filter_params(o_mm, s_mm), s);
        filter_path(b, make_path_filter_params(o_m, s_m), s);
        for (std::size_t i = 0; i < a.points.size(); ++i) {
            REQUIRE(b.points[i].x * 1000 == Approx(a.points[i].x).margin(1e-9));
            REQUIRE(b.points[i].y * 1000 == Approx(a.points[i].y).margin(1e-9));
            REQUIRE(b.points[i].z * 1000 == Approx(a.points[i].z).margin(1e-9));
        }
    }
}

TEST_CASE("path_filter: zero iterations are the identity (history line added)", "[property]") {
    const auto paths = random_paths(3, 3);
    const StreamHeader h = header_with_stats(paths);
    PathFilterOptions opt;
    opt.iterations = 0;
    const std::string in = to_text(h, paths);
    const std::string out = run_tool(in, opt);
    // identical apart from the appended history line
    REQUIRE(out.size() > in.size());
    StreamHeader h2 = h;
    h2.history.push_back("path-filter test");
    REQUIRE(out == to_text(h2, paths));
}

TEST_CASE("path_filter: z moves by at most max_shift x precision; noise-free data stays",
          "[property]") {
    const auto seed = GENERATE(range(1u, 11u));
    const auto paths = random_paths(seed, 4);
    const StreamHeader h = header_with_stats(paths);
    const auto st = *profile_stats_from_header(h);
    PathFilterOptions z;
    z.xy = false;
    PathFilterScratch s;
    const double precision = 0.002;
    std::size_t limited = 0;
    for (const auto& p : paths) {
        Path free = p, lim = p, none = p;
        filter_path(free, make_path_filter_params(z, st), s); // no precision: [A]'s filter
        filter_path(lim, make_path_filter_params(z, st, precision), s);
        filter_path(none, make_path_filter_params(z, st, 1e-300), s); // "no noise" estimate
        for (std::size_t i = 0; i < p.points.size(); ++i) {
            const double d0 = free.points[i].z - p.points[i].z;
            const double d1 = lim.points[i].z - p.points[i].z;
            REQUIRE(std::fabs(d1) <= z.max_shift * precision * (1 + 1e-12));
            // the clamp: the same as the unlimited filter where that stays within the limit
            if (std::fabs(d0) <= z.max_shift * precision)
                REQUIRE(d1 == d0);
            else
                ++limited;
            REQUIRE(std::fabs(none.points[i].z - p.points[i].z) <= 1e-290);
        }
    }
    CHECK(limited > 0); // the random noise (up to 0.02) exceeds 3 x 0.002 somewhere
}

TEST_CASE("path_filter: slope-adaptive z window keeps gentle creases, smooths steep walls as "
          "[A] does", "[property]") {
    // flat, a crease into a 45° chamfer, a crease into an 84° wall, flat again; x–y noise
    // shows as z noise times the slope, so the wall is noisy in z
    const auto seed = GENERATE(range(1u, 6u));
    ProfileRng rng(seed * 104729);
    Path p;
    const double step = 0.2;
    for (int i = 0; i <= 60; ++i) {
        double x = i * step;
        const double xn = x + 0.02 * (rng.uniform01() - 0.5); // x–y noise
        double z = 0;
        if (xn > 4)
            z = std::min(xn - 4, 1.0);
        if (xn > 5)
            z = 1 + std::min(9.5 * (xn - 5), 19.0); // wall up to x = 7
        PathPoint q;
        q.x = x;
        q.z = z + 0.01 * (rng.uniform01() - 0.5);
        p.points.push_back(q);
    }
    const std::vector<Path> paths{p};
    const auto st = *profile_stats_from_header(header_with_stats(paths));
    PathFilterOptions fixed, adaptive;
    fixed.xy = adaptive.xy = false;
    fixed.slope_window = 1;
    const double precision = 0.03, sigma_xy = 0.03;
    PathFilterScratch s;
    Path a = p, f = p, off = p, nostat = p;
    filter_path(a, make_path_filter_params(adaptive, st, precision, sigma_xy), s);
    filter_path(f, make_path_filter_params(fixed, st, precision, sigma_xy), s);
    filter_path(off, make_path_filter_params(fixed, st, precision), s);
    filter_path(nostat, make_path_filter_params(adaptive, st, precision), s); // no sigma_xy
    const std::size_t apex = 20; // x = 4: flat meets the chamfer
    const double moved_a = std::fabs(a.points[apex].z - p.points[apex].z);
    const double moved_f = std::fabs(f.points[apex].z - p.points[apex].z);
    CHECK(moved_f > 0.02);
    CHECK(moved_a < 0.5 * moved_f);
    for (std::size_t i = 0; i < p.points.size(); ++i) {
        // without sigma_xy (or with --slope-window 1) the window is [A]'s
        REQUIRE(nostat.points[i].z == f.points[i].z);
        REQUIRE(off.points[i].z == f.points[i].z);
        // on the wall (slope 9.5 both sides) the window is the full one: the same result
        if (i >= 27 && i <= 33)
            REQUIRE(a.points[i].z == f.points[i].z);
    }
    PathFilterOptions bad;
    bad.slope_window = 0;
    REQUIRE_THROWS_AS(make_path_filter_params(bad, st), UsageError);
}
