#include "scanpath/mesh/mesh_metrics.hpp"

#include <algorithm>
#include <array>
#include <numeric>

namespace scanpath::mesh {

double triangle_area(V3 a, V3 b, V3 c) {
    return 0.5 * norm(cross(b - a, c - a));
}

double mesh_area(const MeshData& m) {
    double s = 0;
    for (const auto& f : m.faces)
        s += triangle_area(v3(m.vertices[f[0]]), v3(m.vertices[f[1]]), v3(m.vertices[f[2]]));
    return s;
}

BoundingBox bounding_box(const MeshData& m) {
    BoundingBox b;
    for (const auto& p : m.vertices) {
        if (b.empty) {
            b.lo = b.hi = v3(p);
            b.empty = false;
            continue;
        }
        b.lo = {std::min(b.lo.x, p.x), std::min(b.lo.y, p.y), std::min(b.lo.z, p.z)};
        b.hi = {std::max(b.hi.x, p.x), std::max(b.hi.y, p.y), std::max(b.hi.z, p.z)};
    }
    return b;
}

BoundaryChains boundary_loops(const MeshData& m, const EdgeTable& et) {
    BoundaryChains r;
    // Directed boundary edges in their only face's direction: the walk keeps the mesh on
    // its left, so outer loops of a ccw mesh run counter-clockwise seen from +z.
    struct D {
        std::uint32_t from, to;
    };
    std::vector<D> d;
    for (std::size_t e = 0; e < et.edges.size(); ++e) {
        if (et.face_count[e] != 1)
            continue;
        const auto [a, b] = et.edges[e];
        const auto& f = m.faces[et.faces[e][0]];
        bool ab = false;
        for (int k = 0; k < 3; ++k)
            if (f[static_cast<std::size_t>(k)] == a &&
                f[static_cast<std::size_t>((k + 1) % 3)] == b)
                ab = true;
        d.push_back(ab ? D{a, b} : D{b, a});
    }
    r.boundary_edges = d.size();
    std::sort(d.begin(), d.end(), [](const D& p, const D& q) {
        return p.from < q.from || (p.from == q.from && p.to < q.to);
    });
    std::vector<unsigned char> used(d.size(), 0);
    auto first_out = [&](std::uint32_t v) {
        auto it = std::lower_bound(d.begin(), d.end(), v,
                                   [](const D& p, std::uint32_t x) { return p.from < x; });
        for (; it != d.end() && it->from == v; ++it)
            if (!used[static_cast<std::size_t>(it - d.begin())])
                return static_cast<std::size_t>(it - d.begin());
        return d.size();
    };
    // Count incoming to find starts of open chains first (vertices with more out than in).
    std::vector<std::uint32_t> verts;
    for (const auto& x : d) {
        verts.push_back(x.from);
        verts.push_back(x.to);
    }
    std::sort(verts.begin(), verts.end());
    verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
    auto idx = [&](std::uint32_t v) {
        return static_cast<std::size_t>(std::lower_bound(verts.begin(), verts.end(), v) -
                                        verts.begin());
    };
    std::vector<int> balance(verts.size(), 0);
    for (const auto& x : d) {
        ++balance[idx(x.from)];
        --balance[idx(x.to)];
    }
    auto len = [&](std::uint32_t a, std::uint32_t b) {
        return norm(v3(m.vertices[a]) - v3(m.vertices[b]));
    };
    auto walk = [&](std::size_t e0, bool open_start) {
        std::vector<std::uint32_t> chain{d[e0].from};
        double L = 0;
        std::size_t e = e0;
        while (e < d.size()) {
            used[e] = 1;
            L += len(d[e].from, d[e].to);
            const std::uint32_t to = d[e].to;
            if (to == chain.front() && !open_start) {
                r.loops.push_back(chain);
                r.loop_length += L;
                return;
            }
            chain.push_back(to);
            e = first_out(to);
        }
        if (chain.size() > 1 && chain.back() == chain.front()) {
            chain.pop_back();
            r.loops.push_back(chain);
            r.loop_length += L;
        } else {
            r.open.push_back(chain);
            r.open_length += L;
        }
    };
    for (std::size_t i = 0; i < verts.size(); ++i)
        while (balance[i] > 0) {
            const std::size_t e = first_out(verts[i]);
            if (e == d.size())
                break;
            --balance[i];
            walk(e, true);
        }
    for (std::size_t e = 0; e < d.size(); ++e)
        if (!used[e])
            walk(e, false);
    return r;
}

namespace {

// Repeated-index, degenerate (twice the area ≤ 1e-12 diag²) and duplicate faces; isolated
// vertices.
void face_defects(const MeshData& m, MeshDefects& r) {
    const double diag = bounding_box(m).diagonal();
    const double eps = 1e-12 * diag * diag;
    const std::size_t nv = m.vertices.size();
    std::vector<unsigned char> used(nv, 0);
    std::vector<std::array<std::uint32_t, 3>> sorted;
    sorted.reserve(m.faces.size());
    for (const auto& f : m.faces) {
        for (auto v : f)
            used[v] = 1;
        if (has_repeated_index(f)) {
            ++r.repeated_index_faces;
            ++r.degenerate_faces;
        } else if (2 * triangle_area(v3(m.vertices[f[0]]), v3(m.vertices[f[1]]),
                                     v3(m.vertices[f[2]])) <=
                   eps) {
            ++r.degenerate_faces;
        }
        auto s = f;
        std::sort(s.begin(), s.end());
        sorted.push_back(s);
    }
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t i = 1; i < sorted.size(); ++i)
        if (sorted[i] == sorted[i - 1])
            ++r.duplicate_faces;
    for (std::size_t v = 0; v < nv; ++v)
        r.isolated_vertices += used[v] ? 0u : 1u;
}

// Components: union-find over the faces sharing an edge (the edge table holds only the first
// two faces of an edge, so every face of an edge is linked by a pass over sorted half-edges).
std::size_t face_components(const MeshData& m) {
    const std::size_t nf = m.faces.size();
    std::vector<std::uint32_t> parent(nf);
    std::iota(parent.begin(), parent.end(), 0u);
    auto find = [&](std::uint32_t x) {
        while (parent[x] != x) {
            parent[x] = parent[parent[x]];
            x = parent[x];
        }
        return x;
    };
    std::vector<std::array<std::uint32_t, 3>> half; // (min, max, face)
    half.reserve(3 * nf);
    for (std::size_t fi = 0; fi < nf; ++fi) {
        const auto& f = m.faces[fi];
        if (has_repeated_index(f))
            continue;
        for (int k = 0; k < 3; ++k) {
            const auto a = f[static_cast<std::size_t>(k)],
                       b = f[static_cast<std::size_t>((k + 1) % 3)];
            half.push_back({std::min(a, b), std::max(a, b), static_cast<std::uint32_t>(fi)});
        }
    }
    std::sort(half.begin(), half.end());
    for (std::size_t i = 1; i < half.size(); ++i)
        if (half[i][0] == half[i - 1][0] && half[i][1] == half[i - 1][1]) {
            const auto p = find(half[i][2]), q = find(half[i - 1][2]);
            if (p != q)
                parent[std::max(p, q)] = std::min(p, q);
        }
    std::size_t n = 0;
    for (std::size_t fi = 0; fi < nf; ++fi)
        if (!has_repeated_index(m.faces[fi]) && find(static_cast<std::uint32_t>(fi)) == fi)
            ++n;
    return n;
}

// The faces around each vertex (CSR: inc[start[v] .. start[v+1])), repeated-index faces left
// out.
struct VertexFaces {
    std::vector<std::uint32_t> start, inc;
};
VertexFaces vertex_faces(const MeshData& m) {
    const std::size_t nv = m.vertices.size(), nf = m.faces.size();
    VertexFaces vf;
    vf.start.assign(nv + 1, 0);
    for (const auto& f : m.faces)
        if (!has_repeated_index(f))
            for (auto v : f)
                ++vf.start[v + 1];
    for (std::size_t v = 0; v < nv; ++v)
        vf.start[v + 1] += vf.start[v];
    vf.inc.resize(vf.start[nv]);
    std::vector<std::uint32_t> fill(vf.start.begin(), vf.start.end() - 1);
    for (std::size_t fi = 0; fi < nf; ++fi)
        if (!has_repeated_index(m.faces[fi]))
            for (auto v : m.faces[fi])
                vf.inc[fill[v]++] = static_cast<std::uint32_t>(fi);
    return vf;
}

// Non-manifold vertices: more than one fan of faces around v (faces linked through the edges
// at v).
std::size_t non_manifold_vertices(const MeshData& m) {
    const VertexFaces vf = vertex_faces(m);
    std::vector<std::uint32_t> lp;
    std::vector<std::array<std::uint32_t, 2>> opp; // (other vertex, local face)
    std::size_t count = 0;
    for (std::size_t v = 0; v < m.vertices.size(); ++v) {
        const std::uint32_t n = vf.start[v + 1] - vf.start[v];
        if (n < 2)
            continue;
        lp.resize(n);
        std::iota(lp.begin(), lp.end(), 0u);
        auto lfind = [&](std::uint32_t x) {
            while (lp[x] != x)
                x = lp[x] = lp[lp[x]];
            return x;
        };
        opp.clear();
        for (std::uint32_t j = 0; j < n; ++j)
            for (auto w : m.faces[vf.inc[vf.start[v] + j]])
                if (w != v)
                    opp.push_back({w, j});
        std::sort(opp.begin(), opp.end());
        for (std::size_t i = 1; i < opp.size(); ++i)
            if (opp[i][0] == opp[i - 1][0]) {
                const auto p = lfind(opp[i][1]), q = lfind(opp[i - 1][1]);
                if (p != q)
                    lp[std::max(p, q)] = std::min(p, q);
            }
        std::uint32_t fans = 0;
        for (std::uint32_t j = 0; j < n; ++j)
            fans += lfind(j) == j ? 1u : 0u;
        if (fans > 1)
            ++count;
    }
    return count;
}

} // namespace

MeshDefects mesh_defects(const MeshData& m, const EdgeTable& et) {
    MeshDefects r;
    face_defects(m, r);
    for (std::size_t e = 0; e < et.edges.size(); ++e) {
        if (et.face_count[e] > 2)
            ++r.non_manifold_edges;
        else if (et.face_count[e] == 2 && et.forward[e] != 1)
            ++r.inconsistent_edges;
    }
    r.components = face_components(m);
    r.non_manifold_vertices = non_manifold_vertices(m);
    return r;
}

} // namespace scanpath::mesh
