// segment_labels.hpp: per-face part labels from a cut path and a graph cut (SPEC §8.3).
//
// 1. The cut path blocks the mesh: a triangle whose interior a path segment crosses is "cut";
//    an edge the path runs along is "blocked". Dual arcs (triangle to triangle across a mesh
//    edge) touching a cut triangle or crossing a blocked edge get capacity 0 [L §2.4]; the
//    others get the edge length (capacity = length), or length × mean c(K) of its two vertices
//    (capacity = cost; c as in segment_path.hpp).
// 2. Seeds by height h = centroid·u: top seeds h ≥ h_max − top_fraction·(h_max − h_min) (or
//    h ≥ top_above), bottom seeds h ≤ h_min + bottom_fraction·range (or h ≤ bottom_below).
//    With seeds = PathLevels (the default) the levels are pulled in to the cut path's height
//    range: top_level = min(that, max path height + path_margin mean edges), bottom_level =
//    max(that, min path height − margin) (given heights stay). The path runs along the
//    interface, so what lies clearly above it is upper: the minimum cut then runs in the band
//    the path spans, through the contacts the path does not cover, instead of around a small
//    seed region at the far ends (root tips).
// 3. The faces split into components joined by arcs of capacity > 0. A component with only top
//    seeds is upper, only bottom seeds lower; with neither, upper when its mean height is above
//    the middle of the two seed levels. A component holding both is cut by max-flow/min-cut
//    (Boost.Graph boykov_kolmogorov_max_flow on the component's dual graph, capacities rounded
//    to integers in units of 1e-4 × the mean edge length): faces left in the source's residual
//    tree are upper, the others lower.
// 4. A cut triangle goes to the side of its path segment holding the larger part of its area;
//    which side is which part comes from its uncut neighbours across edges the segment does not
//    touch, else (no such neighbour) from the majority of all cut triangles. Degenerate faces
//    take the label of a face sharing a vertex.
// Output: label per face: kUpper (1) or kLower (2).
// Memory: ~30 bytes per dual arc plus ~30 per face of the largest component that needs a cut.
#pragma once

#include "scanpath/core/mesh_data.hpp"
#include "scanpath/mesh/segment_path.hpp"
#include "scanpath/mesh/segment_topology.hpp"

#include <cstdint>
#include <optional>
#include <vector>

namespace scanpath::mesh {

inline constexpr std::uint8_t kUpper = 1, kLower = 2;

enum class CutCapacity { Length, Cost };

// Height: seed levels from the height range only (SPEC §8.3). PathLevels: pulled in to the
// cut path's height range (see step 2).
enum class SeedMode { Height, PathLevels };

struct LabelOptions {
    Vec3d up{0, 0, 1};         // any length > 0
    double top_fraction = 0.1; // of the height range, (0, 1)
    double bottom_fraction = 0.1;
    std::optional<double> top_above; // absolute height along the unit up vector
    std::optional<double> bottom_below;
    CutCapacity capacity = CutCapacity::Cost;
    SeedMode seeds = SeedMode::PathLevels;
    double path_margin = 2; // PathLevels: the path's height range widened by this, in mean
                            // edge lengths
};

struct LabelStats {
    double h_min = 0, h_max = 0, top_level = 0, bottom_level = 0;
    std::uint64_t top_seeds = 0, bottom_seeds = 0;
    std::uint64_t cut_faces = 0, blocked_edges = 0;
    std::uint64_t cut_faces_by_majority = 0; // no uncut neighbour: global side rule
    std::uint64_t components = 0, upper_only = 0, lower_only = 0, unseeded = 0, graph_cut = 0;
    std::uint64_t graph_cut_faces = 0; // faces in components that needed the max-flow
    double flow = 0;                   // total min-cut capacity, in capacity units
    std::uint64_t upper_faces = 0, lower_faces = 0;
};

// `graph` and `path` may describe an empty path (then only the graph cut decides).
std::vector<std::uint8_t> label_faces(const MeshData& mesh, const SegmentTopology& topo,
                                      const PartitionGraph& graph, const CutPath& path,
                                      const LabelOptions& opt, LabelStats& stats);

} // namespace scanpath::mesh
