#include "scanpath/core/errors.hpp"
#include "scanpath/plot/views.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <unistd.h>

#include "../mesh/mesh_test_util.hpp"

using namespace scanpath;
using namespace scanpath::plot;

namespace {

std::vector<Path> roof_paths(int npaths, int npts, StreamHeader& h) {
    h.columns = {"x", "y", "z", "inf", "feature", "value", "av", "cv", "uv", "nv"};
    std::vector<Path> ps;
    for (int j = 0; j < npaths; ++j) {
        Path p;
        p.attrs.emplace_back("path", std::to_string(10 + j));
        for (int i = 0; i < npts; ++i) {
            PathPoint q;
            q.x = 20.0 * i / (npts - 1);
            q.y = 2.0 * j;
            q.z = 5 - std::fabs(q.x - 10) * 0.4;
            q.inf = q.x > 18;
            if (i == npts / 2)
                q.feature = FeatureKind::Upper;
            if (i == npts / 4)
                q.feature = FeatureKind::Lower;
            p.points.push_back(q);
            for (int k = 0; k < 4; ++k)
                p.extra.push_back(std::fabs(std::sin(0.3 * i + k)));
        }
        ps.push_back(p);
    }
    return ps;
}

// Valid XML by xmllint (libxml2-utils), when it is installed.
bool xml_valid(const std::string& svg) {
    if (::access("/usr/bin/xmllint", X_OK) != 0)
        return true;
    const std::string name = "/tmp/scanpath_plot_test_" + std::to_string(::getpid()) + ".svg";
    {
        std::ofstream f(name, std::ios::binary);
        f << svg;
    }
    const int rc = std::system(("/usr/bin/xmllint --noout " + name + " 2>/dev/null").c_str());
    std::remove(name.c_str());
    return rc == 0;
}

} // namespace

TEST_CASE("plot_top: valid XML, byte-stable, features and ∞ drawn", "[plot]") {
    StreamHeader h;
    const auto paths = roof_paths(5, 41, h);
    auto mesh = testing::grid_mesh(4, 20.0, [](double, double) { return 0.0; });
    mesh.edges.push_back({0, 1, EdgeKind::Feature});
    ScanPlotOptions opt;
    opt.title = "roof <test> & co";
    const std::string a = plot_top(paths, h, &mesh, opt);
    const std::string b = plot_top(paths, h, &mesh, opt);
    CHECK(a == b);
    CHECK(a.rfind("<?xml", 0) == 0);
    CHECK(a.find("roof &lt;test&gt; &amp; co") != std::string::npos);
    CHECK(a.find("#969696") != std::string::npos); // ∞-part grey
    CHECK(a.find("#d62728") != std::string::npos); // upper feature
    CHECK(a.find("#1f3fbf") != std::string::npos); // lower feature
    CHECK(a.find("class=\"boundary\"") != std::string::npos);
    CHECK(xml_valid(a));
}

TEST_CASE("plot_profile: valuations panel, selection by id, raw overlay", "[plot]") {
    StreamHeader h;
    const auto paths = roof_paths(4, 30, h);
    StreamHeader rh;
    auto raw = roof_paths(4, 90, rh);
    ScanPlotOptions opt;
    opt.path_from = 11;
    opt.path_to = 12;
    const std::string s = plot_profile(paths, h, &raw, &rh, opt);
    CHECK(s.find("class=\"valuations\"") != std::string::npos);
    CHECK(s.find("path 11") != std::string::npos);
    CHECK(s.find("path 12") != std::string::npos);
    CHECK(s.find("path 13") == std::string::npos);
    CHECK(s.find("class=\"raw\"") != std::string::npos);
    CHECK(xml_valid(s));
    CHECK(s == plot_profile(paths, h, &raw, &rh, opt));
    opt.path_from = opt.path_to = 99;
    CHECK_THROWS_AS(plot_profile(paths, h, nullptr, nullptr, opt), UsageError);
}

TEST_CASE("plot_shaded: polygons for small meshes, bounded raster for big ones", "[plot]") {
    const auto small =
        testing::grid_mesh(6, 10.0, [](double x, double y) { return std::sin(x) + y * 0.1; });
    ScanPlotOptions opt;
    const std::string p = plot_shaded(small, opt);
    CHECK(p.find("class=\"triangles\"") != std::string::npos);
    CHECK(xml_valid(p));
    const auto big =
        testing::grid_mesh(250, 10.0, [](double x, double y) { return std::sin(x) * std::cos(y); });
    REQUIRE(big.faces.size() == 125000);
    opt.shading = "lambert";
    const std::string r = plot_shaded(big, opt);
    CHECK(r.find("class=\"raster\"") != std::string::npos);
    // Size follows the picture (≤ one rectangle per 2 px cell), not the 125k triangles.
    CHECK(r.size() < 3000000);
    CHECK(xml_valid(r));
    CHECK(r == plot_shaded(big, opt));
    opt.shading = "height";
    CHECK(plot_shaded(big, opt).find("class=\"colour-bar\"") != std::string::npos);
}
