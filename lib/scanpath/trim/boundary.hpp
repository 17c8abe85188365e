// boundary.hpp: trimming a triangulation to the object and extracting its boundary ([A] §7,
// SPEC §7).
#pragma once

#include "scanpath/core/mesh_data.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace scanpath::trim {

// Why a face is removed (bit flags).
enum TrimReason : std::uint8_t {
    kKeep = 0,
    kInfPoint = 1,
    kInfEdge = 2,
    kLongEdge = 4,
    kSpan = 8,
    kJump = 16
};

// Per face: 0 to keep, else the TrimReason bits.
//   use_inf       remove faces with an ∞-point or an ∞-edge (EdgeKind::Inf in m.edges); a
//                 surface point whose path edges are all ∞-edges (a one-point surface run
//                 inside an ∞-path, e.g. plate noise just above z_plate) counts as ∞-point
//   max_edge_len  > 0: remove faces with an edge longer than this (x–y length, input units)
// Cost: O(F + E log E).
std::vector<std::uint8_t> classify_faces(const MeshData& m, bool use_inf, double max_edge_len);

// Occlusion bridges (SPEC §9, scans without a plate): an edge between two surface vertices
// a, b spans a depth jump — an occlusion or a silhouette seen edge-on, between two paths as
// well as along one — when its height jump exceeds max(sigmas × precision, slope × l) (l its
// footprint length) and, with local > 0, local × the far (lower) end's own rise (the smallest
// |Δh| of a path edge there: a surface seen at grazing angles rises steeply along its paths
// too; the surface an occluder hides does not). The same rule as scanpath-split's jumps
// (geom/scan_outline.hpp).
class JumpTest {
public:
    JumpTest(const MeshData& m, double precision, double sigmas, double slope, double local);
    bool operator()(std::uint32_t a, std::uint32_t b) const;

private:
    const MeshData& m_;
    double floor_, slope_, local_;
    std::vector<float> rise_; // per vertex: the smallest |Δh| of its path edges
};
// Faces with a jump edge are removed (TrimReason kJump). Output: the number of faces newly
// removed. Cost: O(F + E).
std::uint64_t remove_jump_faces(const MeshData& m, std::vector<std::uint8_t>& cls,
                                const JumpTest& jump);

// Bridge peeling (beyond [A]; run after classify_faces with the ∞ rule). Where an ∞-path is
// replaced by one ∞-edge between its end points (SPEC §5.2, TDS∞), noisy surface points at
// both ends of the ∞-run — typically on the steep walls of a hole — can see each other past
// the ∞-edge: a sliver whose vertices are all surface points and whose edges are no ∞-edges
// bridges the whole ∞ region, with removed ∞ faces on both long sides. A kept face is
// removed (TrimReason kSpan) when one of its free (untagged) edges borders a removed face and
// is longer (x–y) than 2 × the face's longest tagged edge + slack; repeated until no face
// qualifies (the result is the unique fixpoint, independent of the order). A surface face
// at the boundary joins neighbouring paths (free edges about one path spacing) or fans out
// from a long reduced path edge (free edges at most that edge plus a path spacing), so a
// slack of a few path spacings keeps every such face. A mesh without tagged edges (MLREG's
// one-point paths) is left alone.
// Input:   m, cls from classify_faces (updated in place), slack > 0 (input units)
// Output:  the number of faces peeled
// Cost:    O(F log F).
std::uint64_t peel_bridges(const MeshData& m, std::vector<std::uint8_t>& cls, double slack);

