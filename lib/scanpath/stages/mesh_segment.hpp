// mesh_segment.hpp: mesh-segment — cut a mesh in two along a low-curvature path through a few
// picked points (SPEC §8, Le et al. [L]).
//
// segment_mesh runs the whole method on a mesh in memory:
//   1. directional curvature K per vertex (geom/directional_curvature.hpp, SPEC §8.1), and the
//      curvature weight β from its distribution unless given;
//   2. control points snapped to the nearest vertex that has a triangle; the cut path by A*
//      between consecutive control points on the even edge partition graph
//      (mesh/segment_path.hpp, SPEC §8.2);
//   3. part labels by blocking along the path and max-flow/min-cut for what the path leaves
//      connected (mesh/segment_labels.hpp, SPEC §8.3).
// Input:   mesh   triangles (any topology: holes, several components, non-manifold spots)
//          control control points in order (≥ 2; ≥ 3 with closed); input units
// Output:  per-face labels (1 upper, 2 lower), the cut path, figures for --report
// Errors:  UsageError for bad option values; std::runtime_error (NoPathError) when
//          consecutive control points lie on different components or the mesh is flat across u
// Memory:  whole mesh; ~60 B/face topology, 13 B per partition node, ~30 B per dual arc of the
//          largest component the graph cut needs
#pragma once

#include "scanpath/core/mesh_data.hpp"
#include "scanpath/io/json.hpp"
#include "scanpath/mesh/segment_labels.hpp"
#include "scanpath/mesh/segment_path.hpp"

#include <spdlog/spdlog.h>

#include <cstdint>
#include <vector>

namespace scanpath {

struct MeshSegmentOptions {
    mesh::Vec3d up{0, 0, 1};    // --up; any length > 0
    bool closed = false;        // --closed: the path returns to the first point
    bool edge_partition = true; // --no-edge-partition turns it off (vertex graph)
    double min_interval = 0;    // --min-interval d_min (input units); 0 = mean edge / 3
    // --curvature-weight β of c(K) = exp(β K), per radian; < 0 ("auto", the default): derived
    // from the mesh, β = weight_scale / K_ref, K_ref the weight_quantile (by vertex area) of
    // |K| over the mesh — K of a smooth surface grows with the edge length, so βK, the path
    // and the labels stay the same when the surface is remeshed finer or coarser or scaled.
    double curvature_weight = -1;
    double weight_scale = 2;      // see curvature_weight
    double weight_quantile = 0.9; // see curvature_weight
    double fallback_weight = 4;   // auto on a mesh with K_ref = 0 (no curvature seen along up)
    mesh::LabelOptions labels;    // seeds and capacities (labels.up is set from up)
};

struct MeshSegmentResult {
    std::vector<std::uint8_t> part;       // per face: 1 upper, 2 lower
    std::vector<mesh::Vec3d> path_points; // the cut path, in order
    std::vector<double> curvature;        // K per vertex
    mesh::CutPath path;
    std::vector<std::uint32_t> control_vertices;
    std::vector<double> snap_distance;
    double mean_edge_length = 0, min_interval = 0;
    double curvature_weight = 0;    // β used
    double curvature_reference = 0; // K_ref (auto weight; 0 when given)
    mesh::LabelStats labels;
    io::Json report; // the "segment" section of --report
};

MeshSegmentResult segment_mesh(const MeshData& mesh, const std::vector<mesh::Vec3d>& control,
                               const MeshSegmentOptions& opt, spdlog::logger* log = nullptr);

} // namespace scanpath
