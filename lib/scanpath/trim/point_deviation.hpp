// point_deviation.hpp: how far the scanned points — the ones a reduction removed included —
// lie from the finished mesh: the audit of what reduction, filtering, crease relocation and
// trimming cost (trim-boundary --points, scan2mesh --report-dir).
//
// Input:   frame_mesh  the mesh in the scanner frame (u, v, h; x, y, z for the x–y frame)
//          world_vertices  its vertices in world coordinates, index for index; null when the
//                      frame is the world (the x–y frame: one tree serves both queries)
//          frame_pts, world_pts  the points, index for index, in both coordinate systems
//                      (∞-points are skipped)
//          bound       > 0: also count the points farther than this (3D)
// Output:  for every surface point whose (u, v) lies over a triangle of the mesh: the 3D
//          distance to the nearest point of the mesh (world coordinates; exact, through an
//          AABB tree): mean, RMS, 99th percentile, max and where; and the offset along h to
//          the triangle over it (mesh::TriangleTree::vertical_offset): RMS and max |dh|.
//          Surface points over no triangle (trimmed away, in a hole, off the mesh) are
//          counted as `outside` and left out of both.
// Cost:    O(F log F) for the trees, O(n log F) typical for the queries; memory O(F + n).
// Determinism: sums in point order; the percentile is a nth_element on the distances.
#pragma once

#include "scanpath/core/mesh_data.hpp"
#include "scanpath/core/progress.hpp"
#include "scanpath/core/types.hpp"

#include <array>
#include <cstddef>
#include <vector>

namespace scanpath::trim {

struct PointDeviation {
    std::size_t points = 0;                     // given
    std::size_t inf = 0;                        // ∞-points, skipped
    std::size_t outside = 0;                    // surface points over no triangle
    std::size_t measured = 0;                   // surface points over the mesh
    double mean = 0, rms = 0, p99 = 0, max = 0; // 3D distance to the mesh
    std::array<double, 3> where{};              // the point with the largest distance (world)
    double h_rms = 0, h_max = 0;                // |offset along h| to the triangle over it
    double bound = 0;                           // as given
    std::size_t beyond = 0;                     // measured points farther than bound
};

PointDeviation point_deviation(const MeshData& frame_mesh,
                               const std::vector<PathPoint>* world_vertices,
                               const std::vector<PathPoint>& frame_pts,
                               const std::vector<PathPoint>& world_pts, double bound,
                               const ProgressFn& progress = {});

} // namespace scanpath::trim
