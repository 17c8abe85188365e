// segment_io.hpp: mesh input and output of mesh-segment.
//
// read_segment_mesh: "-" (stdin) or a file whose first header lines say "ply" / "format ascii"
//   is read by our PLY reader (io::read_ply: keeps our vertex flags and tagged edges, and keeps
//   non-manifold spots as they are). Anything else — binary PLY, OFF, OBJ, STL, OM — goes
//   through OpenMesh. OpenMesh duplicates the vertices of faces it cannot attach manifoldly;
//   those copies are merged back onto the original vertex with identical coordinates, so the
//   connectivity of the file is kept. Polygons are fan-triangulated by OpenMesh.
//   Throws InputError when the file cannot be read or holds no triangles.
// write_labelled_ply: our mesh stream (io/ply.hpp layout) with one more face property,
//   `uchar part` (1 upper, 2 lower), after vertex_indices.
// extract_part: the faces with one label and the vertices they use (input order kept), with
//   the tagged edges whose two ends stay; header carried.
#pragma once

#include "scanpath/core/mesh_data.hpp"
#include "scanpath/io/output.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace scanpath::mesh {

struct SegmentMeshRead {
    MeshData mesh;
    std::string reader;                // "scanpath-ply" or "openmesh"
    std::uint64_t merged_vertices = 0; // OpenMesh non-manifold copies merged back
};

SegmentMeshRead read_segment_mesh(const std::string& name);

void write_labelled_ply(io::Output& out, const MeshData& mesh,
                        const std::vector<std::uint8_t>& part);

MeshData extract_part(const MeshData& mesh, const std::vector<std::uint8_t>& part,
                      std::uint8_t which);

} // namespace scanpath::mesh
