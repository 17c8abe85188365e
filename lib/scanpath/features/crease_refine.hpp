// crease_refine.hpp: locate each feature point's crease on the triangulated surface (beyond
// [A]; feature-graph step 0, `--no-refine` switches it off).
//
// bend-detect marks, per path, the sample where the profile bends most. On noisy data that
// sample scatters by a sample or two along the path, and it knows nothing of the crease's
// direction across the paths, so feature trees built by distance alone zig-zag between
// scattered points and between creases that run close together. This step looks at the
// surface around each feature point v instead of one profile:
//
//  1. Neighbourhood: the surface vertices within `radius` (x–y) of v, reached over the
//     triangulation's edges (∞-points and vertices of no triangle left out), and points every
//     `chord_step` x radius along the long path edges (reduced data's chords) of the triangles
//     around them — a chord whose ends both lie far outside still crosses the disc.
//  2. Two-plane fit: for split lines through the neighbourhood (directions every
//     `angle_step_deg`, then refined around the best one; every split position whose offset
//     from v is at most `max_offset`), least-squares planes z = a x + b y + c on both sides;
//     the split with the smallest total squared residual wins. Each side needs `min_side`
//     points spread over at least `min_spread` across (one straight path alone is not a
//     plane). Prefix sums of the ten moments make one direction O(m log m) for m points.
//  3. Verdict: the planes must bend by at least `min_bend_deg` (angle between their normals),
//     in the feature's sense (upper: each plane lies above the other side, a ridge = the
//     lower envelope; lower: a valley), and their intersection line must pass within
//     `max_offset` of v. Otherwise v stays as it is (no direction).
//     Smooth points: when a quadric explains the neighbourhood (at radius_max, else radius)
//     to within the noise, v is no feature point any more (`drop_smooth`): on noisy scans
//     bend-detect marks many such points, and nothing connects to them.
//     Nearer crease: where two creases run close together (a narrow chamfer beside a crown
//     edge, then a steep wall), the best split of the disc can be the other crease. A side
//     whose plane misfits its points is split once more, roughly parallel; when that split
//     is a crease nearer v, the fit is redone without the points beyond the first split.
//  4. Relocation: where the crease line (the planes' intersection, projected) crosses v's
//     own path within `max_shift` (arc length along the path's edges) of v, the feature moves
//     there: onto the nearest path vertex when the crossing is within `snap` of it, else onto
//     a new Steiner vertex on that path edge whose z is the crease line's height (the two
//     planes meet there: the sharp apex the samples only bracket), capped to within
//     `max_dz` of the path edge's own z. The old vertex keeps its data and loses its flag.
//     Two features of one kind that land on one spot become one.
//  5. The crease direction (unit x–y vector, sign arbitrary) is kept per vertex for the
//     connection test of build_feature_graphs (FeatureGraphOptions::crease_dir).
//
// Determinism: fits are computed on the input triangulation in vertex order, then applied in
// (path edge, position) order; the result depends only on the input.
// Cost: O(F · A · m log m) for F feature points, A directions, m neighbours (m ≈ 20–60).
#pragma once

#include "scanpath/features/editable_triangulation.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace scanpath::features {

struct CreaseRefineOptions {
    double radius = 0;        // neighbourhood radius (x–y), input units; > 0
    double radius_max = 0;    // > radius: a second, larger neighbourhood tried where the
                              // first shows no crease (noisy data)
    double max_offset = 0;    // crease line within this of v (x–y); 0 = radius / 2
    double max_shift = 0;     // relocation at most this along the path; 0 = radius / 2
    double snap = 0;          // onto a path vertex within this; 0 = radius / 50
    double max_dz = 0;        // apex z within this of the path edge's z; 0 = radius / 2
    double min_bend_deg = 10; // planes must bend by this
    double angle_step_deg = 15;
    int min_side = 5;            // points per side
    double min_spread = 0;       // per side: sqrt of the smaller covariance eigenvalue; 0 =
                                 // radius / 8
    double noise = 0;            // z noise of the data (the header's precision), input units
    double noise_xy = 0;         // x–y noise (the header's sigma_xy): points a quadric fits to
                                 // within 1.5 x (noise² + slope² noise_xy²)^½ show no crease
    double min_gain = 0.5;       // two planes must leave at most this share of a quadric's
                                 // squared residual (a crease, not a smooth bend); 0 = no test
    bool relocate = true;        // false: directions only
    double chord_step = 0.25;    // points along path edges longer than 2 x this x radius (reduced
                                 // data's chords); 0 = vertices only
    double chord_min_length = 0; // and longer than this (input units; the stage: 3 x phi, so
                                 // that measured steps, which may cross a crease, give none)
    double chord_max_dz = 0;     // > 0: on a path edge longer than chord_min_length (a reduced
                                 // chord: the points removed from it lie within the reduction's
                                 // tolerance of it) the apex z stays within this of the edge's
                                 // z (the stage: epsilon + 3 x the noise)
    bool drop_smooth = true;     // a feature point whose neighbourhood (at radius_max, or radius)
                                 // a smooth quadric explains to within the noise is no feature
    unsigned threads = 1;        // fits on this many threads (same result for any number)
    double trace_step = 0;       // > 0: trace each fitted crease in steps of this (x–y)
    int trace_max = 200;         // steps per direction of one trace
};

struct CreaseRefineResult {
    std::vector<std::array<double, 2>> dir; // per vertex (after insertion); {0, 0}: none
    std::uint64_t features = 0;             // feature points looked at
    std::uint64_t fitted = 0;               // with a crease of their kind (have a direction)
    std::uint64_t nearer = 0;      // of these: fitted to a nearer crease found inside one side
    std::uint64_t shared = 0;      // of these: smooth by a representative within radius_max / 2
    std::uint64_t dropped = 0;     // no feature any more: a quadric explains the neighbourhood to
                                   // within the noise (drop_smooth)
    std::uint64_t moved = 0;       // relocated onto another path vertex
    std::uint64_t inserted = 0;    // relocated onto a new Steiner vertex
    std::uint64_t merged = 0;      // landed where a feature of the same kind already was
    std::uint64_t capped = 0;      // apex z capped by max_dz
    std::uint64_t traced = 0;      // feature points added by tracing (new vertices)
    std::uint64_t traced_onto = 0; // tracing steps that marked an existing vertex
};

struct PlaneFit {
    bool ok = false;
    double a = 0, b = 0, c = 0; // z = a x + b y + c (coordinates relative to the centre)
};
struct TwoPlaneFit {
    bool ok = false;
    PlaneFit side[2];      // side 0: (p − centre) · n < offset; side 1: the rest
    double nx = 0, ny = 0; // unit normal of the split line (x–y)
    double offset = 0;     // split line: (p − centre) · n = offset
    double sse = 0;        // total squared residual
    double side_sse[2] = {0, 0};
    std::size_t count[2] = {0, 0};
};

// The best two-plane split of points given relative to a centre (x, y, z). Exposed for tests.
TwoPlaneFit fit_two_planes(const std::vector<std::array<double, 3>>& pts,
                           const CreaseRefineOptions& opt);

CreaseRefineResult refine_creases(EditableTriangulation& tri, const CreaseRefineOptions& opt);

} // namespace scanpath::features
