#include "scanpath/features/boundary.hpp"

#include "scanpath/core/errors.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace scanpath::features {

namespace {

using Key = std::pair<std::uint32_t, std::uint32_t>;

Key ukey(std::uint32_t a, std::uint32_t b) { return {std::min(a, b), std::max(a, b)}; }

// Sorted directed half-edges (a, b) → face.
struct HalfEdges {
    std::vector<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>> h;
    explicit HalfEdges(const MeshData& m) {
        h.reserve(m.faces.size() * 3);
        for (std::uint32_t f = 0; f < m.faces.size(); ++f)
            for (int i = 0; i < 3; ++i)
                h.emplace_back(m.faces[f][i], m.faces[f][(i + 1) % 3], f);
        std::sort(h.begin(), h.end());
    }
    // Face holding the directed edge a → b, or UINT32_MAX.
    std::uint32_t face(std::uint32_t a, std::uint32_t b) const {
        auto it = std::lower_bound(h.begin(), h.end(), std::make_tuple(a, b, 0u));
        if (it != h.end() && std::get<0>(*it) == a && std::get<1>(*it) == b)
            return std::get<2>(*it);
        return UINT32_MAX;
    }
};

} // namespace

std::vector<std::uint8_t> classify_faces(const MeshData& m, bool use_inf, double max_edge_len) {
    std::vector<Key> inf_edges;
    if (use_inf) {
        for (const auto& e : m.edges)
            if (e.kind == EdgeKind::Inf)
                inf_edges.push_back(ukey(e.a, e.b));
        std::sort(inf_edges.begin(), inf_edges.end());
    }
    const double l2max = max_edge_len * max_edge_len;
    std::vector<std::uint8_t> out(m.faces.size(), kKeep);
    for (std::size_t f = 0; f < m.faces.size(); ++f) {
        const auto& t = m.faces[f];
        std::uint8_t r = kKeep;
        for (int i = 0; i < 3; ++i) {
            const std::uint32_t a = t[i], b = t[(i + 1) % 3];
            if (use_inf) {
                if (m.vertices[a].inf)
                    r |= kInfPoint;
                if (std::binary_search(inf_edges.begin(), inf_edges.end(), ukey(a, b)))
                    r |= kInfEdge;
            }
            if (max_edge_len > 0) {
                const double dx = m.vertices[a].x - m.vertices[b].x;
                const double dy = m.vertices[a].y - m.vertices[b].y;
                if (dx * dx + dy * dy > l2max)
                    r |= kLongEdge;
            }
        }
        out[f] = r;
    }
    return out;
}

