#include "scanpath/core/errors.hpp"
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

namespace {
std::string ply_text(const MeshData& m) {
    const auto f = name("plytext");
    {
        io::Output out(f);
        io::write_ply(out, m);
        out.commit();
    }
    std::ifstream in(f, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    std::remove(f.c_str());
    return ss.str();
}
// read_ply of `text`: the error ("line: what"), or "" (then the warnings in `w`).
std::string ply_error(const std::string& text, std::vector<std::string>* w = nullptr) {
    const auto f = scanpath::testing::temp_file(text, "plyerr");
    std::string err;
    try {
        io::LineReader in(f);
        if (w)
            in.set_warning_sink([&](const std::string& m) { w->push_back(m); });
        io::read_ply(in);
    } catch (const InputError& e) {
        err = std::to_string(e.line()) + ": " + e.what();
    }
    std::remove(f.c_str());
    return err;
}
} // namespace

TEST_CASE("read_ply: every cut of our mesh stream is refused", "[io]") {
    const std::string full = ply_text(sample_mesh());
    CHECK(ply_error(full).empty());
    std::size_t cuts = 0;
    // at every line end, and inside every line of the data (a cut number)
    for (std::size_t at = 0; at + 1 < full.size(); ++at) {
        if (full.compare(at, 1, "\n") == 0 || full.rfind("end_header") < at) {
            CHECK_FALSE(ply_error(full.substr(0, at + 1)).empty());
            ++cuts;
        }
    }
    CHECK(cuts > 40);
}

TEST_CASE("read_ply: another program's file without the final newline warns", "[io]") {
    const std::string text = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                             "property float y\nproperty float z\nelement face 1\n"
                             "property list uchar int vertex_indices\nend_header\n"
                             "0 0 0\n1 0 0\n0 1 0\n3 0 1 2";
    std::vector<std::string> w;
    CHECK(ply_error(text, &w).empty());
    REQUIRE(w.size() == 1);
    CHECK(w[0].find(":13: the last row has no end of line") != std::string::npos);
}

TEST_CASE("read_ply: degenerate faces, bad edge kinds, lying counts", "[io]") {
    std::string t = ply_text(sample_mesh());
    auto with = [&](const std::string& from, const std::string& to) {
        std::string s = t;
        s.replace(s.find(from), from.size(), to);
        return ply_error(s);
    };
    CHECK(with("3 0 1 2\n", "3 0 1 1\n").find("repeated vertex index") != std::string::npos);
    CHECK(with("2 3 2\n", "2 3 7\n").find("edge kind must be") != std::string::npos);
    CHECK(with("2 3 2\n", "2 3 1e300\n").find("edge kind must be") != std::string::npos);
    // 10^12 vertices announced: the face and edge rows do not parse as vertices, the input ends
    CHECK_FALSE(with("element vertex 4", "element vertex 1000000000000").empty());
    CHECK(with("element edge 2", "element edge 1000000000000").find("truncated PLY") !=
          std::string::npos);
    CHECK(with("element vertex 4", "element vertex -4").find("malformed element") !=
          std::string::npos);
}
