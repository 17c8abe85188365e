#include "scanpath/features/mesh_accuracy.hpp"
#include "scanpath/io/json.hpp"
#include "scanpath/stages/feature_graph.hpp"

#include <catch2/catch.hpp>

#include <cmath>

#include "fixtures.hpp"

using namespace scanpath;
using namespace scanpath::features;

namespace {

double ridge_x(double y) {
    return 3 + 0.4 * y;
}
double roof_z(double x, double y) {
    return 2 - 0.8 * std::fabs(x - ridge_x(y));
}

MeshData roof_mesh() {
    auto paths = testing::raster_paths(10, 0, 1, 0, 10, 0.25, roof_z,
                                       [](int r) { return std::vector<double>{ridge_x(r)}; });
    for (auto& p : paths)
        for (auto& q : p)
            if (std::fabs(q.x - ridge_x(q.y)) < 1e-12)
                q.feature = FeatureKind::Upper;
    return testing::cdt_mesh(paths);
}

} // namespace

TEST_CASE("crease_coverage and vertical_error: feature edges restore the ridge", "[features]") {
    const MeshData before = roof_mesh();
    io::Json rep;
    const MeshData after = run_feature_graph(before, FeatureGraphStageOptions{}, rep);
    TruthCurve ridge;
    ridge.kind = 1;
    for (int k = 0; k <= 90; ++k) {
        const double y = k * 0.1;
        ridge.pts.push_back({ridge_x(y), y, 2});
    }
    CreaseCoverageOptions opt;
    opt.radius = 0.5;
    const auto c0 = crease_coverage(before, {ridge}, opt);
    const auto c1 = crease_coverage(after, {ridge}, opt);
    INFO("before " << c0.fraction << " after " << c1.fraction);
    REQUIRE(c0.length == Approx(std::hypot(3.6, 9)).epsilon(1e-6));
    REQUIRE(c1.fraction >= 0.99);
    REQUIRE(c0.fraction < c1.fraction);
    // the reasons for the uncovered length add up to it
    for (const auto* c : {&c0, &c1})
        CHECK(c->covered + c->along_not_sharp + c->sharp_not_along + c->neither ==
              Approx(c->length).epsilon(1e-9));
    CHECK(c0.covered < c0.length);
    const auto v0 = vertical_error(before, roof_z), v1 = vertical_error(after, roof_z);
    REQUIRE(v1.rms < v0.rms);
    REQUIRE(v1.max_abs < 1e-9); // every face is now planar on the roof
}

TEST_CASE("boundary_error: a trimmed square against its outline", "[features]") {
    // Unit square mesh [0,2]² of 8 triangles; the true footprint is [0,2] × [0,1.5].
    MeshData m;
    for (int j = 0; j <= 2; ++j)
        for (int i = 0; i <= 2; ++i) {
            PathPoint p;
            p.x = i;
            p.y = j;
            m.vertices.push_back(p);
        }
    for (std::uint32_t j = 0; j < 2; ++j)
        for (std::uint32_t i = 0; i < 2; ++i) {
            const std::uint32_t a = j * 3 + i, b = a + 1, c = a + 4, d = a + 3;
            m.faces.push_back({a, b, c});
            m.faces.push_back({a, c, d});
        }
    TruthCurve outline;
    outline.closed = true;
    outline.pts = {{0, 0, 0}, {2, 0, 0}, {2, 1.5, 0}, {0, 1.5, 0}};
    auto inside = [](double x, double y) { return x >= 0 && x <= 2 && y >= 0 && y <= 1.5; };
    const auto e = boundary_error(m, {outline}, inside, 0.25, 0.01);
    REQUIRE(e.loops == 1);
    REQUIRE(e.boundary_length == Approx(8));
    // Bottom and sides mostly on the outline, the top 0.5 away: mean = (2·0.5 + sides) / 8.
    REQUIRE(e.mean_distance > 0.1);
    REQUIRE(e.max_distance == Approx(0.5).margin(0.01));
    REQUIRE(e.area == Approx(4));
    REQUIRE(e.outside_area == Approx(1).margin(0.25));
    REQUIRE(e.outside_max <= 0.5);
    REQUIRE(e.outside_beyond > 0);
}
