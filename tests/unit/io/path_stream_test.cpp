#include "scanpath/core/errors.hpp"
#include "scanpath/io/path_stream.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "support/temp_file.hpp"

using namespace scanpath;
using namespace scanpath::io;

namespace {
std::string temp_name() {
    return scanpath::testing::temp_name("ps");
}
std::string slurp(const std::string& f) {
    std::ifstream in(f, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}
std::string write_paths(const StreamHeader& h, const std::vector<Path>& paths) {
    const auto f = temp_name();
    {
        Output out(f);
        PathWriter w(out, h);
        for (const auto& p : paths)
            w.write(p);
        w.finish();
        out.commit();
    }
    auto s = slurp(f);
    std::remove(f.c_str());
    return s;
}
std::vector<Path> read_paths(const std::string& text, StreamHeader* h = nullptr) {
    const auto f = temp_name();
    std::ofstream(f, std::ios::binary) << text;
    LineReader lr(f);
    PathReader r(lr);
    auto v = r.read_all();
    if (h)
        *h = r.header();
    std::remove(f.c_str());
    return v;
}
} // namespace

TEST_CASE("PathWriter/PathReader: write, read, write gives identical bytes", "[io]") {
    StreamHeader h;
    h.columns = {"x", "y", "z", "inf", "feature", "value", "steiner", "av"};
    h.set_stat("units", "mm");
    h.set_stat("phi", 0.1 + 0.2);
    h.history.push_back("scanpath-split 0.1.0 --plate=auto");
    std::vector<Path> paths(2);
    paths[0].attrs = {{"path", "0"}, {"kind", "inf"}, {"label", ""}};
    for (int i = 0; i < 5; ++i) {
        PathPoint p;
        p.x = 1e6 + i * 0.1;
        p.y = -i / 3.0;
        p.z = i * 1e-9;
        p.inf = i % 2;
        p.feature = i == 2 ? FeatureKind::Upper : i == 3 ? FeatureKind::Lower : FeatureKind::None;
        p.value = i * 0.25;
        p.steiner = i == 4;
        paths[0].points.push_back(p);
        paths[0].extra.push_back(i * 0.5);
    }
    paths[1].attrs = {{"path", "1"}};
    paths[1].points.push_back(PathPoint{});
    paths[1].extra.push_back(7);
    const auto text = write_paths(h, paths);
    CHECK(
        text.rfind("# scanpath-paths v1 end-line\n# columns: x y z inf feature value steiner av\n",
                   0) == 0);
    const std::string end = "\n# end: paths=2 points=6\n";
    REQUIRE(text.size() > end.size());
    CHECK(text.substr(text.size() - end.size()) == end);
    StreamHeader h2;
    const auto back = read_paths(text, &h2);
    REQUIRE(back.size() == 2);
    CHECK(h2.ours);
    CHECK(h2.stat("phi") == h.stat("phi"));
    CHECK(h2.history == h.history);
    CHECK(back[0].points[2].feature == FeatureKind::Upper);
    CHECK(back[0].points[3].feature == FeatureKind::Lower);
    CHECK(back[0].points[1].x == paths[0].points[1].x);
    CHECK(back[0].extra == paths[0].extra);
    CHECK(back[0].attrs == paths[0].attrs);
    CHECK(write_paths(h2, back) == text);
}

TEST_CASE("PathReader: plain GMT multisegment file", "[io]") {
    const std::string gmt = "# made by GMT\n1 2 3 9 text\n2 3 4 9\n> -Z5\n\n5 6 7\n>\n>\n8 9 10\n";
    StreamHeader h;
    const auto v = read_paths(gmt, &h);
    CHECK_FALSE(h.ours);
    REQUIRE(v.size() == 3);
    CHECK(v[0].points.size() == 2);
    CHECK(v[1].attrs.size() == 1);
    CHECK(v[1].attrs[0].first == "-Z5");
    CHECK(v[2].points[0].z == 10);
}

TEST_CASE("PathReader: errors name file and line", "[io]") {
    auto msg = [](const std::string& t) -> std::string {
        try {
            read_paths(t);
        } catch (const InputError& e) {
            return std::to_string(e.line()) + ": " + e.what();
        }
        return "";
    };
    CHECK(msg("# scanpath-paths v1\n# columns: x y z inf\n> path=0\n1 2 3\n") ==
          "4: expected 4 columns (x y z inf), found 3");
    CHECK(msg("# scanpath-paths v9\n") ==
          "1: path stream version 9 is not supported (this build reads v1)");
    CHECK(msg("# scanpath-mesh v1\n").find("expected a path stream") != std::string::npos);
    CHECK(msg("> a\n1 2 x\n") == "2: column 3 (z): not a number: 'x'");
    CHECK(msg("> a\n1 2 nan\n") == "2: column 3 (z): not a finite number: 'nan'");
    CHECK(msg("1 2\n").find("found 2") != std::string::npos);
    CHECK(read_paths("").empty());
    CHECK(read_paths("# scanpath-paths v1\n# columns: x y z\n").empty());
}

namespace {
// read_paths with the warnings collected; the error message ("line: what") or "".
std::string read_noting(const std::string& text, std::vector<std::string>& warnings,
                        std::size_t* n_paths = nullptr) {
    const auto f = temp_name();
    std::ofstream(f, std::ios::binary) << text;
    LineReader lr(f);
    lr.set_warning_sink([&](const std::string& m) { warnings.push_back(m); });
    std::string err;
    try {
        PathReader r(lr);
        const auto v = r.read_all();
        if (n_paths)
            *n_paths = v.size();
    } catch (const InputError& e) {
        err = std::to_string(e.line()) + ": " + e.what();
    }
    std::remove(f.c_str());
    return err;
}

std::string stream_of(int n_paths, int n_points) {
    StreamHeader h;
    std::vector<Path> paths(static_cast<std::size_t>(n_paths));
    for (int k = 0; k < n_paths; ++k)
        for (int i = 0; i < n_points; ++i) {
            PathPoint p;
            p.x = i * 0.5;
            p.y = k;
            paths[static_cast<std::size_t>(k)].points.push_back(p);
        }
    return write_paths(h, paths);
}
} // namespace

TEST_CASE("PathReader: a stream cut at a line boundary is refused (end line)", "[io]") {
    const std::string full = stream_of(6, 10);
    std::vector<std::string> w;
    std::size_t n = 0;
    CHECK(read_noting(full, w, &n).empty());
    CHECK(n == 6);
    CHECK(w.empty());
    // every cut at a line end before the end line: an error, never fewer paths
    std::size_t cuts = 0;
    for (std::size_t at = full.find('\n'); at + 1 < full.size(); at = full.find('\n', at + 1)) {
        const std::string cut = full.substr(0, at + 1);
        const std::string err = read_noting(cut, w);
        CHECK(err.find("truncated path stream") != std::string::npos);
        ++cuts;
    }
    CHECK(cuts == 2 + 6 * 11);
    // cut inside a number of the last row (a short last row, or the end line missing)
    const std::string mid = full.substr(0, full.rfind("# end:") - 2);
    CHECK_FALSE(read_noting(mid, w).empty());
    CHECK(read_noting(full.substr(0, full.rfind("# end:") - 1), w).find("truncated path stream") !=
          std::string::npos);
}

TEST_CASE("PathReader: the end line's counts, place and form are checked", "[io]") {
    const std::string full = stream_of(2, 3);
    std::vector<std::string> w;
    auto with = [&](const std::string& from, const std::string& to) {
        std::string t = full;
        t.replace(t.find(from), from.size(), to);
        return read_noting(t, w);
    };
    CHECK(with("points=6", "points=5") ==
          "11: the end line counts 2 paths and 5 points, the stream has 2 and 6 (lines lost or "
          "added)");
    CHECK(with("paths=2", "paths=x").find("malformed end line") != std::string::npos);
    CHECK(read_noting(full + "> path=9\n1 2 3\n", w) == "12: data after the '# end:' line");
    CHECK(read_noting(full + "# end: paths=2 points=6\n", w) == "12: a second '# end:' line");
    // an empty stream: the end line right after the header
    std::size_t n = 9;
    CHECK(read_noting(stream_of(0, 0), w, &n).empty());
    CHECK(n == 0);
}

TEST_CASE("PathReader: an old stream without the end line reads, with a warning", "[io]") {
    std::vector<std::string> w;
    std::size_t n = 0;
    CHECK(read_noting("# scanpath-paths v1\n# columns: x y z\n> path=0\n1 2 3\n", w, &n).empty());
    CHECK(n == 1);
    REQUIRE(w.size() == 1);
    CHECK(w[0].find(":4: no '# end:' line") != std::string::npos);
    // plain GMT: no warning; an empty input: a warning
    w.clear();
    CHECK(read_noting("> a\n1 2 3\n", w, &n).empty());
    CHECK(w.empty());
    CHECK(read_noting("", w, &n).empty());
    REQUIRE(w.size() == 1);
    CHECK(w[0].find("empty input") != std::string::npos);
}

TEST_CASE("PathReader: magnitudes outside [1e-100, 1e100] are refused", "[io]") {
    // 1e308 made path-triangulate crash, 1e-300 (fuzzing) the edge forcing fail an invariant
    std::vector<std::string> w;
    CHECK(read_noting("> a\n1e308 0 0\n", w) ==
          "2: column 1 (x): value out of range (|v| > 1e100 or < 1e-100): '1e308'");
    CHECK(read_noting("> a\n0 5e-300 0\n", w) ==
          "2: column 2 (y): value out of range (|v| > 1e100 or < 1e-100): '5e-300'");
    CHECK(read_noting("> a\n0 -0 1e-100\n-1e100 0 0\n", w).empty());
}
