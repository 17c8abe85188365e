// mesh-segment I/O: our PLY with the part property, other formats through OpenMesh, and the
// two-part mesh writer used by scripts/bench.d/segment.sh.
#include "scanpath/core/errors.hpp"
#include "scanpath/io/line_reader.hpp"
#include "scanpath/io/output.hpp"
#include "scanpath/io/ply.hpp"
#include "scanpath/mesh/segment_io.hpp"
#include "scanpath/mesh/segment_labels.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "support/two_part_mesh.hpp"

using namespace scanpath;

namespace {

std::string temp_name(const std::string& suffix) {
    return "/tmp/scanpath_segment_io_" + std::to_string(::getpid()) + suffix;
}

void write_text(const std::string& name, const std::string& text) {
    std::ofstream f(name, std::ios::binary);
    f << text;
}

std::string read_text(const std::string& name) {
    std::ifstream f(name, std::ios::binary);
    std::stringstream ss;
    ss << f.rdbuf();
    return ss.str();
}

} // namespace

TEST_CASE("write_labelled_ply: our reader reads it back with a part per face", "[mesh][segment]") {
    testing::TwoPartSpec s;
    s.n_theta = 12;
    s.n_z = 4;
    const auto tp = testing::make_two_part_mesh(s);
    const std::string name = temp_name(".ply");
    {
        io::Output out(name);
        mesh::write_labelled_ply(out, tp.mesh, tp.truth);
        out.commit();
    }
    const std::string text = read_text(name);
    CHECK(text.find("property list uchar int vertex_indices\nproperty uchar part\n") !=
          std::string::npos);
    io::LineReader in(name);
    const MeshData back = io::read_ply(in);
    CHECK(back.faces == tp.mesh.faces);
    REQUIRE(back.vertices.size() == tp.mesh.vertices.size());
    CHECK(back.vertices[5].x == tp.mesh.vertices[5].x);
    // The part value is the face row's last field.
    const auto pos = text.find("end_header\n");
    std::istringstream rows(text.substr(pos + 11));
    std::string line;
    for (std::size_t i = 0; i < tp.mesh.vertices.size(); ++i)
        std::getline(rows, line);
    std::getline(rows, line);
    CHECK(line.back() - '0' == tp.truth[0]);
    std::remove(name.c_str());
}

TEST_CASE("extract_part: faces of one label with their vertices", "[mesh][segment]") {
    MeshData m;
    for (int i = 0; i < 5; ++i) {
        PathPoint p;
        p.x = i;
        p.y = i * i;
        m.vertices.push_back(p);
    }
    m.faces = {{0, 1, 2}, {2, 3, 4}};
    m.edges = {{0, 1, EdgeKind::Path}, {3, 4, EdgeKind::Feature}};
    const auto up = mesh::extract_part(m, {1, 2}, mesh::kUpper);
    const auto lo = mesh::extract_part(m, {1, 2}, mesh::kLower);
    CHECK(up.vertices.size() == 3);
    CHECK(up.faces == std::vector<std::array<std::uint32_t, 3>>{{0, 1, 2}});
    CHECK(up.edges.size() == 1);
    CHECK(lo.faces == std::vector<std::array<std::uint32_t, 3>>{{0, 1, 2}});
    CHECK(lo.vertices[0].x == 2);
    REQUIRE(lo.edges.size() == 1);
    CHECK(lo.edges[0].kind == EdgeKind::Feature);
}

TEST_CASE("read_segment_mesh: OFF and OBJ and STL through OpenMesh", "[mesh][segment]") {
    SECTION("OFF with a non-manifold edge keeps its connectivity") {
        const std::string name = temp_name(".off");
        // Three triangles on edge 0-1 (OpenMesh cannot hold that; we merge its copies back).
        write_text(name, "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n"
                         "3 0 1 2\n3 1 0 3\n3 0 1 4\n");
        const auto r = mesh::read_segment_mesh(name);
        CHECK(r.reader == "openmesh");
        CHECK(r.mesh.vertices.size() == 5);
        REQUIRE(r.mesh.faces.size() == 3);
        CHECK(r.merged_vertices >= 1);
        std::remove(name.c_str());
    }
    SECTION("OBJ quads are triangulated") {
        const std::string name = temp_name(".obj");
        write_text(name, "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
        const auto r = mesh::read_segment_mesh(name);
        CHECK(r.mesh.vertices.size() == 4);
        CHECK(r.mesh.faces.size() == 2);
        std::remove(name.c_str());
    }
    SECTION("ASCII STL merges repeated corners") {
        const std::string name = temp_name(".stl");
        write_text(name,
                   "solid t\n"
                   "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
                   "endloop\nendfacet\n"
                   "facet normal 0 0 1\nouter loop\nvertex 1 0 0\nvertex 1 1 0\nvertex 0 1 0\n"
                   "endloop\nendfacet\nendsolid t\n");
        const auto r = mesh::read_segment_mesh(name);
        CHECK(r.mesh.vertices.size() == 4);
        CHECK(r.mesh.faces.size() == 2);
        std::remove(name.c_str());
    }
    SECTION("errors") {
        CHECK_THROWS_AS(mesh::read_segment_mesh("/nonexistent/x.off"), InputError);
        const std::string name = temp_name(".off");
        write_text(name, "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n");
        CHECK_THROWS_WITH(mesh::read_segment_mesh(name), Catch::Contains("no triangles"));
        std::remove(name.c_str());
    }
}

// With SCANPATH_TWO_PART_OUT=FILE (and optionally SCANPATH_TWO_PART_FACES=N, default 1e6,
// SCANPATH_TWO_PART_CLOSED=1 for the partly closed crevice) this writes a two-part mesh to FILE,
// five control points on its interface to FILE.points and the true labels to FILE.truth —
// the generator for scripts/bench.d/segment.sh. Without it, it checks a small one round-trips.
TEST_CASE("two_part_mesh: writer", "[mesh][segment][two-part-writer]") {
    const char* out = std::getenv("SCANPATH_TWO_PART_OUT");
    const char* nf = std::getenv("SCANPATH_TWO_PART_FACES");
    const char* cl = std::getenv("SCANPATH_TWO_PART_CLOSED");
    const std::string name = out ? out : temp_name(".two_part.ply");
    const std::size_t faces = out ? (nf ? std::stoull(nf) : 1000000u) : 2000u;
    auto spec = testing::spec_for_faces(faces);
    if (cl && std::string(cl) == "1") {
        spec.closed_from = 290 * 3.14159265358979323846 / 180;
        spec.closed_to = 340 * 3.14159265358979323846 / 180;
    }
    const auto tp = testing::make_two_part_mesh(spec);
    {
        io::Output o(name);
        io::write_ply(o, tp.mesh);
        o.commit();
        std::string pts, truth;
        for (double d : {345.0, 60.0, 140.0, 210.0, 285.0}) {
            const auto p = testing::interface_point(spec, d * 3.14159265358979323846 / 180);
            pts += std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]) +
                   "\n";
        }
        for (auto l : tp.truth)
            truth += l == 1 ? "1\n" : "2\n";
        io::write_file_atomic(name + ".points", pts);
        io::write_file_atomic(name + ".truth", truth);
    }
    CHECK(tp.mesh.faces.size() >= faces);
    CHECK(tp.mesh.faces.size() < faces * 11 / 10 + 100);
    if (!out) {
        io::LineReader in(name);
        CHECK(io::read_ply(in).faces == tp.mesh.faces);
        for (const auto& suffix : {"", ".points", ".truth"})
            std::remove((name + suffix).c_str());
    }
}
