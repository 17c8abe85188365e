// ply_read: our PLY reader (io::read_ply, the mesh stream's reader) next to OpenMesh's on the
// same file, for the benchmark (scripts/bench.d/ply.sh).
//
//   ply_read MESH.ply ours|openmesh
//
// ours: io::read_ply (vertices with their flags, faces, the tagged edge element, our header).
// openmesh: OpenMesh::IO::read_mesh into a triangle mesh with double coordinates (geometry
// only: OpenMesh's PLY reader has no edge element and drops our header). Prints one line:
// vertices, faces, edges, seconds. Peak memory comes from /usr/bin/time.
#include "scanpath/io/line_reader.hpp"
#include "scanpath/io/ply.hpp"

// OpenMesh's property vectors trip GCC 12's -Wmaybe-uninitialized in its own headers
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#pragma GCC diagnostic pop

#include <chrono>
#include <cstdio>
#include <cstring>
#include <exception>

namespace {

struct DoubleTraits : public OpenMesh::DefaultTraits {
    using Point = OpenMesh::Vec3d;
};
using Mesh = OpenMesh::TriMesh_ArrayKernelT<DoubleTraits>;

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 3 || (std::strcmp(argv[2], "ours") != 0 && std::strcmp(argv[2], "openmesh") != 0)) {
        std::fprintf(stderr, "usage: ply_read MESH.ply ours|openmesh\n");
        return 2;
    }
    const auto t0 = std::chrono::steady_clock::now();
    try {
        if (std::strcmp(argv[2], "ours") == 0) {
            scanpath::io::LineReader in(argv[1]);
            const auto m = scanpath::io::read_ply(in);
            std::printf("ours: %zu vertices, %zu faces, %zu edges, %.3f s\n", m.vertices.size(),
                        m.faces.size(), m.edges.size(), seconds_since(t0));
        } else {
            Mesh m;
            if (!OpenMesh::IO::read_mesh(m, argv[1])) {
                std::printf("openmesh: cannot read %s (%.3f s)\n", argv[1], seconds_since(t0));
                return 1;
            }
            std::printf("openmesh: %zu vertices, %zu faces, 0 edges, %.3f s\n", m.n_vertices(),
                        m.n_faces(), seconds_since(t0));
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "ply_read: %s\n", e.what());
        return 1;
    }
    return 0;
}
