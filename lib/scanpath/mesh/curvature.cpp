#include "scanpath/mesh/curvature.hpp"

#include "scanpath/mesh/triangle_distance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace scanpath::mesh {

namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;
constexpr std::size_t kMaxTripleSearch = 40;

V3 unit(V3 a) {
    const double n = norm(a);
    return n > 0 ? (1.0 / n) * a : V3{};
}

// a·u_i > 0 for all i (strictly, relative margin)?
bool separates(V3 a, const std::vector<V3>& u) {
    if (!(norm(a) > 0))
        return false;
    for (const V3& x : u)
        if (!(dot(a, x) > 1e-12))
            return false;
    return true;
}

double cross2(const std::array<double, 2>& o, const std::array<double, 2>& a,
              const std::array<double, 2>& b) {
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

// Sum of the angles between consecutive extreme rays of the pointed cone spanned by u (unit
// vectors), a strictly inside the dual cone.
double hull_cone_angle_sum(V3 a, const std::vector<V3>& u) {
    a = unit(a);
    // Orthonormal basis e1, e2 ⟂ a.
    const V3 helper = std::fabs(a.x) < 0.6   ? V3{1, 0, 0}
                      : std::fabs(a.y) < 0.6 ? V3{0, 1, 0}
                                             : V3{0, 0, 1};
    const V3 e1 = unit(cross(a, helper));
    const V3 e2 = cross(a, e1);
    struct P {
        std::array<double, 2> q;
        std::size_t i;
    };
    std::vector<P> pts;
    pts.reserve(u.size());
    for (std::size_t i = 0; i < u.size(); ++i) {
        const double s = dot(a, u[i]);
        pts.push_back({{dot(e1, u[i]) / s, dot(e2, u[i]) / s}, i});
    }
    std::sort(pts.begin(), pts.end(),
              [](const P& p, const P& q) { return p.q < q.q || (p.q == q.q && p.i < q.i); });
    // Andrew's monotone chain, collinear points dropped.
    std::vector<P> h(2 * pts.size() + 1);
    std::size_t k = 0;
    for (const P& p : pts) {
        while (k >= 2 && cross2(h[k - 2].q, h[k - 1].q, p.q) <= 0)
            --k;
        h[k++] = p;
    }
    for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
        const P& p = pts[i];
        while (k >= t && cross2(h[k - 2].q, h[k - 1].q, p.q) <= 0)
            --k;
        h[k++] = p;
    }
    const std::size_t m = k > 1 ? k - 1 : k; // last point repeats the first
    if (m == 0)
        return 0;
    if (m == 1)
        return 0;
    if (m == 2)
        return 2 * angle_between(u[h[0].i], u[h[1].i]);
    double sum = 0;
    for (std::size_t j = 0; j < m; ++j)
        sum += angle_between(u[h[j].i], u[h[(j + 1) % m].i]);
    return sum;
}

} // namespace

StarCurvature star_curvature(V3 v, const std::vector<V3>& ring, double angle_sum) {
    StarCurvature r;
    r.k = kTwoPi - angle_sum;
    std::vector<V3> u;
    u.reserve(ring.size());
    for (const V3& n : ring) {
        const V3 d = unit(n - v);
        if (norm(d) > 0)
            u.push_back(d);
    }
    // Candidate directions: ∓ the ring's mean direction and the cone's normal-ish axes.
    V3 normal{};
    for (std::size_t i = 0; i < u.size(); ++i)
        normal = normal + u[i];
    V3 a{};
    bool found = false;
    if (separates(normal, u)) {
        a = normal;
        found = true;
    }
    if (!found && u.size() <= kMaxTripleSearch) {
        // Exact minimum-norm point of conv{u_i}: the nearest point to the origin over all
        // triangles (u_i, u_j, u_k), segments and points; valid when it separates.
        double best = std::numeric_limits<double>::infinity();
        V3 bp{};
        const std::size_t n = u.size();
        const V3 o{};
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = i; j < n; ++j)
                for (std::size_t k = j; k < n; ++k) {
                    const V3 c = closest_point_on_triangle(o, u[i], u[j], u[k]);
                    const double d2 = dot(c, c);
                    if (d2 < best) {
                        best = d2;
                        bp = c;
                    }
                }
        if (std::sqrt(best) > 1e-9 && separates(bp, u)) {
            a = bp;
            found = true;
        }
    } else if (!found) {
        r.gave_up = true;
    }
    if (found) {
        r.hull_vertex = true;
        r.k_plus = kTwoPi - hull_cone_angle_sum(a, u);
        if (r.k_plus < 0)
            r.k_plus = 0;
    }
    r.k_minus = r.k_plus - r.k;
    if (r.k_minus < 0)
        r.k_minus = 0; // rounding only: K⁺ ≥ K by construction
    r.tac = r.k_plus + r.k_minus;
    return r;
}