MeshData keep_faces(const MeshData& m, const std::vector<std::uint8_t>& keep) {
    SCANPATH_ASSERT(keep.size() == m.faces.size(), "keep_faces: one flag per face");
    MeshData out;
    out.header = m.header;
    std::vector<std::uint32_t> remap(m.vertices.size(), UINT32_MAX);
    std::vector<std::array<std::uint32_t, 3>> faces;
    for (std::size_t f = 0; f < m.faces.size(); ++f)
        if (keep[f] == kKeep) {
            faces.push_back(m.faces[f]);
            for (auto v : m.faces[f])
                remap[v] = 0;
        }
    for (std::uint32_t v = 0; v < m.vertices.size(); ++v)
        if (remap[v] == 0) {
            remap[v] = static_cast<std::uint32_t>(out.vertices.size());
            out.vertices.push_back(m.vertices[v]);
        }
    for (auto& t : faces) {
        for (auto& v : t)
            v = remap[v];
        // canonical: smallest index first (order preserved), then sorted
        int k = 0;
        if (t[1] < t[k]) k = 1;
        if (t[2] < t[k]) k = 2;
        t = {t[k], t[(k + 1) % 3], t[(k + 2) % 3]};
    }
    std::sort(faces.begin(), faces.end());
    out.faces = std::move(faces);
    // Edges of the kept faces: interior (both directions present) or boundary.
    HalfEdges he(out);
    std::vector<std::pair<Key, EdgeKind>> tagged;
    for (const auto& e : m.edges) {
        if (remap[e.a] == UINT32_MAX || remap[e.b] == UINT32_MAX)
            continue;
        const std::uint32_t a = remap[e.a], b = remap[e.b];
        if (he.face(a, b) == UINT32_MAX && he.face(b, a) == UINT32_MAX)
            continue;
        tagged.emplace_back(ukey(a, b), e.kind);
    }
    std::sort(tagged.begin(), tagged.end());
    std::vector<std::pair<Key, EdgeKind>> bnd;
    for (const auto& [a, b, f] : he.h)
        if (he.face(b, a) == UINT32_MAX)
            bnd.emplace_back(ukey(a, b), EdgeKind::Boundary);
    std::sort(bnd.begin(), bnd.end());
    // Merge: a boundary edge becomes Boundary unless it is a feature edge.
    std::size_t i = 0, j = 0;
    while (i < tagged.size() || j < bnd.size()) {
        if (j == bnd.size() || (i < tagged.size() && tagged[i].first < bnd[j].first)) {
            if (out.edges.empty() || ukey(out.edges.back().a, out.edges.back().b) != tagged[i].first)
                out.edges.push_back({tagged[i].first.first, tagged[i].first.second, tagged[i].second});
            ++i;
        } else if (i == tagged.size() || bnd[j].first < tagged[i].first) {
            out.edges.push_back({bnd[j].first.first, bnd[j].first.second, EdgeKind::Boundary});
            ++j;
        } else {
            const EdgeKind k =
                tagged[i].second == EdgeKind::Feature ? EdgeKind::Feature : EdgeKind::Boundary;
            out.edges.push_back({bnd[j].first.first, bnd[j].first.second, k});
            ++i;
            ++j;
            while (i < tagged.size() && tagged[i].first == bnd[j - 1].first)
                ++i;
        }
    }
    return out;
}

std::vector<std::vector<std::uint32_t>> boundary_loops(const MeshData& m) {
    HalfEdges he(m);
    // Boundary half-edges: no twin. Sorted by (source, target).
    std::vector<Key> bnd;
    for (const auto& [a, b, f] : he.h)
        if (he.face(b, a) == UINT32_MAX)
            bnd.emplace_back(a, b);
    std::vector<std::uint8_t> used(bnd.size(), 0);
    auto index_of = [&](std::uint32_t a, std::uint32_t b) {
        auto it = std::lower_bound(bnd.begin(), bnd.end(), Key{a, b});
        SCANPATH_ASSERT(it != bnd.end() && *it == Key(a, b), "boundary_loops: lost half-edge");
        return static_cast<std::size_t>(it - bnd.begin());
    };
    auto third = [&](std::uint32_t f, std::uint32_t a, std::uint32_t b) {
        for (auto v : m.faces[f])
            if (v != a && v != b)
                return v;
        return UINT32_MAX;
    };
    std::vector<std::vector<std::uint32_t>> loops;
    for (std::size_t s = 0; s < bnd.size(); ++s) {
        if (used[s])
            continue;
        std::vector<std::uint32_t> loop;
        std::size_t k = s;
        std::size_t guard = 0;
        while (!used[k]) {
            SCANPATH_ASSERT(++guard <= bnd.size() + 1, "boundary_loops: runaway loop");
            used[k] = 1;
            const auto [u, v] = bnd[k];
            loop.push_back(u);
            // From u → v (face on the left), rotate around v through the faces to the next
            // boundary half-edge leaving v.
            std::uint32_t f = he.face(u, v);
            std::uint32_t w = third(f, u, v);  // face (u, v, w): next half-edge v → w
            std::size_t g2 = 0;
            while (he.face(w, v) != UINT32_MAX) {
                SCANPATH_ASSERT(++g2 <= m.faces.size(), "boundary_loops: rotation runaway");
                f = he.face(w, v);
                w = third(f, w, v);
            }
            k = index_of(v, w);
        }
        loops.push_back(std::move(loop));
    }
    return loops;
}

} // namespace scanpath::features
