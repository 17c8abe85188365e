// feature_graph.hpp: sharp feature graphs from feature points ([A] §6, SPEC §6) — feature
// trees by a modified Prim, feature graphs by connecting leaves, removal of crossings between
// upper and lower graphs, and a crease test (beyond [A]).
//
// All functions work on an EditableTriangulation whose vertices carry the feature kind from
// bend-detect (PathPoint::feature) and whose edges carry the path / ∞ tags.
#pragma once

#include "scanpath/features/editable_triangulation.hpp"

#include <cstdint>
#include <vector>

namespace scanpath::features {

// Typical distance between neighbouring scan paths, estimated from the triangulation: for each
// surface vertex v, the x–y distance to the nearest path (or ∞) edge opposite v in one of its
// triangles that is not an edge of v's own path (p–q on another path, paths being the
// components of the path and ∞-edges); the median over all vertices. Falls back to the median
// length of all edges when the mesh has no path edges (e.g. MLREG output), 0 for an empty mesh.
// Cost: O(n α(n)) (plus the median).
double estimate_path_spacing(const EditableTriangulation& tri);

// True when the triangle is outside the object: one of its vertices is an ∞-point or one of
// its edges an ∞-edge ([A] §7).
bool is_outside_triangle(const EditableTriangulation& tri, std::uint32_t t);

// May feature points a and b be joined? The straight x–y connection must stay inside the
// triangulation, cross no ∞- or boundary edge, pass through no outside triangle and no
// ∞-point ([A] §6: "we must not cross boundaries or use ∞-edges").
// Cost: O(number of triangles crossed).
bool connection_allowed(const EditableTriangulation& tri, std::uint32_t a, std::uint32_t b);

enum class CreaseVerdict { Crease, NoCrease, Undecided };

// Crease test (SPEC §6.5, beyond [A]): cross-sections of the triangulated surface perpendicular
// (in x–y) to a–b at its ends and at 1/4, 1/2 and 3/4 of its length. Each profile runs from the
// surface at offset +h through the candidate edge (the measured z at the ends, the linear
// height between a and b inside) to the surface at offset −h, for h = 0.5, 1 and 2 × spacing;
// its bend is the difference of the two slope angles, positive for a ridge (upper), and the
// largest over the offsets counts. A position passes when kind × bend ≥ min_bend_deg.
// Crease: both ends pass (where a profile exists) and at least half of the inner positions
// with a profile do. The ends catch a connection that runs across a crease or hovers over the
// surface (its measured end points show no bend across it); the inner positions one across
// flat ground. Undecided when no profile could be taken (offsets outside the triangulation).
// Input:   a, b vertices (a != b); kind Upper or Lower; spacing > 0 (input units)
CreaseVerdict crease_test(const EditableTriangulation& tri, std::uint32_t a, std::uint32_t b,
                          FeatureKind kind, double spacing, double min_bend_deg);

struct FeatureGraphOptions {
    double max_distance = 0;        // d_max, 3D, input units; 0 = factor × path spacing
    double max_distance_factor = 3; // default d_max in multiples of the path spacing
    double path_spacing = 0;        // 0 = estimate_path_spacing()
    bool crease_test = true;        // --no-crease-test switches it off
    double crease_angle_deg = 10;   // minimum bend of the crease test, degrees
    bool connect_leaves = true;     // step 2 (feature graphs)
    // Direction test (beyond [A], with crease_refine.hpp): a feature point with a fitted crease
    // direction connects only along it — the candidate edge's x–y direction within
    // max_turn_deg of the direction at each end that has one. nullptr: no test.
    const std::vector<std::array<double, 2>>* crease_dir = nullptr;
    double max_turn_deg = 20;
    unsigned threads = 1; // > 1: the upper and the lower graphs side by side (same result)
};

struct FeatureEdge {
    std::uint32_t a = 0, b = 0; // vertex indices, a < b
    FeatureKind kind = FeatureKind::Upper;
    double length = 0;        // 3D
    bool from_leaves = false; // added by the leaf connection (step 2)
};

struct FeatureGraphs {
    double path_spacing = 0, max_distance = 0;
    std::vector<FeatureEdge> edges; // after the crossing removal; tree edges in Prim order
                                    // per kind (upper first), then leaf connections
    // Counts per kind, index 0 = upper, 1 = lower.
    std::uint64_t points[2] = {0, 0};
    std::uint64_t trees[2] = {0, 0};      // trees with at least one edge
    std::uint64_t singletons[2] = {0, 0}; // feature points left alone
    std::uint64_t leaf_edges[2] = {0, 0};
    std::uint64_t graphs[2] = {0, 0};      // connected components (≥ 1 edge) of the final edges
    std::uint64_t rejected_connection = 0; // candidates blocked by boundary / ∞ / outside
    std::uint64_t rejected_crease = 0;     // candidates that failed the crease test
    std::uint64_t rejected_direction = 0;  // candidates across a fitted crease direction
    std::uint64_t crease_undecided = 0;
    std::uint64_t removed_crossing_kinds = 0; // upper/lower edges removed where they crossed
    std::uint64_t removed_crossing_same = 0;  // longer of two crossing same-kind edges
};

// Steps 1–3 of SPEC §6: trees, graphs, crossing removal. Does not change the triangulation.
// Determinism: ties broken by vertex index; Prim starts at the lowest unused index.
// Cost: O(F k log F) for F feature points with k candidates within d_max each, plus a walk
// per tested candidate.
FeatureGraphs build_feature_graphs(const EditableTriangulation& tri,
                                   const FeatureGraphOptions& opt);

} // namespace scanpath::features
