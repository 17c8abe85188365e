// triangulation.hpp: a compact 2D constrained Delaunay triangulation (half-edge arrays) with
// exact predicates — the engine of path-triangulate (SPEC §5).
//
// Layout (as in delaunator): triangle t owns half-edges 3t, 3t+1, 3t+2; half-edge e starts at
// vertex origin(e) and ends at origin(next(e)); twin(e) is the same edge seen from the
// neighbouring triangle. Every half-edge has a twin: the convex hull is closed by *ghost*
// triangles (b, a, kInfinite) across each hull edge a→b, so walking and rotating never meet a
// missing neighbour. Real triangles are counter-clockwise in the local x-y frame.
// A half-edge carries a constraint kind (0 free, else the caller's code, e.g. 1 path, 2 ∞);
// constrained edges are never flipped by Delaunay restoration.
//
// Input:   points in a local frame (translate far-away coordinates first: CDT #165); the
//          caller owns vertex numbering: add_vertex() returns consecutive ids
// Output:  triangles, constrained edges, per-operation counters
// Exactness: every decision uses the exact orient2d / incircle of geom/predicates.hpp;
//          Steiner points at constraint crossings are rounded doubles, and the sub-segments
//          they create are forced like any other constraint (a rounding that creates a new
//          crossing creates one more Steiner point, never an inconsistent topology).
// Cost:    insertion O(walk + flips); in BRIO order with local within-round order O(n log n)
//          expected for the whole set. Forcing an edge O(k²) flips checks for k crossed edges
//          (k is 0 or 1 for nearly all scan-path edges).
// Determinism: depends only on the insertion order and the point coordinates (the walk's
//          tie-breaking uses a fixed-seed xorshift).
// Memory:  ~58 bytes per vertex (x-y 16, 2 triangles × 3 half-edges × 9 bytes, 4 vertex→edge).
#pragma once

