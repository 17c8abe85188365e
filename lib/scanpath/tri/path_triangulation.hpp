// path_triangulation.hpp: the path-adaptive triangulation of a path set (SPEC §5) — the
// library entry point of path-triangulate, also used by feature-graph and tds-reduce (2dtds,
// dtpss).
//
// Input:   paths in input units (add them one by one with PathTriangulator::add_path, or
//          call triangulate_paths on a whole std::vector<Path>)
// Output:  TriangulationResult — vertices (PathPoint, original coordinates and flags), faces
//          (counter-clockwise from +z, canonical: smallest index first, sorted), tagged path
//          and ∞ edges (a < b, sorted), counters.
// Method:
//   * ∞-paths (runs of inf points inside a path) keep only their first and last point.
//   * Coordinates are translated to a local frame at the first point (full precision for
//     UTM-like offsets); outputs keep the original coordinates.
//   * Delaunay triangulation by incremental insertion with exact predicates, points in
//     biased randomized insertion order (BRIO rounds) and, within a round, in scan order —
//     the scan order gives the walk its locality, the rounds keep the expected work O(n log n).
//   * Every path edge is forced by flips (SPEC §5.3: flipable first, forceable otherwise,
//     unforceable never); a path edge that crosses an already forced one gets a Steiner point
//     there, with z interpolated on both edges and combined with reciprocal-length weights
//     (or the earlier path's z, SteinerZ::FirstPath). Crossings are found by these walks
//     through the triangulation: O(n + k) expected for k crossings.
//   * Lawson flips of non-path edges restore the constrained Delaunay property: the default
//     result is the unique CDT of the paths (for points in general position).
//   * Points with identical projections are merged into the first in input order: its flags,
//     the mean z of the group, the strongest feature (largest value) of the group, inf only
//     if every merged point is an ∞-point. Path edges then connect the merged vertex.
// Determinism: the output depends only on the input and the options (the BRIO rounds come
//          from std::mt19937_64 with a fixed seed).
// Memory:  about 130 bytes per input point while triangulating, plus the result.
#pragma once

#include "scanpath/core/mesh_data.hpp"
#include "scanpath/core/types.hpp"
#include "scanpath/tri/triangulation.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace scanpath::tri {

enum class SteinerZ { Weighted, FirstPath };

struct PathTriangulationOptions {
    SteinerZ steiner_z = SteinerZ::Weighted;
    bool check = false; // run check_triangulation after each phase (slow; for debugging)
    // Insertion order inside a BRIO round: Hilbert order over this many cells per side of
    // the bounding box (≤ 65536), input order inside a cell. 1 = pure scan order.
    double hilbert_cells = 65536;
    // Leave measured ∞-points (∞, not Steiner) out of the triangulation, joining their path
    // neighbours: on a scan whose outline scanpath-split marked without a plate they are the
    // isolated returns between depth jumps (mixed pixels, returns off the surface), not [A]'s
    // plate points; the outside is marked by the virtual (Steiner) ∞-points.
    bool skip_measured_inf = false;
};

struct TriangulationResult {
    std::vector<PathPoint> vertices; // input order of first appearance, then Steiner
    std::vector<std::array<std::uint32_t, 3>> faces; // canonical
    std::vector<MeshEdge> edges;                     // kind Path or Inf; a < b; sorted
    std::vector<std::uint32_t> input_vertex;         // per kept input point: its output vertex
    std::uint64_t input_points = 0;                  // points given
    std::uint64_t dropped_inf = 0;                   // inner points of ∞-runs dropped
    std::uint64_t merged = 0;                        // points merged into an equal projection
    std::uint64_t steiner = 0;                       // Steiner vertices
    std::uint64_t path_edges = 0; // path and ∞ edges given (after the ∞ rule, non-zero length)
    TriCounters counters;
    double seconds_insert = 0; // wall time of the Delaunay insertion (report only)
    double seconds_force = 0;  // wall time of forcing the path edges (report only)
    bool degenerate = false;   // all points collinear: no faces
};

// Incremental builder: add paths, then finish() once.
class PathTriangulator {
public:
    explicit PathTriangulator(PathTriangulationOptions opt = {}) : opt_(opt) {}
    void reserve(std::size_t points);
    void add_path(const Path& path);
    void add_path(const std::vector<PathPoint>& points);
    // Triangulate. `keep` (optional) receives the triangulation itself (in local coordinates,
    // vertex ids = kept input points then Steiner points; see TriangulationWork) for the
    // data-dependent criteria; pass nullptr to free it.
    TriangulationResult finish(struct TriangulationWork* keep = nullptr);

private:
    PathTriangulationOptions opt_;
    std::vector<PathPoint> pts_;       // kept points, path after path
    std::vector<std::uint32_t> start_; // first point of each path in pts_
    std::uint64_t given_ = 0, dropped_ = 0;

    // finish's steps: the Delaunay insertion (BRIO rounds, Hilbert order), and the faces and
    // edges of the result from the numbered triangulation
    void insert_points(struct TriangulationWork& W);
    void extract_result(struct TriangulationWork& W, std::uint32_t n, bool keep,
                        TriangulationResult& res) const;
};

// The triangulation with the per-vertex data the criteria need (local frame).
struct TriangulationWork {
    Triangulation t;
    std::vector<double> z;             // per triangulation vertex (merged mean for groups)
    std::vector<std::uint32_t> out_id; // triangulation vertex → result vertex (kNone if unused)
    double x0 = 0, y0 = 0;             // local frame origin
};

// Convenience: the whole path set at once.
TriangulationResult triangulate_paths(const std::vector<Path>& paths,
                                      const PathTriangulationOptions& opt = {});

// Canonical faces and edges of a triangulation under a vertex renumbering (for the criteria,
// which change the triangulation after finish()).
void extract_edges(const Triangulation& t, const std::vector<std::uint32_t>& out_id,
                   std::uint32_t nv, std::vector<MeshEdge>& edges);
void extract_faces(const Triangulation& t, const std::vector<std::uint32_t>& out_id,
                   std::uint32_t nv, std::vector<std::array<std::uint32_t, 3>>& faces);
void extract_mesh(const Triangulation& t, const std::vector<std::uint32_t>& out_id,
                  std::vector<std::array<std::uint32_t, 3>>& faces, std::vector<MeshEdge>& edges);

} // namespace scanpath::tri
