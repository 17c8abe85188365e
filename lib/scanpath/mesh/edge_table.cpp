#include "scanpath/mesh/edge_table.hpp"

#include <algorithm>

namespace scanpath::mesh {

std::size_t EdgeTable::find(std::uint32_t a, std::uint32_t b) const {
    if (a > b)
        std::swap(a, b);
    const std::array<std::uint32_t, 2> key{a, b};
    auto it = std::lower_bound(edges.begin(), edges.end(), key);
    if (it == edges.end() || *it != key)
        return edges.size();
    return static_cast<std::size_t>(it - edges.begin());
}

EdgeTable build_edge_table(const MeshData& mesh) {
    struct Half {
        std::uint32_t a, b, face;
        bool forward;
    };
    std::vector<Half> h;
    h.reserve(mesh.faces.size() * 3);
    for (std::size_t fi = 0; fi < mesh.faces.size(); ++fi) {
        const auto& f = mesh.faces[fi];
        if (has_repeated_index(f))
            continue;
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t u = f[static_cast<std::size_t>(k)];
            const std::uint32_t w = f[static_cast<std::size_t>((k + 1) % 3)];
            h.push_back({std::min(u, w), std::max(u, w), static_cast<std::uint32_t>(fi), u < w});
        }
    }
    std::sort(h.begin(), h.end(), [](const Half& p, const Half& q) {
        if (p.a != q.a)
            return p.a < q.a;
        if (p.b != q.b)
            return p.b < q.b;
        return p.face < q.face;
    });
    EdgeTable t;
    for (std::size_t i = 0; i < h.size();) {
        std::size_t j = i;
        std::uint32_t fw = 0;
        while (j < h.size() && h[j].a == h[i].a && h[j].b == h[i].b) {
            fw += h[j].forward ? 1u : 0u;
            ++j;
        }
        t.edges.push_back({h[i].a, h[i].b});
        t.face_count.push_back(static_cast<std::uint32_t>(j - i));
        t.faces.push_back({h[i].face, j - i > 1 ? h[i + 1].face : kNoFace});
        t.forward.push_back(fw);
        i = j;
    }
    return t;
}

} // namespace scanpath::mesh
