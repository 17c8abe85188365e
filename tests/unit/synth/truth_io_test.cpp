// truth_io_test.cpp: text formats of scans and ground truth (synth/truth_io.hpp).
#include "scanpath/core/errors.hpp"
#include "scanpath/io/output.hpp"
#include "scanpath/synth/truth_io.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace scanpath;
using namespace scanpath::synth;

namespace {
std::string tmp_path(const std::string& leaf) {
    return "/tmp/scanpath_truth_io_test_" + std::to_string(::getpid()) + "_" + leaf;
}
void write_text(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}
} // namespace

TEST_CASE("truth_text: header and columns lines then one row per point", "[synth]") {
    ScanSpec sp;
    sp.object = Object::Steps;
    sp.strategy = Strategy::ZigZag;
    sp.target_points = 1000;
    sp.seed = 9;
    const Scan s = generate_scan(sp);
    const std::string t = truth_text(s);
    std::istringstream in(t);
    std::string l1, l2, row;
    std::getline(in, l1);
    std::getline(in, l2);
    CHECK(l1.rfind("# scanpath-truth v1 object=steps strategy=zigzag sampling=arc points=", 0) ==
          0);
    CHECK(l1.find(" seed=9") != std::string::npos);
    CHECK(l1.find(" z_plate=0 ") != std::string::npos);
    CHECK(l2 == "# columns: path_id inf");
    std::size_t rows = 0;
    while (std::getline(in, row)) {
        ++rows;
    }
    CHECK(rows == s.points.size());
}

TEST_CASE("write_truth / read_truth: round trip through a file", "[synth]") {
    ScanSpec sp;
    sp.object = Object::Piston;
    sp.strategy = Strategy::CrossRaster;
    sp.target_points = 3000;
    const Scan s = generate_scan(sp);
    const std::string path = tmp_path("a.truth");
    {
        io::Output out(path);
        write_truth(out, s);
        out.commit();
    }
    const Truth t = read_truth(path);
    std::remove(path.c_str());
    CHECK(t.path_id == s.path_id);
    CHECK(t.inf == s.inf);
    CHECK(t.header.at("object") == "piston");
    CHECK(t.header.at("strategy") == "cross-raster");
    CHECK(t.header.at("points") == std::to_string(s.points.size()));
    CHECK(t.header.at("paths") == std::to_string(s.path_count()));
    CHECK(std::stod(t.header.at("spacing")) == s.spacing); // shortest round trip
}

TEST_CASE("write_curves / read_curves: GMT multisegment round trip", "[synth]") {
    ScanSpec sp;
    sp.object = Object::Roof;
    sp.target_points = 1000;
    const Scan s = generate_scan(sp);
    const std::string text = curves_text(s.creases);
    CHECK(text.rfind("# scanpath-paths v1\n# columns: x y z\n> kind=upper closed=0 label=", 0) ==
          0);
    CHECK(text.find("> kind=lower closed=1 label=foot\n") != std::string::npos);
    const std::string path = tmp_path("a.creases");
    write_text(path, text);
    const auto back = read_curves(path);
    std::remove(path.c_str());
    REQUIRE(back.size() == s.creases.size());
    for (std::size_t i = 0; i < back.size(); ++i) {
        CHECK(back[i].kind == s.creases[i].kind);
        CHECK(back[i].closed == s.creases[i].closed);
        CHECK(back[i].label == s.creases[i].label);
        CHECK(back[i].pts == s.creases[i].pts); // bit-exact
    }
}

TEST_CASE("points_xyz_text: three shortest round-trip numbers per line", "[synth]") {
    Scan s;
    s.points = {{0.1, -0.0, 1e20}, {1.5, 2, 3}};
    CHECK(points_xyz_text(s) == "0.1 0 1e+20\n1.5 2 3\n");
}

TEST_CASE("read_truth / read_curves: malformed input is an InputError with the line", "[synth]") {
    const std::string path = tmp_path("bad.truth");
    write_text(path, "# scanpath-truth v1 object=plane\n# columns: path_id inf\n0 0\n0 2\n");
    try {
        (void)read_truth(path);
        FAIL("no exception");
    } catch (const InputError& e) {
        CHECK(e.line() == 4);
    }
    write_text(path, "0 0\n");
    CHECK_THROWS_AS(read_truth(path), InputError);
    write_text(path, "# scanpath-paths v1\n> kind=sideways closed=0\n");
    CHECK_THROWS_AS(read_curves(path), InputError);
    write_text(path, "# scanpath-paths v1\n1 2 3\n");
    CHECK_THROWS_AS(read_curves(path), InputError);
    std::remove(path.c_str());
}
