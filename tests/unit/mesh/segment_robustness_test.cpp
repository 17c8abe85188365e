// mesh-segment on awkward meshes: holes, several components, non-manifold spots, degenerate
// faces, a sideways up vector, and the errors where it cannot proceed.
#include "scanpath/core/errors.hpp"
#include "scanpath/mesh/segment_topology.hpp"
#include "scanpath/stages/mesh_segment.hpp"

#include <catch2/catch.hpp>

#include <cmath>

#include "support/two_part_mesh.hpp"

using namespace scanpath;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<mesh::Vec3d> picks(const testing::TwoPartSpec& s, std::vector<double> degrees,
                               const testing::P3& offset = {0, 0, 0}) {
    std::vector<mesh::Vec3d> out;
    for (double d : degrees) {
        auto p = testing::interface_point(s, d * kPi / 180);
        out.push_back({p[0] + offset[0], p[1] + offset[1], p[2] + offset[2]});
    }
    return out;
}

double agreement_first(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b,
                       std::size_t n) {
    std::size_t same = 0;
    for (std::size_t i = 0; i < n; ++i)
        same += a[i] == b[i];
    return static_cast<double>(same) / static_cast<double>(n);
}

} // namespace

TEST_CASE("segment_topology: edges and boundary and non-manifold and degenerate faces",
          "[mesh][segment]") {
    MeshData m;
    for (int i = 0; i < 5; ++i) {
        PathPoint p;
        p.x = i % 2;
        p.y = i / 2;
        p.z = i == 4 ? 1 : 0;
        m.vertices.push_back(p);
    }
    m.faces = {{0, 1, 2}, {1, 3, 2}, {1, 2, 4}, {0, 0, 3}}; // edge 1-2 has three faces
    const auto t = mesh::build_segment_topology(m);
    CHECK(t.degenerate_faces == 1);
    CHECK(t.face_ok[3] == 0);
    CHECK(t.n_edges() == 7);
    CHECK(t.nonmanifold_edges == 1);
    CHECK(t.boundary_edges == 6);
    std::vector<std::uint32_t> comp;
    CHECK(mesh::face_components(t, comp) == 1);
    CHECK(comp[3] == UINT32_MAX);
    for (std::size_t e = 0; e < t.n_edges(); ++e)
        CHECK(t.edges[e][0] < t.edges[e][1]);
}

TEST_CASE("segment_mesh: open drum without caps (two holes)", "[mesh][segment]") {
    testing::TwoPartSpec s;
    s.caps = false;
    const auto tp = testing::make_two_part_mesh(s);
    MeshSegmentOptions opt;
    opt.closed = true;
    const auto r = segment_mesh(tp.mesh, picks(s, {0, 120, 240}), opt);
    CHECK(testing::agreement(r.part, tp.truth) >= 0.98);
    CHECK(r.report.dump().find("\"boundary_edges\": 320") != std::string::npos);
}

TEST_CASE("segment_mesh: several components", "[mesh][segment]") {
    const testing::TwoPartSpec s;
    const auto tp = testing::make_two_part_mesh(s);
    MeshData m = tp.mesh;
    auto truth = tp.truth;
    testing::append_mesh(m, tp.mesh, {30, 0, 0}); // a second drum: no path on it
    truth.insert(truth.end(), tp.truth.begin(), tp.truth.end());
    testing::TwoPartSpec small;
    small.radius = 2;
    small.height = 2;
    small.n_theta = 24;
    small.n_z = 6;
    small.depth = 0;
    small.crown = 0;
    testing::append_mesh(m, testing::make_two_part_mesh(small).mesh, {0, 30, 5.5}); // floats high
    MeshSegmentOptions opt;
    opt.closed = true;
    SECTION("the cut drum is right; the others are labelled without a path") {
        const auto r = segment_mesh(m, picks(s, {10, 130, 250}), opt);
        CHECK(agreement_first(r.part, truth, tp.truth.size()) >= 0.98);
        CHECK(r.labels.graph_cut == 1);  // the second drum, by max-flow alone
        CHECK(r.labels.upper_only >= 2); // upper half of drum 1 and the small one
        for (std::size_t f = truth.size(); f < m.faces.size(); ++f)
            CHECK(r.part[f] == mesh::kUpper); // the small drum is only top seeds
    }
    SECTION("control points on different components are an error") {
        auto cps = picks(s, {10, 130});
        cps.push_back(picks(s, {250}, {30, 0, 0})[0]);
        CHECK_THROWS_AS(segment_mesh(m, cps, opt), mesh::NoPathError);
        CHECK_THROWS_WITH(segment_mesh(m, cps, opt),
                          Catch::Contains("control points 2 and 3 are not connected"));
    }
}

