#include "scanpath/mesh/segment_topology.hpp"

#include "scanpath/core/errors.hpp"

#include <algorithm>
#include <limits>

namespace scanpath::mesh {

SegmentTopology build_segment_topology(const MeshData& mesh) {
    SegmentTopology t;
    SCANPATH_ASSERT(mesh.vertices.size() < std::numeric_limits<std::uint32_t>::max() &&
                        mesh.faces.size() < std::numeric_limits<std::uint32_t>::max() / 3,
                    "mesh too large for 32-bit indices");
    t.n_vertices = static_cast<std::uint32_t>(mesh.vertices.size());
    t.n_faces = static_cast<std::uint32_t>(mesh.faces.size());
    const std::uint32_t nv = t.n_vertices, nf = t.n_faces;
    t.face_ok.assign(nf, 1);
    for (std::uint32_t f = 0; f < nf; ++f) {
        const auto& q = mesh.faces[f];
        SCANPATH_ASSERT(q[0] < nv && q[1] < nv && q[2] < nv, "face index out of range");
        if (q[0] == q[1] || q[1] == q[2] || q[0] == q[2]) {
            t.face_ok[f] = 0;
            ++t.degenerate_faces;
        }
    }
    // vertex → faces
    t.vertex_face_start.assign(static_cast<std::size_t>(nv) + 1, 0);
    for (std::uint32_t f = 0; f < nf; ++f)
        if (t.face_ok[f])
            for (auto v : mesh.faces[f])
                ++t.vertex_face_start[v + 1];
    for (std::uint32_t v = 0; v < nv; ++v)
        t.vertex_face_start[v + 1] += t.vertex_face_start[v];
    t.vertex_face.resize(t.vertex_face_start[nv]);
    {
        std::vector<std::uint32_t> fill(t.vertex_face_start.begin(), t.vertex_face_start.end() - 1);
        for (std::uint32_t f = 0; f < nf; ++f)
            if (t.face_ok[f])
                for (auto v : mesh.faces[f])
                    t.vertex_face[fill[v]++] = f;
    }
    // Edges (v, w), v < w, grouped by v: from the faces around v.
    std::vector<std::uint32_t> edge_start(static_cast<std::size_t>(nv) + 1, 0);
    std::vector<std::uint32_t> nb;
    // A closed manifold mesh has 1.5 edges per face; open boundaries add a few.
    t.edges.reserve(static_cast<std::size_t>(nf) * 3 / 2 + static_cast<std::size_t>(nf) / 16 + 16);
    for (std::uint32_t v = 0; v < nv; ++v) {
        edge_start[v] = static_cast<std::uint32_t>(t.edges.size());
        nb.clear();
        for (auto it = t.vertex_faces_begin(v); it != t.vertex_faces_end(v); ++it)
            for (auto w : mesh.faces[*it])
                if (w > v)
                    nb.push_back(w);
        std::sort(nb.begin(), nb.end());
        nb.erase(std::unique(nb.begin(), nb.end()), nb.end());
        for (auto w : nb)
            t.edges.push_back({v, w});
    }
    edge_start[nv] = static_cast<std::uint32_t>(t.edges.size());
    if (t.edges.capacity() > t.edges.size() + t.edges.size() / 4)
        t.edges.shrink_to_fit();
    auto find_edge = [&](std::uint32_t a, std::uint32_t b) {
        if (a > b)
            std::swap(a, b);
        const auto* lo = t.edges.data() + edge_start[a];
        const auto* hi = t.edges.data() + edge_start[a + 1];
        const auto* it =
            std::lower_bound(lo, hi, b, [](const std::array<std::uint32_t, 2>& e, std::uint32_t x) {
                return e[1] < x;
            });
        SCANPATH_ASSERT(it != hi && (*it)[1] == b, "edge not found");
        return static_cast<std::uint32_t>(it - t.edges.data());
    };
    t.face_edges.assign(nf, {0, 0, 0});
    const std::size_t ne = t.edges.size();
    t.edge_face_start.assign(ne + 1, 0);
    for (std::uint32_t f = 0; f < nf; ++f) {
        if (!t.face_ok[f])
            continue;
        const auto& q = mesh.faces[f];
        for (int k = 0; k < 3; ++k) {
            const auto e =
                find_edge(q[static_cast<std::size_t>(k)], q[static_cast<std::size_t>((k + 1) % 3)]);
            t.face_edges[f][static_cast<std::size_t>(k)] = e;
            ++t.edge_face_start[e + 1];
        }
    }
    for (std::size_t e = 0; e < ne; ++e) {
        const auto c = t.edge_face_start[e + 1];
        if (c == 1)
            ++t.boundary_edges;
        else if (c > 2)
            ++t.nonmanifold_edges;
        t.edge_face_start[e + 1] += t.edge_face_start[e];
    }
    t.edge_face.resize(t.edge_face_start[ne]);
    {
        std::vector<std::uint32_t> fill(t.edge_face_start.begin(), t.edge_face_start.end() - 1);
        for (std::uint32_t f = 0; f < nf; ++f)
            if (t.face_ok[f])
                for (auto e : t.face_edges[f])
                    t.edge_face[fill[e]++] = f;
    }
    return t;
}

std::uint32_t face_components(const SegmentTopology& topo, std::vector<std::uint32_t>& comp) {
    constexpr auto kNone = std::numeric_limits<std::uint32_t>::max();
    comp.assign(topo.n_faces, kNone);
    std::uint32_t n = 0;
    std::vector<std::uint32_t> stack;
    for (std::uint32_t s = 0; s < topo.n_faces; ++s) {
        if (!topo.face_ok[s] || comp[s] != kNone)
            continue;
        comp[s] = n;
        stack.push_back(s);
        while (!stack.empty()) {
            const auto f = stack.back();
            stack.pop_back();
            for (auto e : topo.face_edges[f])
                for (auto it = topo.edge_faces_begin(e); it != topo.edge_faces_end(e); ++it)
                    if (comp[*it] == kNone) {
                        comp[*it] = n;
                        stack.push_back(*it);
                    }
        }
        ++n;
    }
    return n;
}

} // namespace scanpath::mesh
