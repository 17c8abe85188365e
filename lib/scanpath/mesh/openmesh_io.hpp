// openmesh_io.hpp: meshes in other software's formats (OFF, OBJ, STL, binary PLY) via OpenMesh,
// and our own PLY mesh stream, behind one reader and one writer.
//
// read_mesh_any
//   Input:   path  a file name; "-" reads our ASCII PLY mesh stream from stdin.
//                  An ASCII PLY file is read by io::read_ply (keeps our vertex flags and the
//                  edge element); anything else goes through OpenMesh's readers (format by
//                  extension: .off .obj .stl .ply(binary) .om).
//   Output:  MeshData with the file's vertices in file order and its faces as read: the raw
//            index lists (no vertex duplication, non-manifold faces kept, so mesh-info can
//            count them); polygons with k > 3 corners are fan-triangulated (v0, v_i, v_i+1);
//            faces with fewer than 3 corners are dropped. No edge tags (all "other").
//            STL has no shared vertices: OpenMesh's STL reader merges identical points.
//   Errors:  InputError(path, 0, ...) when the file cannot be read or the format is unknown.
//   Memory:  whole mesh, twice while converting (OpenMesh's copy, then ours).
//
// write_mesh_as
//   Input:   mesh; path (a file name, "-" = stdout only for "ply"); format ply|off|obj|stl.
//            ply = our ASCII mesh stream (io::write_ply, flags and edges kept); off/obj via
//            OpenMesh ASCII with 17 significant digits; stl = binary STL (float32, by the
//            format). Edge tags and vertex flags are lost in off/obj/stl.
//   Output:  the file appears complete or not at all (temporary in the same folder + rename).
//   Pre:     faces have three distinct vertex indices in range (checked: InputError otherwise).
//            Faces OpenMesh cannot add as manifold (a third face on an edge, opposite
//            orientation) are written with duplicated vertices, as OpenMesh's importer does.
//   Errors:  UsageError for an unknown format; OutputError when writing fails.
#pragma once

#include "scanpath/core/mesh_data.hpp"

#include <string>

namespace scanpath::mesh {

MeshData read_mesh_any(const std::string& path);

void write_mesh_as(const MeshData& mesh, const std::string& path, const std::string& format);

// Format from a file name's extension (ply, off, obj, stl), "" when unknown.
std::string mesh_format_from_name(const std::string& path);

} // namespace scanpath::mesh
