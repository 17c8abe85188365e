// editable_triangulation.hpp: a planar triangulation of a mesh stream's projection that can be
// edited — edge flips, edge splits, straight-line walks and constrained edge insertion.
//
// The mesh stream (MeshData) is a height field: faces ccw seen from +z, projected on the x–y
// plane they form a planar triangulation (usually of the convex hull). This class keeps, per
// triangle, its three vertices (ccw), the neighbour across each edge and the edge's kind
// (EdgeKind::Other = a free edge; Path, Inf, Feature, Boundary = constrained: never flipped).
// Edge i of a triangle is the edge opposite its corner i, running tv[i+1] → tv[i+2].
//
// Coordinates: the predicates (exact orient2d / incircle, scanpath/geom/predicates.hpp) work on
// x–y translated to a local origin (the first vertex); written back in input coordinates.
// Determinism: every operation depends only on the input and the order of calls.
// Memory: about 60 bytes per triangle plus 36 per vertex (plus the vertices themselves).
#pragma once

#include "scanpath/core/mesh_data.hpp"
#include "scanpath/geom/predicates.hpp"

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace scanpath::features {

inline constexpr std::uint32_t kNone = 0xffffffffu;

namespace detail {
inline int nxt(int i) {
    return i == 2 ? 0 : i + 1;
}
inline int prv(int i) {
    return i == 0 ? 2 : i - 1;
}
inline int orient_xy(const std::array<double, 2>& a, const std::array<double, 2>& b,
                     const std::array<double, 2>& c) {
    return geom::orient2d(a[0], a[1], b[0], b[1], c[0], c[1]);
}
} // namespace detail

// A constrained edge blocks flips.
inline bool is_constrained(EdgeKind k) {
    return k != EdgeKind::Other;
}

struct HalfEdge {
    std::uint32_t t = kNone; // triangle
    int i = 0;               // edge opposite corner i: tv[t][i+1] → tv[t][i+2]
    bool valid() const { return t != kNone; }
};

// What a straight walk from a vertex met.
struct WalkEvent {
    enum Type {
        Triangle,  // entered triangle t (the first one too)
        CrossEdge, // crossed the interior of edge (u, v) (u left, v right of the walk)
        AlongEdge, // ran along edge (u, v) from u to v (v is then a HitVertex)
        HitVertex, // passed exactly through vertex c (not the start; the target counts too)
        LeftHull,  // the segment leaves the triangulated region
        EndInside, // the target point lies in triangle t (point walks only)
    } type = Triangle;
    std::uint32_t t = kNone;
    std::uint32_t u = kNone, v = kNone; // CrossEdge, AlongEdge
    EdgeKind kind = EdgeKind::Other;    // CrossEdge, AlongEdge
    std::uint32_t c = kNone;            // HitVertex
};

class EditableTriangulation {
public:
    // Build from a mesh stream. Throws InputError when the faces are not a consistently
    // oriented (ccw in x–y) 2-manifold triangulation, or an edge has more than two faces.
    // Tagged edges of `m.edges` that are edges of the triangulation set the edge kinds; tagged
    // edges that are not (e.g. ∞-edges between dropped points) are kept as loose_edges().
    explicit EditableTriangulation(const MeshData& m);

    // Back to a mesh stream: vertices in order (new ones appended), faces canonical (each
    // rotated to its smallest index first, then sorted), tagged edges sorted by (min, max)
    // with a < b, loose edges included. Header copied from the input.
    MeshData to_mesh() const;

    std::size_t vertex_count() const { return pts_.size(); }
    std::size_t triangle_count() const { return tv_.size(); }
    const PathPoint& point(std::uint32_t v) const { return pts_[v]; }
    PathPoint& point(std::uint32_t v) { return pts_[v]; }
    // Local x–y of a vertex.
    const std::array<double, 2>& xy(std::uint32_t v) const { return xy_[v]; }
    // Local x–y of an input-coordinate point.
    std::array<double, 2> to_local(double x, double y) const { return {x - ox_, y - oy_}; }
    const std::array<std::uint32_t, 3>& tri(std::uint32_t t) const { return tv_[t]; }
    std::uint32_t neighbour(std::uint32_t t, int i) const { return tn_[t][i]; }
    EdgeKind edge_kind(std::uint32_t t, int i) const { return tk_[t][i]; }
    std::uint32_t edge_from(HalfEdge h) const { return tv_[h.t][(h.i + 1) % 3]; }
    std::uint32_t edge_to(HalfEdge h) const { return tv_[h.t][(h.i + 2) % 3]; }
    // An incident triangle of v, kNone for a vertex in no face.
    std::uint32_t vertex_triangle(std::uint32_t v) const { return vt_[v]; }
    const std::vector<MeshEdge>& loose_edges() const { return loose_; }

    // The half-edge a → b (in the triangle left of it), invalid when a–b is no edge or only
    // b → a exists (hull edge seen from outside).
    HalfEdge find_halfedge(std::uint32_t a, std::uint32_t b) const;
    bool has_edge(std::uint32_t a, std::uint32_t b) const;
    // Kind of edge a–b; Other when it is no edge.
    EdgeKind kind(std::uint32_t a, std::uint32_t b) const;
    // Tag edge a–b (both sides). Returns false when a–b is no edge.
    bool set_kind(std::uint32_t a, std::uint32_t b, EdgeKind k);

    // Triangles around v in ccw order (starting after a hull gap when v is on the hull).
    std::vector<std::uint32_t> star(std::uint32_t v) const;
    // The same triangles in the same order, f(t) called for each; no allocation.
    template <class F> void for_each_star(std::uint32_t v, F&& f) const {
        const std::uint32_t t0 = vt_[v];
        if (t0 == kNone)
            return;
        // Rotate cw to the first triangle after a hull gap (or full circle).
        std::uint32_t t = t0;
        std::size_t guard = 0;
        for (;;) {
            const int j = corner(t, v);
            const std::uint32_t cw = tn_[t][j == 0 ? 2 : j - 1]; // across edge v → tv[j+1]
            if (cw == kNone || cw == t0)
                break;
            t = cw;
            if (++guard > tv_.size())
                break;
        }
        const std::uint32_t first = t;
        guard = 0;
        for (;;) {
            f(t);
            const int j = corner(t, v);
            const std::uint32_t ccw = tn_[t][j == 2 ? 0 : j + 1]; // across edge tv[j+2] → v
            if (ccw == kNone || ccw == first)
                break;
            t = ccw;
            if (++guard > tv_.size())
                break;
        }
    }

    // Flip the edge of half-edge h when it is interior and its quadrilateral strictly convex;
    // ignores the edge kind (callers check). Returns false (nothing changed) otherwise.
    bool flip(HalfEdge h);
    // Strictly convex quadrilateral around interior edge h.
    bool flippable(HalfEdge h) const;

    // Insert vertex p on edge a–b (p given in input coordinates, must lie strictly between a
    // and b so that all new triangles stay ccw — checked exactly; returns kNone and changes
    // nothing otherwise). The two halves keep the edge's kind; the new edges are Other.
    std::uint32_t split_edge(std::uint32_t a, std::uint32_t b, const PathPoint& p);
    // Insert p (input coordinates) into the triangulated region: split the triangle that
    // contains it (or the edge it lies on — the halves keep the edge's kind), then Lawson-flip
    // the free edges around it back to (constrained) Delaunay. Returns the new vertex, or
    // kNone (nothing changed) when p lies outside or on a vertex. The walk starts at `near`.
    std::uint32_t insert_point(std::uint32_t near, const PathPoint& p);

    // Straight walk in x–y from vertex a towards vertex b (or the local point q when b is
    // kNone). visit is called for each event in order; returning false stops the walk.
    // Passing through a vertex continues from it. Ends at b (HitVertex b), at the point
    // (EndInside), or LeftHull.
    // visit: any callable bool(const WalkEvent&) (a template: the visitor is inlined).
    template <class Visit>
    void walk(std::uint32_t a, std::uint32_t b, std::array<double, 2> q, Visit&& visit) const;

    // Triangle containing local point q, found by a walk from vertex a; kNone when outside.
    std::uint32_t locate(std::uint32_t a, std::array<double, 2> q) const;
    // Height of the triangulated surface at local point q (barycentric), walk from vertex a.
    // Returns false when q is outside the triangulation.
    bool height_at(std::uint32_t a, std::array<double, 2> q, double& z,
                   std::uint32_t* tri = nullptr) const;

    struct InsertResult {
        bool ok = false;
        std::vector<std::array<std::uint32_t, 2>> pieces; // sub-edges now tagged
        std::uint32_t steiner = 0;                        // vertices inserted on path edges
        std::uint32_t flips = 0;
        std::string why; // when !ok
    };
    // Force segment a–b into the triangulation and tag it `kind`: walk from a to b; where it
    // crosses a Path edge insert a Steiner point on that edge (z interpolated along the path
    // edge: path edges win), where it passes through a vertex split the segment there,
    // otherwise flip the crossed free edges ([A] §5.3: flipable first, forceable when none
    // is left). Crossing any other constrained edge, or leaving the hull, fails (edges
    // already inserted stay). A tagged Path edge on the way becomes `kind` (never Inf or
    // Boundary). restore_delaunay: afterwards Lawson-flip the new free edges back to
    // (constrained) Delaunay.
    InsertResult insert_constraint(std::uint32_t a, std::uint32_t b, EdgeKind kind,
                                   bool restore_delaunay = true);

    // Lawson flips of free edges until every free interior edge is locally Delaunay. With
    // ignore_constraints every edge counts as free (gives the plain Delaunay triangulation).
    // Returns the number of flips.
    std::size_t make_delaunay(bool ignore_constraints = false);

    // Check the structure (neighbour symmetry, kinds on both sides, ccw). Throws InternalError.
    void check() const;

private:
    // the constructor's neighbour links from tv_ (throws on a non-manifold or inconsistent mesh)
    void match_halfedges(std::size_t nv, std::size_t nt);
    // to_mesh's halves: the canonical sorted faces, the sorted tagged edges (into m)
    void canonical_faces(MeshData& m, std::size_t nv) const;
    void tagged_edges(MeshData& m, std::size_t nv) const;
    // Calls f(t) for the triangles around v (ccw from vt_[v], then cw after a hull gap) until
    // f returns true; returns whether it did. No allocation.
    template <class F> bool around(std::uint32_t v, F&& f) const {
        const std::uint32_t t0 = vt_[v];
        if (t0 == kNone)
            return false;
        std::uint32_t t = t0;
        for (std::size_t g = 0; g <= tv_.size(); ++g) {
            if (f(t))
                return true;
            const int j = corner(t, v);
            t = tn_[t][j == 2 ? 0 : j + 1];
            if (t == t0)
                return false;
            if (t == kNone)
                break;
        }
        t = t0;
        for (std::size_t g = 0; g <= tv_.size(); ++g) {
            const int j = corner(t, v);
            t = tn_[t][j == 0 ? 2 : j - 1];
            if (t == kNone || t == t0)
                return false;
            if (f(t))
                return true;
        }
        return false;
    }
    void set_tri(std::uint32_t t, std::array<std::uint32_t, 3> v, std::array<std::uint32_t, 3> n,
                 std::array<EdgeKind, 3> k);
    std::size_t fan_size(std::uint32_t v) const; // star(v).size() without allocating
    void relink(std::uint32_t t, int i);         // make the neighbour across edge i point back at t
    int corner(std::uint32_t t, std::uint32_t v) const {
        const auto& f = tv_[t];
        return f[0] == v ? 0 : f[1] == v ? 1 : f[2] == v ? 2 : -1;
    }
    bool crosses(std::uint32_t a, std::uint32_t b, std::uint32_t u, std::uint32_t v) const;
    int orient(std::uint32_t a, std::uint32_t b, std::uint32_t c) const;
    int orient_pt(std::uint32_t a, std::uint32_t b, const std::array<double, 2>& q) const {
        return detail::orient_xy(xy_[a], xy_[b], q);
    }
    bool flip_in(std::uint32_t a, std::uint32_t b,
                 std::vector<std::array<std::uint32_t, 2>> crossed, InsertResult& res,
                 std::vector<std::array<std::uint32_t, 2>>& fresh);
    void lawson(std::vector<std::array<std::uint32_t, 2>> queue, bool ignore_constraints,
                std::size_t* flips);
    // walk's steps (defined with it below): the target, the wedge at a vertex that holds the
    // direction to it, and the legs from a vertex (each returns the vertex the walk goes on
    // from, kNone when it ends)
    struct WalkTarget {
        std::array<double, 2> P;
        std::uint32_t b;
        bool to_vertex;
        std::size_t guard, cap;
    };
    struct Wedge {
        std::uint32_t t = kNone;       // the triangle at cur the ray enters, cur at corner j
        int j = -1;
        std::uint32_t along = kNone;   // or a vertex on the ray, of triangle along_t
        std::uint32_t along_t = kNone;
    };
    bool contains_xy(std::uint32_t t, const std::array<double, 2>& P) const;
    Wedge find_wedge(std::uint32_t cur, const std::array<double, 2>& P) const;
    template <class Visit>
    std::uint32_t walk_leg(std::uint32_t cur, WalkTarget& w, Visit& visit) const;
    template <class Visit>
    std::uint32_t walk_along(std::uint32_t cur, const Wedge& wedge, WalkTarget& w,
                             Visit& visit) const;
    template <class Visit>
    std::uint32_t walk_across(std::uint32_t cur, std::uint32_t t, int j, WalkTarget& w,
                              Visit& visit) const;

    StreamHeader header_;
    std::vector<PathPoint> pts_;
    std::vector<std::array<double, 2>> xy_;
    double ox_ = 0, oy_ = 0;
    std::vector<std::array<std::uint32_t, 3>> tv_;
    std::vector<std::array<std::uint32_t, 3>> tn_;
    std::vector<std::array<EdgeKind, 3>> tk_;
    std::vector<std::uint32_t> vt_;
    std::vector<MeshEdge> loose_;
};

// The walk, defined here so that the visitor inlines. A walk is a chain of legs, each from
// a vertex cur: the wedge at cur holding the direction to P, then along an edge to the
// vertex on the ray, or across the triangles until the walk passes through a vertex.
template <class Visit>
void EditableTriangulation::walk(std::uint32_t a, std::uint32_t b, std::array<double, 2> q,
                                 Visit&& visit) const {
    const bool to_vertex = b != kNone;
    WalkTarget w{to_vertex ? xy_[b] : q, b, to_vertex, 0, 4 * tv_.size() + 16};
    for (std::uint32_t cur = a; cur != kNone;)
        cur = walk_leg(cur, w, visit);
}

inline bool EditableTriangulation::contains_xy(std::uint32_t t,
                                               const std::array<double, 2>& P) const {
    using detail::orient_xy;
    const auto& f = tv_[t];
    return orient_xy(xy_[f[0]], xy_[f[1]], P) >= 0 && orient_xy(xy_[f[1]], xy_[f[2]], P) >= 0 &&
           orient_xy(xy_[f[2]], xy_[f[0]], P) >= 0;
}

inline EditableTriangulation::Wedge
EditableTriangulation::find_wedge(std::uint32_t cur, const std::array<double, 2>& P) const {
    using detail::nxt;
    using detail::prv;
    const auto& C = xy_[cur];
    const double dx = P[0] - C[0], dy = P[1] - C[1];
    Wedge w;
    around(cur, [&](std::uint32_t s) {
        const int jj = corner(s, cur);
        const std::uint32_t p = tv_[s][nxt(jj)], r = tv_[s][prv(jj)];
        const int o1 = orient_pt(cur, p, P), o2 = orient_pt(cur, r, P);
        auto on_ray = [&](std::uint32_t u) {
            return (xy_[u][0] - C[0]) * dx + (xy_[u][1] - C[1]) * dy > 0;
        };
        if (o1 == 0 && on_ray(p)) {
            w.along = p;
            w.along_t = s;
            return true;
        }
        if (o2 == 0 && on_ray(r)) {
            w.along = r;
            w.along_t = s;
            return true;
        }
        if (o1 > 0 && o2 < 0) {
            w.t = s;
            w.j = jj;
            return true;
        }
        return false;
    });
    return w;
}

template <class Visit>
std::uint32_t EditableTriangulation::walk_leg(std::uint32_t cur, WalkTarget& w,
                                              Visit& visit) const {
    WalkEvent ev;
    if (vt_[cur] == kNone) {
        ev.type = WalkEvent::LeftHull;
        visit(ev);
        return kNone;
    }
    const auto& C = xy_[cur];
    const double dx = w.P[0] - C[0], dy = w.P[1] - C[1];
    if (!w.to_vertex && dx == 0 && dy == 0) {
        ev.type = WalkEvent::EndInside;
        ev.t = vt_[cur];
        visit(ev);
        return kNone;
    }
    const Wedge wedge = find_wedge(cur, w.P);
    if (wedge.along != kNone)
        return walk_along(cur, wedge, w, visit);
    if (wedge.t == kNone) {
        ev.type = WalkEvent::LeftHull;
        visit(ev);
        return kNone;
    }
    ev.type = WalkEvent::Triangle;
    ev.t = wedge.t;
    if (!visit(ev))
        return kNone;
    if (!w.to_vertex && contains_xy(wedge.t, w.P)) {
        ev.type = WalkEvent::EndInside;
        visit(ev);
        return kNone;
    }
    return walk_across(cur, wedge.t, wedge.j, w, visit);
}

template <class Visit>
std::uint32_t EditableTriangulation::walk_along(std::uint32_t cur, const Wedge& wedge,
                                                WalkTarget& w, Visit& visit) const {
    const std::uint32_t along = wedge.along;
    WalkEvent ev;
    if (!w.to_vertex) {
        // Is P between cur and the vertex on the ray?
        const auto& C = xy_[cur];
        const auto& W = xy_[along];
        const double dx = w.P[0] - C[0], dy = w.P[1] - C[1];
        const double lw = (W[0] - C[0]) * (W[0] - C[0]) + (W[1] - C[1]) * (W[1] - C[1]);
        if (dx * dx + dy * dy <= lw) {
            ev.type = WalkEvent::EndInside;
            ev.t = wedge.along_t;
            visit(ev);
            return kNone;
        }
    }
    ev.type = WalkEvent::AlongEdge;
    ev.t = wedge.along_t;
    ev.u = cur;
    ev.v = along;
    // the edge cur → along is opposite the third corner
    ev.kind = tk_[wedge.along_t][3 - corner(wedge.along_t, cur) - corner(wedge.along_t, along)];
    if (!visit(ev))
        return kNone;
    ev = WalkEvent{};
    ev.type = WalkEvent::HitVertex;
    ev.c = along;
    if (!visit(ev) || along == w.b)
        return kNone;
    if (++w.guard > w.cap)
        return kNone;
    return along;
}

template <class Visit>
std::uint32_t EditableTriangulation::walk_across(std::uint32_t cur, std::uint32_t t, int j,
                                                 WalkTarget& w, Visit& visit) const {
    using detail::nxt;
    using detail::orient_xy;
    using detail::prv;
    const auto& C = xy_[cur];
    const auto& P = w.P;
    // Cross the edge opposite cur: right vertex R = tv[j+1], left L = tv[j+2].
    std::uint32_t R = tv_[t][nxt(j)], L = tv_[t][prv(j)];
    int ej = j;
    for (;;) {
        WalkEvent ev;
        ev.type = WalkEvent::CrossEdge;
        ev.u = L;
        ev.v = R;
        ev.kind = tk_[t][ej];
        ev.t = t;
        if (!visit(ev))
            return kNone;
        const std::uint32_t nt = tn_[t][ej];
        if (nt == kNone) {
            ev = WalkEvent{};
            ev.type = WalkEvent::LeftHull;
            visit(ev);
            return kNone;
        }
        t = nt;
        ev = WalkEvent{};
        ev.type = WalkEvent::Triangle;
        ev.t = t;
        if (!visit(ev))
            return kNone;
        if (++w.guard > w.cap)
            return kNone;
        int k = 0;
        while (tv_[t][k] == L || tv_[t][k] == R)
            ++k;
        const std::uint32_t s = tv_[t][k];
        if (s == w.b) {
            ev = WalkEvent{};
            ev.type = WalkEvent::HitVertex;
            ev.c = w.b;
            visit(ev);
            return kNone;
        }
        // P inside t = (L, R, s)? It lies strictly beyond L → R (the walk only crosses an
        // edge when P is not in the closed triangle before it), so the other two edges
        // decide: the same answer as contains_xy(t).
        if (!w.to_vertex && orient_xy(xy_[R], xy_[s], P) >= 0 && orient_xy(xy_[s], xy_[L], P) >= 0) {
            ev.type = WalkEvent::EndInside;
            visit(ev);
            return kNone;
        }
        const int o = orient_xy(C, P, xy_[s]);
        if (o == 0) {
            ev = WalkEvent{};
            ev.type = WalkEvent::HitVertex;
            ev.c = s;
            return visit(ev) ? s : kNone;
        }
        if (o > 0) {
            ej = corner(t, L); // exit through (s, R), opposite L
            L = s;
        } else {
            ej = corner(t, R); // exit through (L, s), opposite R
            R = s;
        }
    }
}

} // namespace scanpath::features