TEST_CASE("segment_mesh: non-manifold fin and degenerate faces", "[mesh][segment]") {
    const testing::TwoPartSpec s;
    auto tp = testing::make_two_part_mesh(s);
    MeshData& m = tp.mesh;
    // A fin on a top-cap edge (third triangle on that edge), a bow-tie vertex and a sliver.
    const auto e0 = m.faces.back()[0], e1 = m.faces.back()[1];
    PathPoint tip = m.vertices[e0];
    tip.z += 3;
    m.vertices.push_back(tip);
    m.faces.push_back({e0, e1, static_cast<std::uint32_t>(m.vertices.size() - 1)});
    m.faces.push_back({e1, e1, e0});
    tp.truth.push_back(m.vertices[e0].z > 0 ? mesh::kUpper : mesh::kLower);
    tp.truth.push_back(tp.truth.back());
    MeshSegmentOptions opt;
    opt.closed = true;
    const auto r = segment_mesh(m, picks(s, {10, 130, 250}), opt);
    CHECK(testing::agreement(r.part, tp.truth) >= 0.98);
    CHECK(r.report.dump().find("\"nonmanifold_edges\": 1") != std::string::npos);
    CHECK(r.report.dump().find("\"degenerate_faces\": 1") != std::string::npos);
}

TEST_CASE("segment_mesh: up vector along x", "[mesh][segment]") {
    const testing::TwoPartSpec s;
    auto tp = testing::make_two_part_mesh(s);
    for (auto& v : tp.mesh.vertices) { // rotate z → x: (x, y, z) → (z, y, −x)
        const double x = v.x;
        v.x = v.z;
        v.z = -x;
    }
    auto cps = picks(s, {10, 100, 190, 280});
    for (auto& p : cps)
        p = {p[2], p[1], -p[0]};
    MeshSegmentOptions opt;
    opt.closed = true;
    opt.up = {2, 0, 0};
    const auto r = segment_mesh(tp.mesh, cps, opt);
    CHECK(testing::agreement(r.part, tp.truth) >= 0.98);
}

TEST_CASE("segment_mesh: errors", "[mesh][segment]") {
    const testing::TwoPartSpec s;
    const auto tp = testing::make_two_part_mesh(s);
    MeshSegmentOptions opt;
    CHECK_THROWS_AS(segment_mesh(tp.mesh, picks(s, {0}), opt), UsageError);
    opt.closed = true;
    CHECK_THROWS_AS(segment_mesh(tp.mesh, picks(s, {0, 90}), opt), UsageError);
    opt.closed = false;
    opt.up = {0, 0, 0};
    CHECK_THROWS_AS(segment_mesh(tp.mesh, picks(s, {0, 90}), opt), UsageError);
    opt.up = {0, 0, 1};
    opt.labels.top_above = -10;
    opt.labels.bottom_below = 10;
    CHECK_THROWS_AS(segment_mesh(tp.mesh, picks(s, {0, 90}), opt), UsageError);
    // A flat mesh across the up vector.
    MeshData flat;
    for (int i = 0; i < 4; ++i) {
        PathPoint p;
        p.x = i % 2;
        p.y = i / 2;
        flat.vertices.push_back(p);
    }
    flat.faces = {{0, 1, 3}, {0, 3, 2}};
    MeshSegmentOptions o2;
    CHECK_THROWS_WITH(segment_mesh(flat, {{0, 0, 0}, {1, 1, 0}}, o2),
                      Catch::Contains("no extent along the up vector"));
}
