#include "scanpath/features/editable_triangulation.hpp"

#include "scanpath/core/errors.hpp"
#include "scanpath/core/parallel.hpp"
#include "scanpath/geom/predicates.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <tuple>

namespace scanpath::features {

using detail::nxt;
using detail::orient_xy;
using detail::prv;

namespace {

std::string edge_name(EdgeKind k) {
    switch (k) {
    case EdgeKind::Path:
        return "path";
    case EdgeKind::Inf:
        return "∞";
    case EdgeKind::Feature:
        return "feature";
    case EdgeKind::Boundary:
        return "boundary";
    default:
        return "free";
    }
}

} // namespace

void EditableTriangulation::match_halfedges(std::size_t nv, std::size_t nt) {
    // Match half-edges: key (min, max), then direction. Bucket by lo = min (counting sort),
    // each entry (hi << 32 | 3t + i), each small bucket sorted: the order of a full sort by
    // (lo, hi, t, i), in O(n) plus tiny sorts, 8 bytes per half-edge.
    SCANPATH_ASSERT(nt < 0x55555555u, "too many triangles");
    std::vector<std::uint32_t> first(nv + 1, 0);
    for (std::uint32_t t = 0; t < nt; ++t)
        for (int i = 0; i < 3; ++i)
            ++first[std::min(tv_[t][nxt(i)], tv_[t][prv(i)]) + 1];
    for (std::size_t v = 0; v < nv; ++v)
        first[v + 1] += first[v];
    std::vector<std::uint64_t> hes(nt * 3);
    {
        std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
        for (std::uint32_t t = 0; t < nt; ++t)
            for (int i = 0; i < 3; ++i) {
                const std::uint32_t a = tv_[t][nxt(i)], b = tv_[t][prv(i)];
                hes[fill[std::min(a, b)]++] =
                    (static_cast<std::uint64_t>(std::max(a, b)) << 32) | (3u * t + i);
            }
    }
    for (std::uint32_t lo = 0; lo < nv; ++lo) {
        const std::size_t e0 = first[lo], e1 = first[lo + 1];
        if (e1 - e0 > 1)
            std::sort(hes.begin() + e0, hes.begin() + e1);
        auto hi_of = [&](std::size_t k) { return static_cast<std::uint32_t>(hes[k] >> 32); };
        auto t_of = [&](std::size_t k) { return static_cast<std::uint32_t>(hes[k]) / 3; };
        auto i_of = [&](std::size_t k) {
            return static_cast<int>(static_cast<std::uint32_t>(hes[k]) % 3);
        };
        // a → b with a = lo
        auto fwd = [&](std::size_t k) { return tv_[t_of(k)][nxt(i_of(k))] == lo; };
        for (std::size_t k = e0; k < e1;) {
            std::size_t e = k + 1;
            while (e < e1 && hi_of(e) == hi_of(k))
                ++e;
            if (e - k > 2)
                throw InputError("", 0,
                                 "edge " + std::to_string(lo) + "-" + std::to_string(hi_of(k)) +
                                     " has more than two faces (not a manifold triangulation)");
            if (e - k == 2) {
                if (fwd(k) == fwd(k + 1))
                    throw InputError("", 0,
                                     "faces " + std::to_string(t_of(k)) + " and " +
                                         std::to_string(t_of(k + 1)) +
                                         " are inconsistently oriented (edge " +
                                         std::to_string(lo) + "-" + std::to_string(hi_of(k)) + ")");
                tn_[t_of(k)][i_of(k)] = t_of(k + 1);
                tn_[t_of(k + 1)][i_of(k + 1)] = t_of(k);
            }
            k = e;
        }
    }
}

EditableTriangulation::EditableTriangulation(const MeshData& m) : header_(m.header) {
    // Headroom for the vertices and triangles that edge splits add, so that the first Steiner
    // points do not copy every array (capacity only: untouched pages cost nothing).
    const std::size_t nv = m.vertices.size();
    const std::size_t nt = m.faces.size();
    pts_.reserve(nv + nv / 8 + 16);
    xy_.reserve(nv + nv / 8 + 16);
    vt_.reserve(nv + nv / 8 + 16);
    tv_.reserve(nt + nt / 8 + 32);
    tn_.reserve(nt + nt / 8 + 32);
    tk_.reserve(nt + nt / 8 + 32);
    pts_.assign(m.vertices.begin(), m.vertices.end());
    if (nv) {
        ox_ = pts_[0].x;
        oy_ = pts_[0].y;
    }
    xy_.resize(nv);
    for (std::size_t v = 0; v < nv; ++v)
        xy_[v] = {pts_[v].x - ox_, pts_[v].y - oy_};
    tv_.resize(nt);
    tn_.assign(nt, {kNone, kNone, kNone});
    tk_.assign(nt, {EdgeKind::Other, EdgeKind::Other, EdgeKind::Other});
    vt_.assign(nv, kNone);
    std::vector<std::uint32_t> deg(nv, 0);
    for (std::size_t t = 0; t < nt; ++t) {
        const auto& f = m.faces[t];
        for (int q = 0; q < 3; ++q)
            if (f[q] >= nv)
                throw InputError("", 0, "face " + std::to_string(t) + ": vertex out of range");
        if (f[0] == f[1] || f[1] == f[2] || f[0] == f[2])
            throw InputError("", 0, "face " + std::to_string(t) + " repeats a vertex");
        tv_[t] = f;
        for (int q = 0; q < 3; ++q) {
            vt_[f[q]] = static_cast<std::uint32_t>(t);
            ++deg[f[q]];
        }
    }
    // The orientation of every face (the first bad one is the error, as in a loop over the
    // faces before anything else) side by side with the half-edge matching (topology only).
    run_side_by_side(
        [&] {
            for (std::size_t t = 0; t < nt; ++t)
                if (orient(tv_[t][0], tv_[t][1], tv_[t][2]) <= 0)
                    throw InputError("", 0,
                                     "face " + std::to_string(t) +
                                         " is not counter-clockwise in x-y (the mesh must be a "
                                         "height field triangulation seen from +z)");
        },
        [&] { match_halfedges(nv, nt); });
    // One fan per vertex.
    for (std::uint32_t v = 0; v < nv; ++v)
        if (vt_[v] != kNone && fan_size(v) != deg[v])
            throw InputError("", 0,
                             "vertex " + std::to_string(v) +
                                 " is non-manifold (its triangles form more than one fan)");
    for (const auto& e : m.edges) {
        if (e.kind == EdgeKind::Other)
            continue;
        if (e.a == e.b || !set_kind(e.a, e.b, e.kind))
            loose_.push_back(e);
    }
}

void EditableTriangulation::canonical_faces(MeshData& m, std::size_t nv) const {
    // Canonical faces sorted: bucket by the first (smallest) vertex, then sort each bucket.
    std::vector<std::uint32_t> first(nv + 1, 0);
    auto rotated = [](const std::array<std::uint32_t, 3>& f) {
        int k = 0;
        if (f[1] < f[k])
            k = 1;
        if (f[2] < f[k])
            k = 2;
        return std::array<std::uint32_t, 3>{f[k], f[nxt(k)], f[prv(k)]};
    };
    for (const auto& f : tv_)
        ++first[std::min({f[0], f[1], f[2]}) + 1];
    for (std::size_t v = 0; v < nv; ++v)
        first[v + 1] += first[v];
    m.faces.resize(tv_.size());
    {
        std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
        for (const auto& f : tv_) {
            const auto r = rotated(f);
            m.faces[fill[r[0]]++] = r;
        }
    }
    for (std::size_t v = 0; v < nv; ++v)
        if (first[v + 1] - first[v] > 1)
            std::sort(m.faces.begin() + first[v], m.faces.begin() + first[v + 1]);
}

void EditableTriangulation::tagged_edges(MeshData& m, std::size_t nv) const {
    // Tagged edges (a < b, kind), sorted the same way.
    using ETuple = std::tuple<std::uint32_t, std::uint32_t, std::uint8_t>;
    std::vector<std::uint32_t> first(nv + 1, 0);
    std::size_t ne = loose_.size();
    for (std::uint32_t t = 0; t < tv_.size(); ++t)
        for (int i = 0; i < 3; ++i)
            if (tk_[t][i] != EdgeKind::Other) {
                ++first[std::min(tv_[t][nxt(i)], tv_[t][prv(i)]) + 1];
                ++ne;
            }
    for (const auto& e : loose_)
        ++first[std::min(e.a, e.b) + 1];
    for (std::size_t v = 0; v < nv; ++v)
        first[v + 1] += first[v];
    std::vector<ETuple> es(ne);
    {
        std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
        for (std::uint32_t t = 0; t < tv_.size(); ++t)
            for (int i = 0; i < 3; ++i) {
                if (tk_[t][i] == EdgeKind::Other)
                    continue;
                const std::uint32_t a = tv_[t][nxt(i)], b = tv_[t][prv(i)];
                const std::uint32_t lo = std::min(a, b);
                es[fill[lo]++] = ETuple(lo, std::max(a, b), static_cast<std::uint8_t>(tk_[t][i]));
            }
        for (const auto& e : loose_) {
            const std::uint32_t lo = std::min(e.a, e.b);
            es[fill[lo]++] = ETuple(lo, std::max(e.a, e.b), static_cast<std::uint8_t>(e.kind));
        }
    }
    for (std::size_t v = 0; v < nv; ++v)
        if (first[v + 1] - first[v] > 1)
            std::sort(es.begin() + first[v], es.begin() + first[v + 1]);
    m.edges.reserve(es.size());
    for (std::size_t k = 0; k < es.size(); ++k) {
        if (k && std::get<0>(es[k]) == std::get<0>(es[k - 1]) &&
            std::get<1>(es[k]) == std::get<1>(es[k - 1]))
            continue;
        m.edges.push_back(
            {std::get<0>(es[k]), std::get<1>(es[k]), static_cast<EdgeKind>(std::get<2>(es[k]))});
    }
}

MeshData EditableTriangulation::to_mesh() const {
    MeshData m;
    m.header = header_;
    m.vertices = pts_;
    const std::size_t nv = pts_.size();
    // The faces and the tagged edges side by side (they share nothing but the input).
    run_side_by_side([&] { canonical_faces(m, nv); }, [&] { tagged_edges(m, nv); });
    return m;
}

int EditableTriangulation::orient(std::uint32_t a, std::uint32_t b, std::uint32_t c) const {
    return orient_xy(xy_[a], xy_[b], xy_[c]);
}

std::vector<std::uint32_t> EditableTriangulation::star(std::uint32_t v) const {
    std::vector<std::uint32_t> out;
    for_each_star(v, [&](std::uint32_t t) { out.push_back(t); });
    return out;
}

std::size_t EditableTriangulation::fan_size(std::uint32_t v) const {
    std::size_t n = 0;
    for_each_star(v, [&](std::uint32_t) { ++n; });
    return n;
}

HalfEdge EditableTriangulation::find_halfedge(std::uint32_t a, std::uint32_t b) const {
    if (a >= vt_.size() || b >= vt_.size() || vt_[a] == kNone)
        return {};
    // Rotate ccw around a from its triangle, then cw when a hull gap stops us (no allocation).
    const std::uint32_t t0 = vt_[a];
    std::uint32_t t = t0;
    for (std::size_t guard = 0; guard <= tv_.size(); ++guard) {
        const int j = corner(t, a);
        if (tv_[t][nxt(j)] == b)
            return {t, prv(j)};
        t = tn_[t][nxt(j)];
        if (t == t0)
            return {};
        if (t == kNone)
            break;
    }
    t = t0;
    for (std::size_t guard = 0; guard <= tv_.size(); ++guard) {
        const int j = corner(t, a);
        t = tn_[t][prv(j)];
        if (t == kNone || t == t0)
            return {};
        const int k = corner(t, a);
        if (tv_[t][nxt(k)] == b)
            return {t, prv(k)};
    }
    return {};
}

bool EditableTriangulation::has_edge(std::uint32_t a, std::uint32_t b) const {
    return find_halfedge(a, b).valid() || find_halfedge(b, a).valid();
}

EdgeKind EditableTriangulation::kind(std::uint32_t a, std::uint32_t b) const {
    HalfEdge h = find_halfedge(a, b);
    if (!h.valid())
        h = find_halfedge(b, a);
    return h.valid() ? tk_[h.t][h.i] : EdgeKind::Other;
}

bool EditableTriangulation::set_kind(std::uint32_t a, std::uint32_t b, EdgeKind k) {
    HalfEdge h = find_halfedge(a, b);
    if (!h.valid())
        h = find_halfedge(b, a);
    if (!h.valid())
        return false;
    tk_[h.t][h.i] = k;
    relink(h.t, h.i);
    return true;
}

void EditableTriangulation::set_tri(std::uint32_t t, std::array<std::uint32_t, 3> v,
                                    std::array<std::uint32_t, 3> n, std::array<EdgeKind, 3> k) {
    if (t >= tv_.size()) {
        tv_.resize(t + 1);
        tn_.resize(t + 1);
        tk_.resize(t + 1);
    }
    tv_[t] = v;
    tn_[t] = n;
    tk_[t] = k;
    for (int i = 0; i < 3; ++i)
        vt_[v[i]] = t;
}

void EditableTriangulation::relink(std::uint32_t t, int i) {
    const std::uint32_t nb = tn_[t][i];
    if (nb == kNone)
        return;
    const std::uint32_t x = tv_[t][nxt(i)], y = tv_[t][prv(i)];
    for (int k = 0; k < 3; ++k)
        if (tv_[nb][nxt(k)] == y && tv_[nb][prv(k)] == x) {
            tn_[nb][k] = t;
            tk_[nb][k] = tk_[t][i];
            return;
        }
    SCANPATH_ASSERT(false, "relink: neighbour lacks the shared edge");
}

bool EditableTriangulation::flippable(HalfEdge h) const {
    const std::uint32_t u = tn_[h.t][h.i];
    if (u == kNone)
        return false;
    const std::uint32_t a = edge_from(h), b = edge_to(h), c = tv_[h.t][h.i];
    const int k = corner(u, a);
    const std::uint32_t d = tv_[u][nxt(k)]; // u = (d, b, a) rotated: apex after a
    const int s1 = orient(c, d, a), s2 = orient(c, d, b);
    return s1 != 0 && s2 != 0 && s1 != s2;
}

bool EditableTriangulation::flip(HalfEdge h) {
    if (!flippable(h))
        return false;
    const std::uint32_t t = h.t, u = tn_[t][h.i];
    const int i = h.i;
    const std::uint32_t c = tv_[t][i], a = tv_[t][nxt(i)], b = tv_[t][prv(i)];
    const int ka = corner(u, a);
    const int kd = nxt(ka);
    const std::uint32_t d = tv_[u][kd];
    // t = (c, a, b): N_bc opposite a, N_ca opposite b.
    const std::uint32_t n_bc = tn_[t][nxt(i)], n_ca = tn_[t][prv(i)];
    const EdgeKind k_bc = tk_[t][nxt(i)], k_ca = tk_[t][prv(i)];
    // u = (d, b, a): N_ad opposite b, N_db opposite a.
    const int kb = prv(ka);
    (void)kb;
    const std::uint32_t n_ad = tn_[u][corner(u, b)], n_db = tn_[u][ka];
    const EdgeKind k_ad = tk_[u][corner(u, b)], k_db = tk_[u][ka];
    // t' = (c, a, d), u' = (d, b, c).
    set_tri(t, {c, a, d}, {n_ad, u, n_ca}, {k_ad, EdgeKind::Other, k_ca});
    set_tri(u, {d, b, c}, {n_bc, t, n_db}, {k_bc, EdgeKind::Other, k_db});
    for (int q = 0; q < 3; ++q) {
        relink(t, q);
        relink(u, q);
    }
    return true;
}

std::uint32_t EditableTriangulation::split_edge(std::uint32_t a, std::uint32_t b,
                                                const PathPoint& p) {
    HalfEdge h = find_halfedge(a, b);
    if (!h.valid()) {
        h = find_halfedge(b, a);
        if (!h.valid())
            return kNone;
        std::swap(a, b);
    }
    const std::uint32_t t = h.t, u = tn_[t][h.i];
    const int i = h.i;
    const std::uint32_t c = tv_[t][i];
    const std::array<double, 2> s = to_local(p.x, p.y);
    if (orient_xy(xy_[c], xy_[a], s) <= 0 || orient_xy(xy_[c], s, xy_[b]) <= 0)
        return kNone;
    std::uint32_t d = kNone;
    if (u != kNone) {
        d = tv_[u][nxt(corner(u, a))];
        if (orient_xy(xy_[d], xy_[b], s) <= 0 || orient_xy(xy_[d], s, xy_[a]) <= 0)
            return kNone;
    }
    const EdgeKind k_ab = tk_[t][i];
    const std::uint32_t n_bc = tn_[t][nxt(i)], n_ca = tn_[t][prv(i)];
    const EdgeKind k_bc = tk_[t][nxt(i)], k_ca = tk_[t][prv(i)];
    const std::uint32_t sv = static_cast<std::uint32_t>(pts_.size());
    pts_.push_back(p);
    xy_.push_back(s);
    vt_.push_back(kNone);
    const std::uint32_t t2 = static_cast<std::uint32_t>(tv_.size());
    const std::uint32_t u2 = u == kNone ? kNone : t2 + 1;
    const std::uint32_t u1 = u;
    if (u == kNone) {
        set_tri(t, {c, a, sv}, {kNone, t2, n_ca}, {k_ab, EdgeKind::Other, k_ca});
        set_tri(t2, {c, sv, b}, {kNone, n_bc, t}, {k_ab, k_bc, EdgeKind::Other});
        for (int q = 0; q < 3; ++q) {
            relink(t, q);
            relink(t2, q);
        }
        return sv;
    }
    const int ka = corner(u, a), kb = corner(u, b);
    const std::uint32_t n_db = tn_[u][ka], n_ad = tn_[u][kb];
    const EdgeKind k_db = tk_[u][ka], k_ad = tk_[u][kb];
    set_tri(t, {c, a, sv}, {u2, t2, n_ca}, {k_ab, EdgeKind::Other, k_ca});
    set_tri(t2, {c, sv, b}, {u1, n_bc, t}, {k_ab, k_bc, EdgeKind::Other});
    set_tri(u1, {d, b, sv}, {t2, u2, n_db}, {k_ab, EdgeKind::Other, k_db});
    set_tri(u2, {d, sv, a}, {t, n_ad, u1}, {k_ab, k_ad, EdgeKind::Other});
    for (int q = 0; q < 3; ++q) {
        relink(t, q);
        relink(t2, q);
        relink(u1, q);
        relink(u2, q);
    }
    return sv;
}

std::uint32_t EditableTriangulation::locate(std::uint32_t a, std::array<double, 2> q) const {
    std::uint32_t found = kNone;
    walk(a, kNone, q, [&](const WalkEvent& e) {
        if (e.type == WalkEvent::EndInside)
            found = e.t;
        return true;
    });
    return found;
}

bool EditableTriangulation::height_at(std::uint32_t a, std::array<double, 2> q, double& z,
                                      std::uint32_t* tri) const {
    const std::uint32_t t = locate(a, q);
    if (tri)
        *tri = t;
    if (t == kNone)
        return false;
    const auto& f = tv_[t];
    const auto &A = xy_[f[0]], &B = xy_[f[1]], &C = xy_[f[2]];
    const double det = (B[0] - A[0]) * (C[1] - A[1]) - (B[1] - A[1]) * (C[0] - A[0]);
    if (det == 0) {
        z = pts_[f[0]].z;
        return true;
    }
    const double l1 = ((q[0] - A[0]) * (C[1] - A[1]) - (q[1] - A[1]) * (C[0] - A[0])) / det;
    const double l2 = ((B[0] - A[0]) * (q[1] - A[1]) - (B[1] - A[1]) * (q[0] - A[0])) / det;
    z = pts_[f[0]].z + l1 * (pts_[f[1]].z - pts_[f[0]].z) + l2 * (pts_[f[2]].z - pts_[f[0]].z);
    return true;
}

bool EditableTriangulation::crosses(std::uint32_t a, std::uint32_t b, std::uint32_t u,
                                    std::uint32_t v) const {
    if (a == u || a == v || b == u || b == v)
        return false;
    const int o1 = orient(a, b, u), o2 = orient(a, b, v);
    if (o1 == 0 || o2 == 0 || o1 == o2)
        return false;
    const int o3 = orient(u, v, a), o4 = orient(u, v, b);
    return o3 != 0 && o4 != 0 && o3 != o4;
}

bool EditableTriangulation::flip_in(std::uint32_t a, std::uint32_t b,
                                    std::vector<std::array<std::uint32_t, 2>> crossed,
                                    InsertResult& res,
                                    std::vector<std::array<std::uint32_t, 2>>& fresh) {
    // [A] §5.3: flip a flipable edge (its new diagonal no longer crosses a–b) when there is
    // one, else a forceable one (convex, still crossing); never an unforceable (concave) one.
    const std::size_t n = crossed.size();
    const std::size_t cap = 20 * (n + 1) * (n + 1) + 1000;
    std::size_t iter = 0;
    while (!crossed.empty()) {
        if (++iter > cap) {
            res.why = "edge flipping did not converge";
            return false;
        }
        std::size_t pick = crossed.size(), pick_force = crossed.size();
        std::uint32_t w1 = kNone, w2 = kNone;
        for (std::size_t k = 0; k < crossed.size(); ++k) {
            HalfEdge h = find_halfedge(crossed[k][0], crossed[k][1]);
            if (!h.valid())
                h = find_halfedge(crossed[k][1], crossed[k][0]);
            SCANPATH_ASSERT(h.valid(), "insert: crossed edge vanished");
            if (!flippable(h))
                continue;
            const std::uint32_t c = tv_[h.t][h.i];
            const std::uint32_t u = tn_[h.t][h.i];
            const std::uint32_t d = tv_[u][nxt(corner(u, edge_from(h)))];
            if (!crosses(a, b, c, d)) {
                pick = k;
                w1 = c;
                w2 = d;
                break;
            }
            if (pick_force == crossed.size())
                pick_force = k;
        }
        if (pick == crossed.size())
            pick = pick_force;
        if (pick == crossed.size()) {
            res.why = "no flippable edge left";
            return false;
        }
        HalfEdge h = find_halfedge(crossed[pick][0], crossed[pick][1]);
        if (!h.valid())
            h = find_halfedge(crossed[pick][1], crossed[pick][0]);
        const std::uint32_t c = tv_[h.t][h.i];
        const std::uint32_t u = tn_[h.t][h.i];
        const std::uint32_t d = tv_[u][nxt(corner(u, edge_from(h)))];
        SCANPATH_ASSERT(flip(h), "insert: flip failed");
        ++res.flips;
        crossed.erase(crossed.begin() + static_cast<std::ptrdiff_t>(pick));
        if (crosses(a, b, c, d))
            crossed.push_back({c, d});
        else
            fresh.push_back({c, d});
        (void)w1;
        (void)w2;
    }
    return true;
}

namespace {

// What the walk from cur towards tgt met first: a constrained edge it crosses (cu–cv, its
// kind), a vertex on the segment, or the hull; the unconstrained edges crossed before.
struct SegmentWalk {
    std::vector<std::array<std::uint32_t, 2>> crossed;
    std::uint32_t hitv = kNone, cu = kNone, cv = kNone;
    EdgeKind ck = EdgeKind::Other;
    bool left = false;
};
SegmentWalk walk_segment(const EditableTriangulation& t, std::uint32_t cur, std::uint32_t tgt) {
    SegmentWalk w;
    t.walk(cur, tgt, {}, [&](const WalkEvent& e) {
        switch (e.type) {
        case WalkEvent::CrossEdge:
            if (is_constrained(e.kind)) {
                w.cu = e.u;
                w.cv = e.v;
                w.ck = e.kind;
                return false;
            }
            w.crossed.push_back({e.u, e.v});
            return true;
        case WalkEvent::HitVertex:
            w.hitv = e.c;
            return false;
        case WalkEvent::LeftHull:
            w.left = true;
            return false;
        default:
            return true;
        }
    });
    return w;
}

// The Steiner point where cur–tgt crosses the path edge cu–cv (x–y), its z from the path edge;
// mu: where along cu–cv (clamped to [0, 1]).
PathPoint crossing_point(const EditableTriangulation& t, std::uint32_t cur, std::uint32_t tgt,
                         std::uint32_t cu, std::uint32_t cv, double& mu) {
    const auto &A = t.xy(cur), &B = t.xy(tgt), &U = t.xy(cu), &V = t.xy(cv);
    const double rx = B[0] - A[0], ry = B[1] - A[1];
    const double sx = V[0] - U[0], sy = V[1] - U[1];
    const double den = rx * sy - ry * sx;
    mu = den != 0 ? ((U[0] - A[0]) * ry - (U[1] - A[1]) * rx) / den : 0.5;
    mu = std::clamp(mu, 0.0, 1.0);
    const PathPoint &pu = t.point(cu), &pv = t.point(cv);
    PathPoint s;
    s.x = pu.x + mu * (pv.x - pu.x);
    s.y = pu.y + mu * (pv.y - pu.y);
    s.z = pu.z + mu * (pv.z - pu.z);
    s.steiner = true;
    return s;
}

} // namespace

EditableTriangulation::InsertResult
EditableTriangulation::insert_constraint(std::uint32_t a, std::uint32_t b, EdgeKind kind,
                                         bool restore_delaunay) {
    InsertResult res;
    if (a == b || a >= pts_.size() || b >= pts_.size()) {
        res.why = "bad end points";
        return res;
    }
    std::vector<std::uint32_t> targets{b};
    std::uint32_t cur = a;
    std::vector<std::array<std::uint32_t, 2>> fresh;
    const std::size_t cap = 64 + 4 * tv_.size();
    std::size_t iter = 0;
    auto tag = [&](std::uint32_t u, std::uint32_t v) {
        const EdgeKind k = this->kind(u, v);
        if (k == EdgeKind::Other || k == EdgeKind::Path || k == EdgeKind::Feature)
            set_kind(u, v, kind);
        res.pieces.push_back({u, v});
    };
    while (!targets.empty()) {
        if (++iter > cap) {
            res.why = "insertion did not converge";
            break;
        }
        const std::uint32_t tgt = targets.back();
        if (cur == tgt) {
            targets.pop_back();
            continue;
        }
        if (has_edge(cur, tgt)) {
            tag(cur, tgt);
            cur = tgt;
            targets.pop_back();
            continue;
        }
        const SegmentWalk w = walk_segment(*this, cur, tgt);
        if (w.left) {
            res.why = "the segment leaves the triangulation";
            break;
        }
        if (w.cu != kNone) {
            if (w.ck != EdgeKind::Path) {
                res.why = "the segment crosses a " + edge_name(w.ck) + " edge";
                break;
            }
            double mu = 0;
            const PathPoint s = crossing_point(*this, cur, tgt, w.cu, w.cv, mu);
            const std::uint32_t sv = split_edge(w.cu, w.cv, s);
            if (sv == kNone) {
                // Degenerate crossing next to an end of the path edge: go through that end.
                targets.push_back(mu < 0.5 ? w.cu : w.cv);
            } else {
                ++res.steiner;
                targets.push_back(sv);
            }
            continue;
        }
        if (w.hitv == kNone) {
            res.why = "walk ended unexpectedly";
            break;
        }
        if (w.hitv != tgt) {
            targets.push_back(w.hitv);
            continue;
        }
        if (!flip_in(cur, tgt, w.crossed, res, fresh))
            break;
        tag(cur, tgt);
        cur = tgt;
        targets.pop_back();
    }
    res.ok = targets.empty() && res.why.empty();
    if (restore_delaunay && !fresh.empty())
        lawson(fresh, false, nullptr);
    return res;
}

void EditableTriangulation::lawson(std::vector<std::array<std::uint32_t, 2>> queue,
                                   bool ignore_constraints, std::size_t* flips) {
    std::deque<std::array<std::uint32_t, 2>> q(queue.begin(), queue.end());
    std::size_t iter = 0;
    const std::size_t cap = 1000 + 200 * (tv_.size() + q.size());
    while (!q.empty()) {
        SCANPATH_ASSERT(++iter < cap, "Lawson flips did not converge");
        const auto e = q.front();
        q.pop_front();
        HalfEdge h = find_halfedge(e[0], e[1]);
        if (!h.valid())
            h = find_halfedge(e[1], e[0]);
        if (!h.valid())
            continue;
        if (!ignore_constraints && is_constrained(tk_[h.t][h.i]))
            continue;
        const std::uint32_t u = tn_[h.t][h.i];
        if (u == kNone)
            continue;
        const auto& f = tv_[h.t];
        const std::uint32_t a = edge_from(h), b = edge_to(h), c = tv_[h.t][h.i];
        const std::uint32_t d = tv_[u][nxt(corner(u, a))];
        const auto &A = xy_[f[0]], &B = xy_[f[1]], &C = xy_[f[2]], &D = xy_[d];
        if (geom::incircle(A[0], A[1], B[0], B[1], C[0], C[1], D[0], D[1]) <= 0)
            continue;
        if (!flip(h))
            continue;
        if (flips)
            ++*flips;
        q.push_back({c, a});
        q.push_back({a, d});
        q.push_back({d, b});
        q.push_back({b, c});
    }
}

std::uint32_t EditableTriangulation::insert_point(std::uint32_t near, const PathPoint& p) {
    const std::array<double, 2> s = to_local(p.x, p.y);
    const std::uint32_t t = locate(near, s);
    if (t == kNone)
        return kNone;
    const auto f = tv_[t];
    int on_edge = -1, zeros = 0;
    for (int i = 0; i < 3; ++i) { // edge i runs f[i+1] -> f[i+2]
        const int o = orient_xy(xy_[f[nxt(i)]], xy_[f[prv(i)]], s);
        if (o < 0)
            return kNone;
        if (o == 0) {
            on_edge = i;
            ++zeros;
        }
    }
    if (zeros >= 2)
        return kNone; // on a vertex
    std::uint32_t sv = kNone;
    if (zeros == 1) {
        sv = split_edge(f[nxt(on_edge)], f[prv(on_edge)], p);
        if (sv == kNone)
            return kNone;
    } else {
        sv = static_cast<std::uint32_t>(pts_.size());
        pts_.push_back(p);
        xy_.push_back(s);
        vt_.push_back(kNone);
        const auto n = tn_[t];
        const auto k = tk_[t];
        const auto t1 = static_cast<std::uint32_t>(tv_.size()), t2 = t1 + 1;
        const EdgeKind o = EdgeKind::Other;
        set_tri(t, {f[0], f[1], sv}, {t1, t2, n[2]}, {o, o, k[2]});
        set_tri(t1, {f[1], f[2], sv}, {t2, t, n[0]}, {o, o, k[0]});
        set_tri(t2, {f[2], f[0], sv}, {t, t1, n[1]}, {o, o, k[1]});
        relink(t, 2);
        relink(t1, 2);
        relink(t2, 2);
    }
    std::vector<std::array<std::uint32_t, 2>> q;
    for (std::uint32_t tt : star(sv)) {
        const auto& g = tv_[tt];
        const int j = corner(tt, sv);
        q.push_back({g[nxt(j)], g[prv(j)]});
    }
    lawson(std::move(q), false, nullptr);
    return sv;
}

std::size_t EditableTriangulation::make_delaunay(bool ignore_constraints) {
    std::vector<std::array<std::uint32_t, 2>> all;
    for (std::uint32_t t = 0; t < tv_.size(); ++t)
        for (int i = 0; i < 3; ++i)
            if (tn_[t][i] != kNone && tn_[t][i] > t)
                all.push_back({tv_[t][nxt(i)], tv_[t][prv(i)]});
    std::size_t flips = 0;
    if (ignore_constraints)
        for (auto& k : tk_)
            k = {EdgeKind::Other, EdgeKind::Other, EdgeKind::Other};
    lawson(all, ignore_constraints, &flips);
    return flips;
}

void EditableTriangulation::check() const {
    for (std::uint32_t t = 0; t < tv_.size(); ++t) {
        const auto& f = tv_[t];
        SCANPATH_ASSERT(orient(f[0], f[1], f[2]) > 0, "triangle " + std::to_string(t) + " not ccw");
        for (int i = 0; i < 3; ++i) {
            const std::uint32_t nb = tn_[t][i];
            if (nb == kNone)
                continue;
            const std::uint32_t x = f[nxt(i)], y = f[prv(i)];
            bool ok = false;
            for (int k = 0; k < 3; ++k)
                if (tv_[nb][nxt(k)] == y && tv_[nb][prv(k)] == x)
                    ok = tn_[nb][k] == t && tk_[nb][k] == tk_[t][i];
            SCANPATH_ASSERT(ok, "triangle " + std::to_string(t) + ": neighbour asymmetric");
        }
    }
    for (std::uint32_t v = 0; v < vt_.size(); ++v)
        if (vt_[v] != kNone)
            SCANPATH_ASSERT(corner(vt_[v], v) >= 0, "vertex triangle wrong");
}

} // namespace scanpath::features
