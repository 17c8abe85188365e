// path_triangulate.hpp: the path-triangulate stage — path stream in, mesh stream out (SPEC §5).
//
// Input:   a path stream (raw, reduced, filtered, with or without columns inf, feature, value,
//          steiner); columns beyond those are ignored.
// Output:  a mesh stream (ASCII PLY, io/ply.hpp): vertices with their flags (inf, feature,
//          value, steiner), canonical faces (smallest index first, sorted), an edge element
//          with the path (kind 1) and ∞ (kind 2) edges; header stats of the input carried over
//          plus triangles=, steiner=, flips= (forcing + Delaunay restoration flips), and
//          criterion= / criterion_flips= when a data-dependent criterion was used.
// Method:  tri/path_triangulation.hpp (CDT of the paths) then tri/criteria.hpp.
// Report:  counts, energies (TAC, ABN), counters, phase times (seconds).
// Memory:  whole input (about 130 bytes per point, plus the output mesh).
#pragma once

#include "scanpath/core/mesh_data.hpp"
#include "scanpath/core/progress.hpp"
#include "scanpath/io/json.hpp"
#include "scanpath/io/output.hpp"
#include "scanpath/io/path_stream.hpp"
#include "scanpath/tri/criteria.hpp"
#include "scanpath/tri/path_triangulation.hpp"

#include <string>

namespace spdlog {
class logger;
}

namespace scanpath {

struct PathTriangulateOptions {
    tri::PathTriangulationOptions tri;
    tri::Criterion criterion = tri::Criterion::Delaunay;
    bool optimize_ea = false; // --optimize ea (starts from the TAC-greedy triangulation)
    tri::EaOptions ea;
    bool energies = false; // compute TAC and ABN for the report even for --criterion delaunay
    ProgressFn progress;   // phases "triangulating", "criterion flips" (stderr display only)
};

// Triangulate a whole path set read from `in` and write the mesh stream to `out`.
// history: this tool's history line (appended to the header's). Returns the report.
io::Json run_path_triangulate(io::PathReader& in, io::Output& out,
                              const PathTriangulateOptions& opt, const std::string& history,
                              spdlog::logger* log);

// The same in two steps: read and triangulate (report filled as above, without the write
// time), then write with the write time added to the report.
MeshData read_and_triangulate(io::PathReader& in, const PathTriangulateOptions& opt,
                              const std::string& history, spdlog::logger* log, io::Json& report);
void write_mesh_timed(io::Output& out, const MeshData& m, io::Json& report);

// The same on paths in memory: returns the mesh (header = `header` with kind mesh and the
// stats above). report may be null.
MeshData path_triangulate_mesh(const std::vector<Path>& paths, StreamHeader header,
                               const PathTriangulateOptions& opt, io::Json* report = nullptr);

} // namespace scanpath
