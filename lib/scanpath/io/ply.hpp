// ply.hpp: the mesh stream — ASCII PLY that MeshLab, CloudCompare and OpenMesh read.
//
//   ply / format ascii 1.0 / comment scanpath-mesh v1 / comment stats: ... / comment history: ...
//   element vertex N: double x y z, uchar inf, char feature, double value, uchar steiner
//   element face M: list uchar int vertex_indices
//   element edge K: int vertex1, int vertex2, uchar kind (1 path, 2 ∞, 3 feature, 4 boundary)
//
// read_ply also reads other software's ASCII PLY (float or double x y z, any other vertex
// properties ignored, polygon faces fan-triangulated are rejected: triangles only).
#pragma once

#include "scanpath/core/mesh_data.hpp"
#include "scanpath/io/line_reader.hpp"
#include "scanpath/io/output.hpp"

namespace scanpath::io {

void write_ply(Output& out, const MeshData& mesh);
MeshData read_ply(LineReader& in);

} // namespace scanpath::io
