// trim_boundary.hpp: the trim-boundary stage (SPEC §7, [A] §7) — remove the triangles outside
// the object and extract the boundary.
//
// Input:   a mesh stream (path-triangulate or feature-graph output) with ∞ flags and ∞-edges.
// Rule:    remove every triangle with an ∞-point or an ∞-edge; with max_edge > 0 also every
//          triangle with an edge longer than max_edge × φ (x–y length, φ from the header; the
//          heuristic [A] compares against). use_inf = false applies the length rule alone.
//          Then (beyond [A], with the ∞ rule) faces bridging an ∞ region past its single
//          ∞-edge are peeled (trim::peel_bridges), the faces at the boundary are split
//          half-way between their surface and ∞ vertices (trim::split_half_way), and notches of
//          the boundary that hold no vertex at all — no ∞ evidence — are filled
//          (trim::fill_notches).
// Output:  the kept triangles (unused vertices dropped, order kept; boundary edges tagged
//          EdgeKind::Boundary unless they are feature edges), and the boundary loops as paths
//          (closed: the first point repeated at the end, attribute closed=1).
// Memory:  whole input.
#pragma once

#include "scanpath/core/mesh_data.hpp"
#include "scanpath/core/progress.hpp"
#include "scanpath/core/types.hpp"
#include "scanpath/io/json.hpp"
#include "scanpath/io/output.hpp"

#include <string>
#include <vector>

namespace spdlog {
class logger;
}

namespace scanpath {

struct TrimOptions {
    bool use_inf = true;    // remove triangles at ∞-points / ∞-edges
    double max_edge = 0;    // > 0: remove triangles with an edge longer than max_edge × φ
    double phi = 0;         // φ override (input units); 0 = header stat phi
    bool fill = true;       // fill boundary notches free of ∞ evidence (trim::fill_notches)
    double fill_factor = 2; // ... whose new edge is at most this × the path spacing
    bool half_way = true;   // split boundary faces half-way between surface and ∞ vertices
    double half_way_factor = 2; // ... whose surface–∞ edges are at most this × the path spacing
    double half_way_slope = 3;  // ... and no steeper than this (|dz| / x-y length; 0 = any)
                                // on scans without measurable noise,
    double half_way_slope_noisy = 4; // ... this one where the header's precision > 1% of phi
    bool foot = true;                // ... at the extrapolated wall foot instead when the header's
                                     // precision is at most 1% of phi (trim::FootSplit)
    double path_spacing = 0;         // 0 = header stat path_spacing, else estimated
    double span_factor = 4; // > 0: peel faces bridging an ∞ region (trim::peel_bridges,
                            // slack = this × S); 0 = off ([A]'s rule exactly)
    bool jumps = true;      // remove faces spanning a depth jump where scanpath-split marked
                            // the outline (header outline=scan; trim::remove_jump_faces)
    bool world = true;      // write a scanner-frame mesh in world coordinates (SPEC §9)
    std::size_t min_component_faces = 10; // with the jump rule: drop components with fewer
                                          // faces (islands beside a silhouette)
    std::string points;     // not empty: measure how far these points (a path stream or an
                            // x y z file: the scan, the removed points included) lie from the
                            // result (trim::point_deviation; report "deviation")
    ProgressFn progress;    // phases "classifying faces", "half-way split", ... (stderr only)
};

struct TrimResult {
    MeshData mesh;
    std::vector<Path> boundary; // one closed path per boundary loop
};

TrimResult run_trim_boundary(const MeshData& in, const TrimOptions& opt, io::Json& report,
                             spdlog::logger* log = nullptr);
// The same, freeing `in` (left empty) once the half-way copy of it is made, so that the later
// steps reuse its memory.
TrimResult run_trim_boundary(MeshData&& in, const TrimOptions& opt, io::Json& report,
                             spdlog::logger* log = nullptr);

enum class MeshFormat { Ply, Off, Obj, Stl };
MeshFormat parse_mesh_format(const std::string& name); // ply|off|obj|stl, else UsageError

// Write `m` in the given format: PLY is the mesh stream (all flags and tagged edges); OFF, OBJ
// and ASCII STL carry the geometry only (OBJ with our header as comments).
void write_mesh_format(io::Output& out, const MeshData& m, MeshFormat f);

} // namespace scanpath
