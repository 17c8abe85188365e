#include "scanpath/core/errors.hpp"
#include "scanpath/trim/point_deviation.hpp"

#include <catch2/catch.hpp>

using namespace scanpath;
using namespace scanpath::trim;

namespace {
PathPoint pt(double x, double y, double z, bool inf = false) {
    PathPoint p;
    p.x = x;
    p.y = y;
    p.z = z;
    p.inf = inf;
    return p;
}
// the unit square at height z, two triangles
MeshData square(double z) {
    MeshData m;
    m.vertices = {pt(0, 0, z), pt(1, 0, z), pt(1, 1, z), pt(0, 1, z)};
    m.faces = {{0, 1, 2}, {0, 2, 3}};
    return m;
}
} // namespace

TEST_CASE("point_deviation: distances of the points over the mesh; outside and ∞ counted",
          "[features]") {
    const MeshData m = square(0);
    const std::vector<PathPoint> pts = {pt(0.5, 0.5, 0.1), pt(0.25, 0.75, -0.02), pt(2, 2, 0),
                                        pt(0.5, 0.5, 0, true)};
    const auto d = point_deviation(m, nullptr, pts, pts, 0.05);
    CHECK(d.points == 4);
    CHECK(d.inf == 1);
    CHECK(d.outside == 1);
    CHECK(d.measured == 2);
    CHECK(d.max == Approx(0.1));
    CHECK(d.where[2] == 0.1);
    CHECK(d.mean == Approx(0.06));
    CHECK(d.rms == Approx(std::sqrt((0.01 + 0.0004) / 2)));
    CHECK(d.h_max == Approx(0.1));
    CHECK(d.beyond == 1);
}

TEST_CASE("point_deviation: over the mesh in the frame, nearest in the world", "[features]") {
    // the frame mesh is flat; the world mesh is the same faces one unit higher (a translated
    // frame): a point 0.25 above the world mesh lies on the frame mesh
    const MeshData f = square(0), w = square(1);
    const std::vector<PathPoint> fp = {pt(0.5, 0.5, 0)}, wp = {pt(0.5, 0.5, 1.25)};
    const auto d = point_deviation(f, &w.vertices, fp, wp, 0);
    CHECK(d.measured == 1);
    CHECK(d.max == Approx(0.25));
    CHECK(d.h_max == 0);
    CHECK(d.beyond == 0); // no bound given
}

TEST_CASE("point_deviation: the 99th percentile and an empty mesh", "[features]") {
    const MeshData m = square(0);
    std::vector<PathPoint> pts;
    for (int i = 1; i <= 100; ++i)
        pts.push_back(pt(0.5, 0.5, 0.01 * i));
    const auto d = point_deviation(m, nullptr, pts, pts, 0.5);
    CHECK(d.p99 == Approx(0.99));
    CHECK(d.max == Approx(1.0));
    CHECK(d.beyond == 50);
    const auto e = point_deviation(MeshData{}, nullptr, pts, pts, 0);
    CHECK(e.measured == 0);
    CHECK(e.points == 100);
    CHECK_THROWS_AS(point_deviation(m, nullptr, pts, {}, 0), InternalError);
}
