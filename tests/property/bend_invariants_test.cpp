// bend-detect invariants on seeded random profiles: determinism and streaming, reversal
// symmetry, a z offset, the same scan in metres, columns carried through.
#include "scanpath/geom/bend_selection.hpp"
#include "scanpath/geom/profile_stats.hpp"
#include "scanpath/geom/profile_synth.hpp"
#include "scanpath/io/path_stream.hpp"
#include "scanpath/stages/bend_detect.hpp"

#include <catch2/catch.hpp>
#include <spdlog/sinks/null_sink.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "support/temp_file.hpp"

using namespace scanpath;
using namespace scanpath::geom;

namespace {

Path random_path(std::uint64_t seed, double scale = 1, double z_offset = 0) {
    ProfileRng rng(seed * 104729);
    TestProfileSpec s;
    s.spacing = 0.1 + 0.3 * rng.uniform01();
    s.noise_z = 0.01 * rng.uniform01();
    s.jitter = 0.3 * rng.uniform01();
    s.seed = seed;
    Path p = make_test_profile(s);
    for (auto& q : p.points) {
        q.x *= scale;
        q.y *= scale;
        q.z = (q.z + z_offset) * scale;
    }
    return p;
}

BendParams params_for(const Path& p, double mm_per_unit = 1) {
    ProfileStatsAccumulator acc;
    acc.add_path(p.points);
    BendDetectOptions opt;
    opt.mm_per_unit = mm_per_unit;
    return make_bend_params(opt, acc.result());
}

std::vector<std::pair<std::size_t, int>> features(const std::vector<PathPoint>& pts) {
    std::vector<std::pair<std::size_t, int>> f;
    for (std::size_t i = 0; i < pts.size(); ++i)
        if (pts[i].feature != FeatureKind::None)
            f.emplace_back(i, static_cast<int>(pts[i].feature));
    return f;
}

std::string slurp(const std::string& f) {
    std::ifstream in(f, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

} // namespace

TEST_CASE("bend_detect: reversing a path mirrors its feature points", "[property]") {
    int same = 0, total = 0;
    for (std::uint64_t seed = 1; seed <= 30; ++seed) {
        Path p = random_path(seed);
        Path r = p;
        std::reverse(r.points.begin(), r.points.end());
        const BendParams prm = params_for(p);
        BendValuations v;
        detect_bends(p.points, prm, v);
        detect_bends(r.points, prm, v);
        const auto fp = features(p.points);
        auto fr = features(r.points);
        for (auto& [i, k] : fr)
            i = p.points.size() - 1 - i;
        std::sort(fr.begin(), fr.end());
        total += static_cast<int>(std::max(fp.size(), fr.size()));
        for (const auto& f : fp)
            same += std::binary_search(fr.begin(), fr.end(), f);
    }
    INFO(same << " of " << total << " feature points mirrored exactly");
    CHECK(same >= 0.97 * total); // ties in fv and rounding of the arc length may differ
}

TEST_CASE("bend_detect: a z offset and a change of units keep the feature points", "[property]") {
    const auto seed = GENERATE(range(1u, 21u));
    Path a = random_path(seed), b = random_path(seed, 0.001, 0), c = random_path(seed, 1, 100);
    BendValuations v;
    detect_bends(a.points, params_for(a), v);
    detect_bends(b.points, params_for(b, 1000), v);
    detect_bends(c.points, params_for(c), v);
    CHECK(features(a.points) == features(b.points));
    CHECK(features(a.points) == features(c.points));
}

TEST_CASE("bend_detect: stream run = per-path detection, deterministic, columns kept",
          "[property]") {
    const auto seed = GENERATE(range(1u, 6u));
    StreamHeader h;
    h.columns = {"x", "y", "z", "t"}; // an extra column to carry through
    std::vector<Path> paths;
    ProfileStatsAccumulator acc;
    for (int k = 0; k < 4; ++k) {
        Path p = random_path(seed * 10 + static_cast<std::uint64_t>(k));
        p.attrs = {{"path", std::to_string(k)}, {"pass", "3"}};
        for (std::size_t i = 0; i < p.points.size(); ++i)
            p.extra.push_back(static_cast<double>(i) * 0.5);
        acc.add_path(p.points);
        paths.push_back(p);
    }
    set_profile_stats(h, acc.result());
    const auto in_name = scanpath::testing::temp_name("bdi");
    {
        io::Output out(in_name);
        io::PathWriter w(out, h);
        for (const auto& p : paths)
            w.write(p);
        w.finish();
        out.commit();
    }
    auto log =
        std::make_shared<spdlog::logger>("t", std::make_shared<spdlog::sinks::null_sink_mt>());
    auto run = [&](bool all) {
        const auto out_name = scanpath::testing::temp_name("bdo");
        io::LineReader lr(in_name);
        io::PathReader r(lr);
        io::Output out(out_name);
        BendDetectOptions opt;
        opt.all_valuations = all;
        run_bend_detect(r, out, opt, "bend-detect test", *log);
        out.commit();
        auto s = slurp(out_name);
        std::remove(out_name.c_str());
        return s;
    };
    const std::string a = run(true);
    REQUIRE(a == run(true));
    // read back: same paths, attributes, extra column t, features as per-path detection
    const auto out_name = scanpath::testing::temp_file(a, "bdr");
    io::LineReader lr(out_name);
    io::PathReader r(lr);
    REQUIRE(r.header().columns == std::vector<std::string>{"x", "y", "z", "t", "feature", "value",
                                                           "av", "cv", "uv", "nv"});
    REQUIRE(r.header().history.back() == "bend-detect test");
    const auto got = r.read_all();
    REQUIRE(got.size() == paths.size());
    BendDetectOptions opt;
    const BendParams prm = make_bend_params(opt, acc.result());
    for (std::size_t k = 0; k < paths.size(); ++k) {
        Path e = paths[k];
        BendValuations v;
        detect_bends(e.points, prm, v);
        REQUIRE(got[k].attrs == e.attrs);
        REQUIRE(features(got[k].points) == features(e.points));
        for (std::size_t i = 0; i < e.points.size(); ++i) {
            REQUIRE(got[k].extra[i * 5 + 0] == paths[k].extra[i]);
            REQUIRE(got[k].extra[i * 5 + 4] == v.nv(i));
        }
    }
    std::remove(in_name.c_str());
    std::remove(out_name.c_str());
}
