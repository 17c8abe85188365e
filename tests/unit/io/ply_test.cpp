#include "scanpath/io/ply.hpp"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "support/temp_file.hpp"

using namespace scanpath;

namespace {
MeshData sample_mesh() {
    MeshData m;
    m.header.set_stat("units", "mm");
    m.header.history.push_back("path-triangulate 0.1.0");
    const double xy[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (int i = 0; i < 4; ++i) {
        PathPoint p;
        p.x = xy[i][0] + 1e6;
        p.y = xy[i][1];
        p.z = 0.1 * i;
        p.inf = i == 3;
        p.feature = i == 1 ? FeatureKind::Lower : FeatureKind::None;
        p.value = i == 1 ? 0.75 : 0;
        m.vertices.push_back(p);
    }
    m.faces = {{0, 1, 2}, {0, 2, 3}};
    m.edges = {{0, 1, EdgeKind::Path}, {2, 3, EdgeKind::Inf}};
    return m;
}
std::string name(const char* tag) {
    return scanpath::testing::temp_name(tag, ".ply");
}
} // namespace

TEST_CASE("write_ply/read_ply: round trip", "[io]") {
    const auto f = name("rt");
    const MeshData m = sample_mesh();
    {
        io::Output out(f);
        io::write_ply(out, m);
        out.commit();
    }
    io::LineReader lr(f);
    const MeshData b = io::read_ply(lr);
    CHECK(b.header.ours);
    CHECK(b.header.history == m.header.history);
    REQUIRE(b.vertices.size() == 4);
    CHECK(b.vertices[0].x == 1e6);
    CHECK(b.vertices[3].inf);
    CHECK(b.vertices[1].feature == FeatureKind::Lower);
    CHECK(b.vertices[1].value == 0.75);
    CHECK(b.faces == m.faces);
    REQUIRE(b.edges.size() == 2);
    CHECK(b.edges[1].kind == EdgeKind::Inf);
    std::remove(f.c_str());
}

TEST_CASE("write_ply: OpenMesh reads our PLY", "[io][interop]") {
    const auto f = name("om");
    {
        io::Output out(f);
        io::write_ply(out, sample_mesh());
        out.commit();
    }
    OpenMesh::TriMesh_ArrayKernelT<> mesh;
    REQUIRE(OpenMesh::IO::read_mesh(mesh, f));
    CHECK(mesh.n_vertices() == 4);
    CHECK(mesh.n_faces() == 2);
    std::remove(f.c_str());
}
