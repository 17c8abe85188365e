// mesh_compare.hpp: distances between two meshes, or a mesh and a point set — the figures a
// regression test compares against a tolerance.
//
// Input:   A, B as MeshData (a point set is a MeshData without faces).
// Samples: of a mesh, the vertices used by its faces plus, with face_samples = K > 0, K
//          points inside every face (centroid for K = 1, else a fixed low-discrepancy
//          pattern); of a point set, all its points.
// Output:  A→B: distance from every sample of A to the nearest point of B's surface (exact
//          point–triangle distance through an AABB tree; to the nearest point of B when B
//          has no faces): count, mean, RMS, max (= one-sided Hausdorff h(A,B)) and where.
//          B→A likewise when A is a mesh or both are point sets. Symmetric Hausdorff =
//          max(h(A,B), h(B,A)).
//          Vertical error (B a mesh seen as a height field): for every sample of A whose
//          (x, y) lies in the projection of a face of B, dz = z_A − z_B(x, y) (the face with
//          the smallest |dz| when several cover the point): count, mean, RMS, max |dz|, and
//          the samples outside B's projection.
// Cost:    O((S_A + S_B) log F) typical after O(F log² F) tree builds; ~1 s per million
//          samples on one core.
// Determinism: sums in sample order; ties to the lowest face index.
#pragma once

#include "scanpath/core/mesh_data.hpp"
#include "scanpath/core/progress.hpp"
#include "scanpath/io/json.hpp"
#include "scanpath/mesh/aabb_tree.hpp"
#include "scanpath/mesh/vec3.hpp"

#include <string>
#include <vector>

namespace scanpath {

struct MeshCompareOptions {
    int face_samples = 0; // extra samples per face of a mesh (0 = vertices only)
    double beyond = 0;    // > 0: also the area of each mesh farther than this from the other
    int area_samples = 16; // ... measured at this many points per face
    ProgressFn progress;  // phases "indexing", "distances A to B", ... (stderr display only)
};

// The part of a mesh's area farther than a distance from another surface.
struct AreaBeyond {
    double area = 0, beyond = 0; // total area, area farther than the distance
    double fraction() const { return area > 0 ? beyond / area : 0; }
};

struct DistanceStats {
    std::size_t n = 0;
    double mean = 0, rms = 0, max = 0;
    mesh::V3 where; // the sample with the largest distance
};

struct VerticalStats {
    std::size_t n = 0, outside = 0;
    double mean = 0, rms = 0, max_abs = 0;
    mesh::V3 where;
};

struct MeshCompareResult {
    DistanceStats a_to_b, b_to_a;
    bool have_b_to_a = false;
    double hausdorff = 0; // symmetric when have_b_to_a, else h(A,B)
    VerticalStats vertical;
    bool have_vertical = false;
    AreaBeyond a_beyond, b_beyond; // when options.beyond > 0 (b_beyond when B has faces)
    bool have_beyond = false;
    double beyond = 0;
};

// Area of m's faces farther than d from the tree's surface: each face's area split evenly
// among `samples` points of it (the centroid and a low-discrepancy pattern, as
// surface_samples). Cost: O(F · samples · log F_tree).
AreaBeyond area_beyond(const MeshData& m, const mesh::TriangleTree& tree, double d, int samples);

std::vector<mesh::V3> surface_samples(const MeshData& m, int face_samples);
// The index of a mesh's triangles, or of its points (as one-point triangles) when it has none.
mesh::TriangleTree make_tree(const MeshData& m);
// progress (optional): called as progress(phase, samples done, samples) along the way.
DistanceStats distances_to(const std::vector<mesh::V3>& samples, const mesh::TriangleTree& tree,
                           const ProgressFn& progress = {}, const char* phase = "distances");
// Vertical errors against the tree's triangles (point "triangles" have no height: outside).
VerticalStats vertical_errors(const std::vector<mesh::V3>& samples, const mesh::TriangleTree& tree,
                              const ProgressFn& progress = {});

MeshCompareResult compare_meshes(const MeshData& a, const MeshData& b,
                                 const MeshCompareOptions& opt);

// Value of a named metric: hausdorff, a-to-b, b-to-a, rms, mean, vertical-max, vertical-rms.
// Throws UsageError for an unknown name or one the inputs do not provide.
double compare_metric(const MeshCompareResult& r, const std::string& name);

// Reads a mesh (PLY, OFF, OBJ, STL by name or content), a path stream (its points) or an
// x y z point file into MeshData. "-" reads a PLY mesh stream from stdin.
MeshData read_geometry(const std::string& path);

std::string mesh_compare_text(const MeshCompareResult& r);
io::Json mesh_compare_json(const MeshCompareResult& r);

} // namespace scanpath
