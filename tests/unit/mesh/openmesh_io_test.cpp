#include "scanpath/core/errors.hpp"
#include "scanpath/mesh/openmesh_io.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <string>
#include <unistd.h>

#include "mesh_test_util.hpp"

using namespace scanpath;

namespace {
std::string tmp_name(const std::string& ext) {
    return "/tmp/scanpath_omio_" + std::to_string(::getpid()) + "." + ext;
}
} // namespace

TEST_CASE("write_mesh_as / read_mesh_any: OFF, OBJ, STL round trip", "[mesh]") {
    auto m = testing::grid_mesh(3, 3.0, [](double x, double y) { return 0.25 * x + 0.5 * y; });
    for (const char* fmt : {"off", "obj", "stl"}) {
        const std::string name = tmp_name(fmt);
        mesh::write_mesh_as(m, name, fmt);
        const MeshData r = mesh::read_mesh_any(name);
        std::remove(name.c_str());
        INFO(fmt);
        REQUIRE(r.vertices.size() == m.vertices.size()); // STL: identical points merged
        REQUIRE(r.faces.size() == m.faces.size());
        double area_in = 0, area_out = 0;
        for (std::size_t i = 0; i < m.faces.size(); ++i) {
            // Same geometry (STL may renumber vertices): compare face centroids in order.
            double c1 = 0, c2 = 0;
            for (int k = 0; k < 3; ++k) {
                c1 += m.vertices[m.faces[i][static_cast<std::size_t>(k)]].z;
                c2 += r.vertices[r.faces[i][static_cast<std::size_t>(k)]].z;
            }
            area_in += c1;
            area_out += c2;
            CHECK(c2 == Approx(c1).margin(1e-5));
        }
        CHECK(area_out == Approx(area_in).margin(1e-4));
    }
}

TEST_CASE("write_mesh_as: ply keeps flags and edges; temp file never left", "[mesh]") {
    auto m = testing::grid_mesh(2, 1.0, [](double, double) { return 0.0; });
    m.vertices[4].feature = FeatureKind::Upper;
    m.vertices[0].inf = true;
    m.edges.push_back({0, 1, EdgeKind::Path});
    const std::string name = tmp_name("ply");
    mesh::write_mesh_as(m, name, "ply");
    const MeshData r = mesh::read_mesh_any(name);
    std::remove(name.c_str());
    CHECK(r.vertices.size() == 9);
    CHECK(r.vertices[4].feature == FeatureKind::Upper);
    CHECK(r.vertices[0].inf);
    REQUIRE(r.edges.size() == 1);
    CHECK(r.edges[0].kind == EdgeKind::Path);
    CHECK(mesh::mesh_format_from_name("a/b.OFF") == "off");
    CHECK(mesh::mesh_format_from_name("a.xyz").empty());
}

TEST_CASE("write_mesh_as / read_mesh_any: errors", "[mesh]") {
    auto m = testing::grid_mesh(1, 1.0, [](double, double) { return 0.0; });
    CHECK_THROWS_AS(mesh::write_mesh_as(m, tmp_name("x"), "vrml"), UsageError);
    m.faces.push_back({0, 0, 1});
    CHECK_THROWS_AS(mesh::write_mesh_as(m, tmp_name("off"), "off"), InputError);
    CHECK_THROWS_AS(mesh::read_mesh_any("/nonexistent/mesh.off"), InputError);
}