// Half-way boundary (beyond [A]; after classify_faces and peel_bridges). The true outline
// lies somewhere between a path's last surface point and its first ∞-point (and between a
// surface point and an ∞-point of the neighbouring path); removing every face at an ∞-point
// puts the boundary on the surface points, always inside. Each face removed only for its
// ∞-points / ∞-edges that has both surface and ∞ vertices (∞ as in classify_faces: ∞-points
// and lone points), no ∞-edge between two surface vertices, and every surface–∞ edge at most
// max_len long (x–y), and no surface–∞ edge steeper than max_slope (|Δz| / x–y length; 0 = any:
// on a steep wall the midpoint's halfway z is a guess off by up to half the wall's height, so
// such faces keep Alberts' boundary) is split at the midpoints of its surface–∞ edges: the part on
// the surface side is kept (one triangle, or a trapezoid as two), the rest stays removed. The
// midpoints are new vertices (x, y, z halfway, steiner flag; one per edge, shared by both faces, so
// the result is again a triangulation), appended after m's vertices in the order first needed; a
// tagged edge split there keeps its kind on the ∞ half, and its surface half becomes a path edge
// (an ∞-edge) or keeps its kind (path, feature). The kept pieces lie in the removed faces' planes.
// cls is rewritten for the new face list (split faces are replaced). Output:  the refined mesh
// (faces not canonical; keep_faces sorts them), *split = faces split Cost:    O(F log F).
// Foot split (beyond the half-way rule; for scans whose noise is not measurable, where the
// ∞-points are plate points): a surface point s at height h = z_s − z_i above its ∞ neighbour
// i, on a surface that descends towards i with slope g (the least-squares gradient of s and
// its surface neighbours, along s → i), reaches i's level after h / g: the edge is split at
// t = min(½, h / (g |s i|)) of the way (z on the edge) instead of half-way (no descent:
// half-way), and a face whose t falls below min_fraction on an edge is not split at all (the
// boundary is already at the foot; no sliver).
struct FootSplit {
    bool enabled = false;
    double min_fraction = 0.1;
};
MeshData split_half_way(const MeshData& m, std::vector<std::uint8_t>& cls, double max_len,
                        std::uint64_t* split = nullptr, double max_slope = 0,
                        const FootSplit& foot = {});

// The mesh of the kept faces (keep[f] == 0): vertices no kept face uses are dropped (the
// others keep their order), tagged edges that are no longer edges of a kept face are dropped,
// and edges on the boundary of the kept faces are tagged EdgeKind::Boundary (feature edges
// stay feature edges). Faces and edges stay canonical (sorted).
MeshData keep_faces(const MeshData& m, const std::vector<std::uint8_t>& keep);
// The same with `extra` faces (of m's vertices) kept too, and with loops: the boundary loops
// of the result (as boundary_loops gives them), from the half-edges keep_faces builds anyway.
MeshData keep_faces(const MeshData& m, const std::vector<std::uint8_t>& keep,
                    const std::vector<std::array<std::uint32_t, 3>>& extra,
                    std::vector<std::vector<std::uint32_t>>* loops);

// Notch filling (beyond [A]): removing every triangle at an ∞-point leaves a staircase where
// a path's last surface point is joined to the next path through that path's ∞-point (the
// artefact [A] §8 names). Walking each boundary loop of the kept faces, a boundary corner
// u → v → w that turns away from the mesh (orient(u, v, w) < 0) is filled with the triangle
// (u, w, v) when |u w| ≤ max_edge (x–y), the directed edge u → w is not yet used, and no
// vertex of `m` — surface or ∞ — lies in the closed triangle other than u, v, w: with no ∞
// evidence inside, the notch is taken as part of the object. (Since the triangulation is
// planar, no ∞- or mesh edge can then cross the new edge.) Repeats until nothing changes.
// Input:   m the full mesh (all vertices, e.g. path-triangulate's), keep from classify_faces
// Output:  the new faces (ccw), in the order they were added
// Cost:    O(B · k) for B boundary vertices and k vertices per grid cell.
std::vector<std::array<std::uint32_t, 3>>
fill_notches(const MeshData& m, const std::vector<std::uint8_t>& keep, double max_edge);

// Closed boundary loops of a triangle mesh: each loop lists its vertices in order, the faces
// on the left (outer boundaries ccw, holes cw seen from +z), without repeating the first. At a
// vertex where the boundary touches itself the loop turns by rotating through the faces around
// it, so every boundary half-edge is in exactly one loop. Loops start at their smallest
// half-edge (source, target) and are listed in that order.
// Cost: O(F log F).
std::vector<std::vector<std::uint32_t>> boundary_loops(const MeshData& m);

// Faces of connected components (across shared edges) with fewer than min_faces faces: 1 to
// drop, 0 to keep. On a scan without a plate, the islands a silhouette's grazing returns and
// mixed pixels leave beside the outline. Cost: O(F α(F)).
std::vector<std::uint8_t> small_components(const MeshData& m, std::size_t min_faces);

} // namespace scanpath::trim