#include "scanpath/tri/pod_array.hpp"

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace scanpath::tri {

inline constexpr std::uint32_t kInfinite = 0xffffffffu; // the vertex at infinity
inline constexpr std::uint32_t kNone = 0xffffffffu;     // no half-edge

inline std::uint32_t next_he(std::uint32_t e) {
    return e % 3 == 2 ? e - 2 : e + 1;
}
inline std::uint32_t prev_he(std::uint32_t e) {
    return e % 3 == 0 ? e + 2 : e - 1;
}

struct TriCounters {
    std::uint64_t insert_flips = 0;  // Lawson flips while inserting points
    std::uint64_t force_flips = 0;   // flips that forced constrained edges (SPEC §5.3)
    std::uint64_t restore_flips = 0; // Lawson flips restoring the constrained Delaunay property
    std::uint64_t walk_steps = 0;    // triangles visited by point location
    std::uint64_t duplicates = 0;    // inserted points equal to an existing vertex
    std::uint64_t forced_edges = 0;  // constraints that were not already edges
    std::uint64_t steiner = 0;       // Steiner vertices created at constraint crossings
    std::uint64_t vertex_splits = 0; // constraints split at a vertex lying on them
};

class Triangulation {
public:
    // Crossing callback: Steiner vertex s was created where the constraint being forced (a, b)
    // crosses the constrained edge (c, d). kinds are the constraint kinds of both.
    using SteinerFn =
        std::function<void(std::uint32_t s, std::uint32_t a, std::uint32_t b, std::uint8_t kind_ab,
                           std::uint32_t c, std::uint32_t d, std::uint8_t kind_cd)>;

    Triangulation() = default;
    void reserve(std::size_t n_vertices);

    // Vertex coordinates (local frame). Ids are consecutive from 0.
    std::uint32_t add_vertex(double x, double y);
    std::size_t vertex_count() const { return xy_.size() / 2; }
    double x(std::uint32_t v) const { return xy_[2 * static_cast<std::size_t>(v)]; }
    double y(std::uint32_t v) const { return xy_[2 * static_cast<std::size_t>(v) + 1]; }

    // Insert vertex v (already added). Returns v, or the existing vertex with the same
    // coordinates (a duplicate: v then stays unused), or kNone while no triangle exists yet
    // (the first non-collinear triple starts the triangulation; earlier collinear points are
    // inserted then). `hint` is a half-edge to start the walk from (kNone = last insertion).
    std::uint32_t insert(std::uint32_t v, std::uint32_t hint = kNone);
    // Vertices still waiting for a first triangle (all collinear so far).
    const std::vector<std::uint32_t>& pending() const { return pending_; }
    // The vertex standing for v: v itself, or the earlier vertex it duplicates.
    std::uint32_t rep(std::uint32_t v) const { return rep_[v]; }
    bool has_triangles() const { return !tri_.empty(); }

    // Force the segment a–b as a constrained edge of kind (≥ 1), splitting it at vertices
    // lying on it and at crossings with earlier constraints (on_steiner is called for each
    // Steiner vertex created, which the caller must mirror in its own vertex attributes);
    // then restore the constrained Delaunay property around it by Lawson flips.
    void force_edge(std::uint32_t a, std::uint32_t b, std::uint8_t kind,
                    const SteinerFn& on_steiner);

    // --- access ---
    std::size_t halfedge_count() const { return tri_.size(); }
    std::size_t triangle_slots() const { return tri_.size() / 3; }
    std::uint32_t origin(std::uint32_t e) const { return tri_[e]; }
    std::uint32_t dest(std::uint32_t e) const { return tri_[next_he(e)]; }
    std::uint32_t twin(std::uint32_t e) const { return twin_[e]; }
    std::uint8_t constraint(std::uint32_t e) const { return flag_[e]; }
    void set_constraint(std::uint32_t e, std::uint8_t kind) {
        flag_[e] = kind;
        flag_[twin_[e]] = kind;
    }
    bool is_ghost(std::uint32_t t) const {
        const std::size_t b = 3 * static_cast<std::size_t>(t);
        return tri_[b] == kInfinite || tri_[b + 1] == kInfinite || tri_[b + 2] == kInfinite;
    }
    // A half-edge leaving v (kNone when v is not in the triangulation).
    std::uint32_t edge_of(std::uint32_t v) const { return vt_[v]; }
    // Next half-edge leaving the same vertex, counter-clockwise.
    std::uint32_t ccw_around(std::uint32_t e) const { return twin_[prev_he(e)]; }
    // The half-edge a→b, or kNone.
    std::uint32_t find_edge(std::uint32_t a, std::uint32_t b) const;
    bool is_hull_vertex(std::uint32_t v) const;

    // Flip the edge of half-edge e = a→b in (a, b, c) with twin b→a in (b, a, d) (both
    // triangles real, quadrilateral strictly convex — the caller checks). Afterwards the
    // triangles are (a, d, c) at e's slots and (b, c, d) at twin's; next(e) is d→c.
    void flip(std::uint32_t e);
    // Strictly convex quadrilateral around the (real, interior) edge e?
    bool flippable(std::uint32_t e) const;
    // Is edge e locally Delaunay (exact)? Hull and ghost edges count as Delaunay.
    bool locally_delaunay(std::uint32_t e) const;
    // Restore the constrained Delaunay property from a set of suspect edges (vertex pairs).
    void restore_delaunay(std::vector<std::array<std::uint32_t, 2>>& stack);

    int orient(std::uint32_t a, std::uint32_t b, std::uint32_t c) const;

    // Free the adjacency (twins, vertex links) once only origin/dest/constraint/is_ghost/rep
    // are needed (output extraction): saves 28 bytes per vertex at the memory peak.
    void drop_adjacency() {
        twin_.release();
        vt_.release();
    }

    // Distance below which a vertex counts as lying on a constraint (2^-40 of the largest
    // local coordinate: far below any scan spacing, far above rounding).
    double snap_distance() const { return 0x1p-40 * max_abs_; }

    TriCounters counters;

private:
    std::uint32_t new_triangle();
    void link(std::uint32_t a, std::uint32_t b) {
        twin_[a] = b;
        twin_[b] = a;
    }
    enum class Where { Inside, OnEdge, OnVertex, Outside };
    // Locate (px, py) from half-edge start; returns the half-edge: Inside → any edge of the
    // triangle; OnEdge → the edge; OnVertex → an edge leaving the vertex; Outside → the
    // ghost-side half-edge b→a of a hull edge a→b that sees the point.
    std::pair<Where, std::uint32_t> locate(double px, double py, std::uint32_t start);
    std::uint32_t insert_point(std::uint32_t v, std::uint32_t hint);
    void start_triangulation(std::uint32_t a, std::uint32_t b, std::uint32_t c);
    void split_triangle(std::uint32_t e, std::uint32_t v);
    void split_edge(std::uint32_t e, std::uint32_t v);
    void insert_outside(std::uint32_t g, std::uint32_t v);
    void legalize(std::uint32_t v);
    std::uint32_t real_edge(std::uint32_t e) const; // a half-edge of a real triangle near e
    std::uint32_t rnd() {
        rng_ ^= rng_ << 13;
        rng_ ^= rng_ >> 17;
        rng_ ^= rng_ << 5;
        return rng_;
    }

    PodArray<double> xy_;
    PodArray<std::uint32_t> tri_, twin_;
    PodArray<std::uint8_t> flag_;
    PodArray<std::uint32_t> vt_;
    PodArray<std::uint32_t> rep_;
    std::vector<std::uint32_t> pending_;
    std::uint32_t seed1_ = kNone;
    std::vector<std::uint32_t> legal_stack_;
    std::uint32_t last_ = kNone;
    double max_abs_ = 0;
    std::uint32_t rng_ = 2463534242u;
    // forcing scratch
    struct Seg {
        std::uint32_t a, b;
        std::uint8_t kind;
    };
    std::vector<Seg> work_;
    std::vector<std::array<std::uint32_t, 2>> crossed_, dirty_;

    // force_edge's steps (SPEC §5.3), for one piece s of the constraint.
    struct SegmentProbe;
    void force_piece(const Seg& s, const SteinerFn& on_steiner);
    void mark_forced(std::uint32_t e, std::uint8_t kind);
    // 1. the half-edge opposite a that a→b leaves a's triangle through (kNone: split_at set
    //    to a vertex on the segment)
    std::uint32_t exit_edge(std::uint32_t a, const SegmentProbe& p, std::uint32_t& split_at) const;
    // 2. walk from h to b collecting the crossed edges in crossed_; true when a constrained
    //    edge is crossed (h is then that edge)
    bool collect_crossed(std::uint32_t& h, std::uint32_t b, const SegmentProbe& p,
                         std::uint32_t& split_at);
    // a Steiner vertex where s crosses the constrained edge h; the pieces go back to work_
    void split_at_crossing(const Seg& s, std::uint32_t h, const SegmentProbe& p,
                           const SteinerFn& on_steiner);
    // 3. flip the crossed edges away: flipable first, forceable otherwise, unforceable never
    void flip_crossed_away(std::uint32_t a, std::uint32_t b, const SegmentProbe& p);
    std::size_t pick_flip(std::uint32_t a, std::uint32_t b, const SegmentProbe& p, std::size_t rr,
                          std::uint32_t& pick_e) const;
    // Flip e = u→w of (u, w, c) / (w, u, d), push the quadrilateral's four sides for the
    // Delaunay restoration; returns {c, d}, the new edge.
    std::array<std::uint32_t, 2> flip_queueing_sides(std::uint32_t e,
                                                     std::vector<std::array<std::uint32_t, 2>>& stack);
};

// check_triangulation: structural and geometric validation, for tests and --debug runs.
//
// Checks twin symmetry, constraint symmetry, counter-clockwise real triangles (exact),
// ghost layout, vertex→edge links, Euler characteristic (V − E + F = 1 over real elements),
// a convex hull (left turns only), and, when `delaunay` is set, that every free interior edge
// is locally Delaunay (then the whole is the constrained Delaunay triangulation).
// Returns an empty string when valid, else the first problem found.
// Cost: O(n) (plus O(degree) per vertex).
std::string check_triangulation(const Triangulation& t, bool delaunay);

} // namespace scanpath::tri
