// segment_eval.hpp: how well a two-part labelling and its cut path match a known truth (the
// figures of docs/mesh-segment.md, "Measured").
//
// Input:   mesh       the labelled mesh (triangles)
//          part       per face: 1 upper, 2 lower (mesh-segment's labels)
//          truth      per face: the true labels (1, 2; 0 = no truth, left out)
//          path       the cut path (polyline, input units; may be empty)
//          interface  the true interface (polyline; a closed one repeats its first point)
//          near       "near the interface": a face whose centroid lies within this distance
//                     of the interface polyline (input units, > 0; 1 mm in the issue)
//          mean_edge  the mesh's mean edge length (the unit of the path deviation)
// Output:  area fractions labelled right (all faces; the faces near the interface), the path's
//          mean distance to the interface (the path resampled every mean_edge / 10; in input
//          units and in mean edge lengths), counts.
// Cost:    O((F + path samples) log I), I the interface's segments (a bounding-volume tree).
// Determinism: sums in face order and path order.
#pragma once

#include "scanpath/core/mesh_data.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace scanpath::mesh {

struct SegmentEvaluation {
    double area = 0, area_right = 0;           // total face area, and labelled right
    double near_area = 0, near_area_right = 0; // faces near the interface
    std::uint64_t faces = 0, faces_right = 0, near_faces = 0;
    double path_deviation = 0;       // mean distance of the path to the interface (input units)
    double path_deviation_edges = 0; // the same in mean edge lengths
    double right_fraction() const { return area > 0 ? area_right / area : 0; }
    double near_right_fraction() const { return near_area > 0 ? near_area_right / near_area : 0; }
};

SegmentEvaluation evaluate_segmentation(const MeshData& mesh, const std::vector<std::uint8_t>& part,
                                        const std::vector<std::uint8_t>& truth,
                                        const std::vector<std::array<double, 3>>& path,
                                        const std::vector<std::array<double, 3>>& interface,
                                        double near, double mean_edge);

// The baseline: the best plane cut across `up` (faces with centroid height above h upper),
// h chosen to label the most area right; its figures as above (no path: deviation 0).
// Cost: O(F log F) (faces sorted by height).
struct PlaneCut {
    double height = 0; // the best h along the unit up vector
    SegmentEvaluation ev;
};
PlaneCut best_plane_cut(const MeshData& mesh, const std::vector<std::uint8_t>& truth,
                        const std::array<double, 3>& up,
                        const std::vector<std::array<double, 3>>& interface, double near,
                        double mean_edge);

} // namespace scanpath::mesh
