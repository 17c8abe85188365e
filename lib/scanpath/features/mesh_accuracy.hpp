// mesh_accuracy.hpp: how well a reconstructed mesh keeps the creases, the boundary and the
// heights of a known surface (the acceptance figures of issue 6; tools/eval-mesh).
//
// The truth is given as plain data (curves, a height function, a footprint test), so these
// functions need no generator; eval-mesh feeds them from the synthetic scan's ground truth.
// Units: those of the mesh and the truth (they must agree). Deterministic.
#pragma once

#include "scanpath/core/mesh_data.hpp"

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace scanpath::features {

struct TruthCurve {
    int kind = 0;        // +1 upper, −1 lower, 0 boundary
    bool closed = false; // the last point joins the first
    std::vector<std::array<double, 3>> pts;
    std::string label; // informational
};

struct CreaseCoverageOptions {
    double radius = 0;            // a crease point is covered by mesh edges within this 3D
                                  // distance (issue 6: half a path spacing); > 0
    double max_angle_deg = 20;    // ... that run along the crease (angle of directions)
    double min_dihedral_deg = 20; // ... and are sharp (angle between the face normals)
    double step = 0;              // sampling step along the curves; 0 = radius / 4
};

struct CreaseCoverage {
    double length = 0;   // total crease length sampled
    double covered = 0;  // length within reach of a sharp, aligned mesh edge
    double fraction = 0; // covered / length (0 when there is no crease)
    std::size_t sharp_edges = 0;
    std::vector<double> curve_length, curve_covered; // per input curve
    // Why the rest is not covered (length; they add up to length - covered): an interior edge
    // within reach runs along the crease but is not sharp; a sharp edge is within reach but
    // none along the crease; no edge within reach is either.
    double along_not_sharp = 0, sharp_not_along = 0, neither = 0;
};

// Fraction of the true crease length that lies within `radius` of a mesh edge that runs along
// the crease (direction within max_angle_deg, 3D) and is sharp (dihedral > min_dihedral_deg).
// Only interior edges (two faces) have a dihedral angle. Cost: O(E + samples · local edges).
CreaseCoverage crease_coverage(const MeshData& m, const std::vector<TruthCurve>& creases,
                               const CreaseCoverageOptions& opt);

struct BoundaryError {
    std::size_t loops = 0;
    double boundary_length = 0;
    double mean_distance = 0; // mean x–y distance from the mesh boundary to the true outline
    double max_distance = 0;
    double area = 0;           // projected mesh area
    double outside_area = 0;   // projected mesh area off the footprint
    double outside_beyond = 0; // ... farther than `tolerance` from the outline
    double outside_max = 0;    // largest distance of mesh area off the footprint
};

// Boundary figures: the mesh boundary (boundary_loops) sampled every `step` against the
// outline polylines (x–y), and the mesh area off the footprint, from 10 sample points per face
// (centroid and a barycentric grid), each standing for a tenth of the face's area.
BoundaryError boundary_error(const MeshData& m, const std::vector<TruthCurve>& outline,
                             const std::function<bool(double, double)>& on_object, double tolerance,
                             double step);

struct VerticalError {
    std::size_t faces = 0;
    double rms = 0;      // RMS over faces of z(centroid) − height(centroid)
    double rms_area = 0; // the same, area weighted (projected area)
    double max_abs = 0;
};

// Vertical error of the face centroids; with `only` set, faces whose centroid fails it are
// skipped (e.g. off the footprint).
VerticalError vertical_error(const MeshData& m, const std::function<double(double, double)>& height,
                             const std::function<bool(double, double)>& only = {});

} // namespace scanpath::features