std::vector<unsigned char> interior_vertices(const MeshData& mesh, const EdgeTable& et) {
    const std::size_t nv = mesh.vertices.size();
    std::vector<unsigned char> ok(nv, 0);
    std::vector<std::uint32_t> nfaces(nv, 0), nedges(nv, 0);
    std::vector<unsigned char> bad(nv, 0);
    for (const auto& f : mesh.faces)
        if (!has_repeated_index(f))
            for (auto v : f)
                ++nfaces[v];
    for (std::size_t e = 0; e < et.edges.size(); ++e) {
        const auto [a, b] = et.edges[e];
        ++nedges[a];
        ++nedges[b];
        if (et.face_count[e] != 2 || et.forward[e] != 1) {
            bad[a] = 1;
            bad[b] = 1;
        }
    }
    // With every incident edge shared by exactly two faces, the incident faces form closed
    // fans; one fan iff #faces == #edges at v and the fan walk covers all faces. Two fans
    // sharing v (a pinched vertex) have #faces == #edges too, so walk to be sure.
    std::vector<std::uint32_t> start(nv + 1, 0);
    for (std::size_t v = 0; v < nv; ++v)
        start[v + 1] = start[v] + nfaces[v];
    std::vector<std::uint32_t> inc(start[nv]);
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t fi = 0; fi < mesh.faces.size(); ++fi) {
        const auto& f = mesh.faces[fi];
        if (has_repeated_index(f))
            continue;
        for (auto v : f)
            inc[fill[v]++] = static_cast<std::uint32_t>(fi);
    }
    for (std::size_t v = 0; v < nv; ++v) {
        if (bad[v] || nfaces[v] < 3 || nfaces[v] != nedges[v])
            continue;
        // Walk around v: from face f, leave through its edge (v, next) to the other face.
        const std::uint32_t f0 = inc[start[v]];
        std::uint32_t f = f0;
        std::uint32_t steps = 0;
        do {
            const auto& t = mesh.faces[f];
            const int k = t[0] == v ? 0 : t[1] == v ? 1 : 2;
            const std::uint32_t w = t[static_cast<std::size_t>((k + 2) % 3)]; // previous corner
            const std::size_t e = et.find(static_cast<std::uint32_t>(v), w);
            f = et.faces[e][0] == f ? et.faces[e][1] : et.faces[e][0];
            ++steps;
        } while (f != f0 && steps <= nfaces[v]);
        if (f == f0 && steps == nfaces[v])
            ok[v] = 1;
    }
    return ok;
}

TacResult mesh_tac(const MeshData& mesh, const EdgeTable& et) {
    TacResult r;
    const auto interior = interior_vertices(mesh, et);
    const std::size_t nv = mesh.vertices.size();
    std::vector<double> angle(nv, 0.0);
    for (const auto& f : mesh.faces) {
        if (has_repeated_index(f))
            continue;
        for (int k = 0; k < 3; ++k) {
            const auto v = f[static_cast<std::size_t>(k)];
            if (!interior[v])
                continue;
            const V3 p = v3(mesh.vertices[v]);
            const V3 b = v3(mesh.vertices[f[static_cast<std::size_t>((k + 1) % 3)]]);
            const V3 c = v3(mesh.vertices[f[static_cast<std::size_t>((k + 2) % 3)]]);
            angle[v] += angle_between(b - p, c - p);
        }
    }
    // Ring of each interior vertex from the edge table (each neighbour once), as CSR.
    std::vector<std::uint32_t> rs(nv + 1, 0);
    for (const auto& e : et.edges) {
        rs[e[0] + 1] += interior[e[0]];
        rs[e[1] + 1] += interior[e[1]];
    }
    for (std::size_t v = 0; v < nv; ++v)
        rs[v + 1] += rs[v];
    std::vector<std::uint32_t> ring(rs[nv]), fill(rs.begin(), rs.end() - 1);
    for (const auto& e : et.edges) {
        if (interior[e[0]])
            ring[fill[e[0]]++] = e[1];
        if (interior[e[1]])
            ring[fill[e[1]]++] = e[0];
    }
    std::vector<V3> pts;
    for (std::size_t v = 0; v < nv; ++v) {
        if (!interior[v])
            continue;
        pts.clear();
        for (std::uint32_t k = rs[v]; k < rs[v + 1]; ++k)
            pts.push_back(v3(mesh.vertices[ring[k]]));
        const StarCurvature s = star_curvature(v3(mesh.vertices[v]), pts, angle[v]);
        ++r.interior_vertices;
        r.total += s.tac;
        r.k_plus += s.k_plus;
        r.k_minus += s.k_minus;
        r.hull_vertices += s.hull_vertex ? 1u : 0u;
        r.gave_up += s.gave_up ? 1u : 0u;
    }
    return r;
}

AbnResult abn_energy(const MeshData& mesh, const EdgeTable& et) {
    AbnResult r;
    std::vector<unsigned char> tagged(et.edges.size(), 0);
    for (const auto& e : mesh.edges) {
        if (e.kind != EdgeKind::Path && e.kind != EdgeKind::Inf && e.kind != EdgeKind::Feature)
            continue;
        const std::size_t i = et.find(e.a, e.b);
        if (i < et.edges.size())
            tagged[i] = 1;
    }
    auto normal = [&](std::uint32_t fi) {
        const auto& f = mesh.faces[fi];
        const V3 a = v3(mesh.vertices[f[0]]), b = v3(mesh.vertices[f[1]]),
                 c = v3(mesh.vertices[f[2]]);
        return cross(b - a, c - a);
    };
    for (std::size_t e = 0; e < et.edges.size(); ++e) {
        if (et.face_count[e] != 2)
            continue;
        const V3 n1 = normal(et.faces[e][0]), n2 = normal(et.faces[e][1]);
        const double ang = norm(n1) > 0 && norm(n2) > 0 ? angle_between(n1, n2) : 0.0;
        ++r.interior_edges;
        r.total += ang;
        if (!tagged[e]) {
            ++r.untagged_edges;
            r.untagged += ang;
        }
    }
    return r;
}

} // namespace scanpath::mesh
