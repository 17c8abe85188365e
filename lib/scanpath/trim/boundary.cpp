#include "scanpath/trim/boundary.hpp"

#include "scanpath/core/errors.hpp"
#include "scanpath/geom/predicates.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <tuple>

namespace scanpath::trim {

namespace {

using Key = std::pair<std::uint32_t, std::uint32_t>;

Key ukey(std::uint32_t a, std::uint32_t b) {
    return {std::min(a, b), std::max(a, b)};
}

// Directed half-edges (a, b) → face, by a (a counting sort on a; within a's bucket in face
// order, so the first match face() finds is the smallest face). Iterating h gives a
// ascending, not (a, b): sort what needs that order.
struct HalfEdge3 {
    std::uint32_t a, b, f; // a → b in face f
    bool operator<(const HalfEdge3& o) const { return std::tie(a, b, f) < std::tie(o.a, o.b, o.f); }
};
using Faces = std::vector<std::array<std::uint32_t, 3>>;
struct HalfEdges {
    std::vector<HalfEdge3> h;
    std::vector<std::uint32_t> first; // h[first[a] .. first[a+1]) leave a
    // Every directed edge in at most one face (then face(b, a) is the one neighbour across
    // a → b, and neighbourhood is symmetric).
    bool single = true;
    explicit HalfEdges(const MeshData& m) : HalfEdges(m.faces, m.vertices.size()) {}
    // The faces f of `faces` with keep[f] == kKeep (all without keep); face ids index `faces`.
    HalfEdges(const Faces& faces, std::size_t nv, const std::vector<std::uint8_t>* keep = nullptr)
        : first(nv + 1, 0) {
        auto used = [&](std::size_t f) { return !keep || (*keep)[f] == kKeep; };
        for (std::size_t f = 0; f < faces.size(); ++f)
            if (used(f))
                for (int i = 0; i < 3; ++i)
                    ++first[faces[f][i] + 1];
        for (std::size_t v = 0; v + 1 < first.size(); ++v)
            first[v + 1] += first[v];
        h.resize(first.back());
        std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
        for (std::uint32_t f = 0; f < faces.size(); ++f)
            if (used(f))
                for (int i = 0; i < 3; ++i)
                    h[fill[faces[f][i]]++] = {faces[f][i], faces[f][(i + 1) % 3], f};
        for (std::size_t v = 0; v + 1 < first.size() && single; ++v)
            for (std::uint32_t k = first[v] + 1; k < first[v + 1]; ++k)
                for (std::uint32_t j = first[v]; j < k; ++j)
                    single = single && h[k].b != h[j].b;
    }
    // Face holding the directed edge a → b, or UINT32_MAX.
    std::uint32_t face(std::uint32_t a, std::uint32_t b) const {
        if (a + 1 >= first.size())
            return UINT32_MAX;
        for (std::uint32_t k = first[a]; k < first[a + 1]; ++k)
            if (h[k].b == b)
                return h[k].f; // the smallest face, as lower_bound found
        return UINT32_MAX;
    }
};

// The tagged edges of a mesh by their smaller vertex (counting sort, edge-list order kept in
// each bucket): linear to build, a lookup scans the few edges of one vertex.
struct EdgeTags {
    std::vector<std::uint32_t> first;                      // by min(a, b)
    std::vector<std::pair<std::uint32_t, EdgeKind>> other; // (max(a, b), kind)
    template <class Pred> EdgeTags(const MeshData& m, Pred keep) : first(m.vertices.size() + 1, 0) {
        for (const auto& e : m.edges)
            if (keep(e.kind))
                ++first[std::min(e.a, e.b) + 1];
        for (std::size_t v = 0; v + 1 < first.size(); ++v)
            first[v + 1] += first[v];
        other.resize(first.back());
        std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
        for (const auto& e : m.edges)
            if (keep(e.kind))
                other[fill[std::min(e.a, e.b)]++] = {std::max(e.a, e.b), e.kind};
    }
    bool empty() const { return other.empty(); }
    // Kind of the first listed edge {a, b}, or nullptr.
    const EdgeKind* find(std::uint32_t a, std::uint32_t b) const {
        const std::uint32_t lo = std::min(a, b), hi = std::max(a, b);
        if (lo + 1 >= first.size())
            return nullptr;
        for (std::uint32_t k = first[lo]; k < first[lo + 1]; ++k)
            if (other[k].first == hi)
                return &other[k].second;
        return nullptr;
    }
};

// A surface point whose path edges are all ∞-edges (a one-point surface run inside an
// ∞-path: plate noise above z_plate) counts as an ∞-point.
std::vector<std::uint8_t> lone_points(const MeshData& m) {
    std::vector<std::uint8_t> lone(m.vertices.size(), 0);
    std::vector<std::uint8_t> has_path(m.vertices.size(), 0), has_inf(m.vertices.size(), 0);
    for (const auto& e : m.edges) {
        if (e.kind == EdgeKind::Inf) {
            has_inf[e.a] = has_inf[e.b] = 1;
        } else if (e.kind == EdgeKind::Path || e.kind == EdgeKind::Feature) {
            has_path[e.a] = has_path[e.b] = 1;
        }
    }
    for (std::size_t v = 0; v < lone.size(); ++v)
        lone[v] = has_inf[v] && !has_path[v] && !m.vertices[v].inf;
    return lone;
}

} // namespace

std::vector<std::uint8_t> classify_faces(const MeshData& m, bool use_inf, double max_edge_len) {
    const EdgeTags inf_edges(m, [&](EdgeKind k) { return use_inf && k == EdgeKind::Inf; });
    const std::vector<std::uint8_t> lone =
        use_inf ? lone_points(m) : std::vector<std::uint8_t>(m.vertices.size(), 0);
    const double l2max = max_edge_len * max_edge_len;
    std::vector<std::uint8_t> out(m.faces.size(), kKeep);
    for (std::size_t f = 0; f < m.faces.size(); ++f) {
        const auto& t = m.faces[f];
        std::uint8_t r = kKeep;
        for (int i = 0; i < 3; ++i) {
            const std::uint32_t a = t[i], b = t[(i + 1) % 3];
            if (use_inf) {
                if (m.vertices[a].inf || lone[a])
                    r |= kInfPoint;
                if (inf_edges.find(a, b))
                    r |= kInfEdge;
            }
            const double dx = m.vertices[a].x - m.vertices[b].x;
            const double dy = m.vertices[a].y - m.vertices[b].y;
            if (max_edge_len > 0 && dx * dx + dy * dy > l2max)
                r |= kLongEdge;
        }
        out[f] = r;
    }
    return out;
}

JumpTest::JumpTest(const MeshData& m, double precision, double sigmas, double slope, double local)
    : m_(m), floor_(sigmas * precision), slope_(slope), local_(local),
      rise_(local > 0 ? m.vertices.size() : 0, std::numeric_limits<float>::infinity()) {
    if (!(local > 0))
        return;
    for (const auto& e : m.edges) {
        if (e.kind != EdgeKind::Path)
            continue;
        const float dh = static_cast<float>(std::fabs(m.vertices[e.a].z - m.vertices[e.b].z));
        rise_[e.a] = std::min(rise_[e.a], dh);
        rise_[e.b] = std::min(rise_[e.b], dh);
    }
}

bool JumpTest::operator()(std::uint32_t ia, std::uint32_t ib) const {
    const PathPoint &a = m_.vertices[ia], &b = m_.vertices[ib];
    if (a.inf || b.inf)
        return false;
    const double l = std::hypot(b.x - a.x, b.y - a.y);
    const double dh = std::fabs(b.z - a.z);
    if (!(dh > std::max(floor_, slope_ * l)))
        return false;
    if (!(local_ > 0))
        return true;
    const std::uint32_t far = b.z < a.z ? ib : ia; // the lower end: the far side
    return !std::isfinite(rise_[far]) || dh > local_ * static_cast<double>(rise_[far]);
}

std::uint64_t remove_jump_faces(const MeshData& m, std::vector<std::uint8_t>& cls,
                                const JumpTest& jump) {
    std::uint64_t removed = 0;
    for (std::size_t f = 0; f < m.faces.size(); ++f) {
        const auto& t = m.faces[f];
        if (jump(t[0], t[1]) || jump(t[1], t[2]) || jump(t[2], t[0])) {
            removed += cls[f] == kKeep;
            cls[f] |= kJump;
        }
    }
    return removed;
}

std::uint64_t peel_bridges(const MeshData& m, std::vector<std::uint8_t>& cls, double slack) {
    SCANPATH_ASSERT(cls.size() == m.faces.size(), "peel_bridges: one flag per face");
    if (!(slack > 0))
        return 0;
    const EdgeTags tagged(m, [](EdgeKind k) { return k != EdgeKind::Other; });
    if (tagged.empty())
        return 0; // no path edges (MLREG's one-point paths): free edges are all there is
    const HalfEdges he(m);
    auto len = [&](std::uint32_t a, std::uint32_t b) {
        return std::hypot(m.vertices[a].x - m.vertices[b].x, m.vertices[a].y - m.vertices[b].y);
    };
    auto is_tagged = [&](std::uint32_t a, std::uint32_t b) { return tagged.find(a, b) != nullptr; };
    auto qualifies = [&](std::uint32_t f) {
        const auto& t = m.faces[f];
        double tag_max = 0;
        for (int i = 0; i < 3; ++i)
            if (is_tagged(t[i], t[(i + 1) % 3]))
                tag_max = std::max(tag_max, len(t[i], t[(i + 1) % 3]));
        for (int i = 0; i < 3; ++i) {
            const std::uint32_t a = t[i], b = t[(i + 1) % 3];
            if (is_tagged(a, b))
                continue;
            const std::uint32_t g = he.face(b, a);
            if (g == UINT32_MAX || cls[g] == kKeep)
                continue;
            if (len(a, b) > 2 * tag_max + slack)
                return true;
        }
        return false;
    };
    // Worklist of kept faces; a peeled face queues its kept neighbours. When every directed
    // edge is in one face only, it starts with the kept neighbours of removed faces alone:
    // only they can qualify (the test looks at removed neighbours), and since peeling only
    // makes more faces qualify, the peeled set is the same as from all kept faces.
    std::vector<std::uint32_t> work;
    if (he.single) {
        for (std::uint32_t g = 0; g < m.faces.size(); ++g)
            if (cls[g] != kKeep) {
                const auto& t = m.faces[g];
                for (int i = 0; i < 3; ++i) {
                    const std::uint32_t f = he.face(t[(i + 1) % 3], t[i]);
                    if (f != UINT32_MAX && cls[f] == kKeep)
                        work.push_back(f);
                }
            }
    } else {
        for (std::uint32_t f = 0; f < m.faces.size(); ++f)
            if (cls[f] == kKeep)
                work.push_back(f);
    }
    std::uint64_t peeled = 0;
    while (!work.empty()) {
        const std::uint32_t f = work.back();
        work.pop_back();
        if (cls[f] != kKeep || !qualifies(f))
            continue;
        cls[f] = kSpan;
        ++peeled;
        const auto& t = m.faces[f];
        for (int i = 0; i < 3; ++i) {
            const std::uint32_t g = he.face(t[(i + 1) % 3], t[i]);
            if (g != UINT32_MAX && cls[g] == kKeep)
                work.push_back(g);
        }
    }
    return peeled;
}

namespace {
std::vector<std::vector<std::uint32_t>> boundary_loops(const Faces& faces, const HalfEdges& he,
                                                       std::optional<std::vector<Key>> given = {});
} // namespace

MeshData keep_faces(const MeshData& m, const std::vector<std::uint8_t>& keep) {
    return keep_faces(m, keep, {}, nullptr);
}

namespace {

// The kept faces and the extra ones with their vertices renumbered in order of use (remap:
// old → new index, UINT32_MAX when unused), each face rotated to its smallest index first.
std::vector<std::array<std::uint32_t, 3>>
renumbered_faces(const MeshData& m, const std::vector<std::uint8_t>& keep,
                 const std::vector<std::array<std::uint32_t, 3>>& extra,
                 std::vector<std::uint32_t>& remap, MeshData& out) {
    remap.assign(m.vertices.size(), UINT32_MAX);
    std::vector<std::array<std::uint32_t, 3>> faces;
    faces.reserve(m.faces.size() + extra.size());
    out.vertices.reserve(m.vertices.size());
    for (std::size_t f = 0; f < m.faces.size(); ++f)
        if (keep[f] == kKeep) {
            faces.push_back(m.faces[f]);
            for (auto v : m.faces[f])
                remap[v] = 0;
        }
    for (const auto& t : extra) {
        faces.push_back(t);
        for (auto v : t)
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
        if (t[1] < t[k])
            k = 1;
        if (t[2] < t[k])
            k = 2;
        t = {t[k], t[(k + 1) % 3], t[(k + 2) % 3]};
    }
    return faces;
}

// The faces sorted: kept faces of a sorted mesh stay sorted; else a counting sort on the first
// (smallest) vertex, then each vertex's few faces.
void sort_faces(std::vector<std::array<std::uint32_t, 3>>& faces, std::size_t nv,
                std::vector<std::array<std::uint32_t, 3>>& sorted) {
    if (std::is_sorted(faces.begin(), faces.end())) {
        sorted = std::move(faces);
        return;
    }
    std::vector<std::uint32_t> first(nv + 1, 0);
    for (const auto& t : faces)
        ++first[t[0] + 1];
    for (std::size_t v = 0; v < nv; ++v)
        first[v + 1] += first[v];
    sorted.resize(faces.size());
    std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
    for (const auto& t : faces)
        sorted[fill[t[0]]++] = t;
    for (std::size_t v = 0; v < nv; ++v)
        if (first[v + 1] - first[v] > 1)
            std::sort(sorted.begin() + first[v], sorted.begin() + first[v + 1]);
}

// The input's tagged edges that are edges of the kept faces, renumbered and sorted.
std::vector<std::pair<Key, EdgeKind>>
kept_tagged_edges(const MeshData& m, const std::vector<std::uint32_t>& remap, const HalfEdges& he) {
    std::vector<std::pair<Key, EdgeKind>> tagged;
    for (const auto& e : m.edges) {
        if (remap[e.a] == UINT32_MAX || remap[e.b] == UINT32_MAX)
            continue;
        const std::uint32_t a = remap[e.a], b = remap[e.b];
        if (he.face(a, b) == UINT32_MAX && he.face(b, a) == UINT32_MAX)
            continue;
        tagged.emplace_back(ukey(a, b), e.kind);
    }
    if (!std::is_sorted(tagged.begin(), tagged.end())) // a sorted mesh's edges stay sorted
        std::sort(tagged.begin(), tagged.end());
    return tagged;
}

// Merge the tagged edges with the boundary edges (sorted, both): a boundary edge becomes
// Boundary unless it is a feature edge.
void merge_edges(const std::vector<std::pair<Key, EdgeKind>>& tagged,
                 const std::vector<std::pair<Key, EdgeKind>>& bnd, std::vector<MeshEdge>& out) {
    std::size_t i = 0, j = 0;
    while (i < tagged.size() || j < bnd.size()) {
        if (j == bnd.size() || (i < tagged.size() && tagged[i].first < bnd[j].first)) {
            if (out.empty() || ukey(out.back().a, out.back().b) != tagged[i].first)
                out.push_back({tagged[i].first.first, tagged[i].first.second, tagged[i].second});
            ++i;
        } else if (i == tagged.size() || bnd[j].first < tagged[i].first) {
            out.push_back({bnd[j].first.first, bnd[j].first.second, EdgeKind::Boundary});
            ++j;
        } else {
            const EdgeKind k =
                tagged[i].second == EdgeKind::Feature ? EdgeKind::Feature : EdgeKind::Boundary;
            out.push_back({bnd[j].first.first, bnd[j].first.second, k});
            ++i;
            ++j;
            while (i < tagged.size() && tagged[i].first == bnd[j - 1].first)
                ++i;
        }
    }
}

} // namespace

MeshData keep_faces(const MeshData& m, const std::vector<std::uint8_t>& keep,
                    const std::vector<std::array<std::uint32_t, 3>>& extra,
                    std::vector<std::vector<std::uint32_t>>* loops) {
    SCANPATH_ASSERT(keep.size() == m.faces.size(), "keep_faces: one flag per face");
    MeshData out;
    out.header = m.header;
    std::vector<std::uint32_t> remap;
    auto faces = renumbered_faces(m, keep, extra, remap, out);
    sort_faces(faces, out.vertices.size(), out.faces);
    // Edges of the kept faces: interior (both directions present) or boundary.
    HalfEdges he(out);
    const auto tagged = kept_tagged_edges(m, remap, he);
    std::vector<std::pair<Key, EdgeKind>> bnd;
    std::vector<Key> directed; // the boundary half-edges, sorted (for boundary_loops)
    for (const auto& [a, b, f] : he.h)
        if (he.face(b, a) == UINT32_MAX) {
            bnd.emplace_back(ukey(a, b), EdgeKind::Boundary);
            directed.emplace_back(a, b);
        }
    std::sort(bnd.begin(), bnd.end());
    std::sort(directed.begin(), directed.end());
    merge_edges(tagged, bnd, out.edges);
    if (loops)
        *loops = boundary_loops(out.faces, he, std::move(directed));
    return out;
}

namespace {

// Sort edges by (a, b), the order std::sort by (a, b) gives. Usually the edges that touch no
// vertex >= nv_old (the input's own, sorted) are already in order and the few others (pieces
// ending at new vertices) are sorted apart and merged in: when the result has no two equal
// (a, b) it is the one sorted order, the same as the full sort's. Otherwise (repeated pairs,
// an unsorted input) the full sort as before.
void sort_edges_by_ends(std::vector<MeshEdge>& edges, std::uint32_t nv_old) {
    auto less = [](const MeshEdge& x, const MeshEdge& y) {
        return std::tie(x.a, x.b) < std::tie(y.a, y.b);
    };
    std::vector<MeshEdge> old_edges, new_edges;
    old_edges.reserve(edges.size());
    for (const auto& e : edges)
        (e.a < nv_old && e.b < nv_old ? old_edges : new_edges).push_back(e);
    if (!std::is_sorted(old_edges.begin(), old_edges.end(), less)) {
        std::sort(edges.begin(), edges.end(), less);
        return;
    }
    std::sort(new_edges.begin(), new_edges.end(), less);
    std::vector<MeshEdge> merged(edges.size());
    std::merge(old_edges.begin(), old_edges.end(), new_edges.begin(), new_edges.end(),
               merged.begin(), less);
    bool strict = true;
    for (std::size_t k = 1; k < merged.size() && strict; ++k)
        strict = less(merged[k - 1], merged[k]);
    if (strict)
        edges = std::move(merged);
    else
        std::sort(edges.begin(), edges.end(), less);
}

} // namespace

namespace {

// The half-way split of the boundary faces (split_half_way in boundary.hpp): the input mesh,
// the refined mesh being built and the split points found so far.
class HalfWaySplitter {
public:
    HalfWaySplitter(const MeshData& m, double max_len, double max_slope, const FootSplit& fs)
        : m_(m), max_len_(max_len), max_slope_(max_slope), foot_(fs.enabled),
          foot_min_t_(fs.min_fraction), lone_(lone_points(m)),
          tags_(m, [](EdgeKind) { return true; }) {
        r_.header = m.header;
        r_.vertices = m.vertices;
        // (room for a few split faces: a boundary face becomes three)
        r_.faces.reserve(m.faces.size() + m.faces.size() / 16 + 16);
        rcls_.reserve(r_.faces.capacity());
        r_.edges.reserve(m.edges.size() + m.edges.size() / 16 + 16);
        if (foot_)
            index_vertex_faces();
    }

    // Face f of class c: split when it qualifies, else copied as it is.
    void add_face(std::size_t f, std::uint8_t c) {
        const auto& t = m_.faces[f];
        if (!qualifies(t, c)) {
            face(t[0], t[1], t[2], c);
            return;
        }
        // the vertex whose class differs from the other two; the face is ccw (a, b, o)
        int odd = 0;
        for (int i = 0; i < 3; ++i)
            if (out_v(t[i]) != out_v(t[(i + 1) % 3]) && out_v(t[i]) != out_v(t[(i + 2) % 3]))
                odd = i;
        const std::uint32_t a = t[(odd + 1) % 3], b = t[(odd + 2) % 3], o = t[odd];
        if (too_steep(a, b, o) || foot_at_surface(a, b, o) || !pieces_ccw(a, b, o)) {
            face(t[0], t[1], t[2], c);
            return;
        }
        split_face(a, b, o, c);
    }

    // Edges: a tagged surface–∞ edge that was split becomes two.
    void add_edges() {
        for (const auto& e : m_.edges) {
            auto it = where_.find(ukey(e.a, e.b));
            if (it == where_.end() || it->second.vertex == UINT32_MAX) {
                r_.edges.push_back(e);
                continue;
            }
            const std::uint32_t sv = out_v(e.a) ? e.b : e.a, iv = out_v(e.a) ? e.a : e.b;
            const std::uint32_t mv = it->second.vertex;
            r_.edges.push_back({std::min(sv, mv), std::max(sv, mv),
                                e.kind == EdgeKind::Inf ? EdgeKind::Path : e.kind});
            r_.edges.push_back({std::min(iv, mv), std::max(iv, mv), e.kind});
        }
        sort_edges_by_ends(r_.edges, static_cast<std::uint32_t>(m_.vertices.size()));
    }

    MeshData& mesh() { return r_; }
    std::vector<std::uint8_t>& classes() { return rcls_; }
    std::uint64_t faces_split() const { return nsplit_; }

private:
    // The split point on a surface–∞ edge (x, y, z, fraction t from the surface end) and, once
    // the edge is split, its new vertex.
    struct SplitPoint {
        double x, y, z, t;
        std::uint32_t vertex = UINT32_MAX;
    };

    bool out_v(std::uint32_t v) const { return m_.vertices[v].inf || lone_[v]; }

    // ∞-edges: by the first tag of each edge, as the edge list gives them.
    bool is_inf_edge(std::uint32_t a, std::uint32_t b) const {
        const EdgeKind* k = tags_.find(a, b);
        return k && *k == EdgeKind::Inf;
    }

    double len(std::uint32_t a, std::uint32_t b) const {
        return std::hypot(m_.vertices[a].x - m_.vertices[b].x, m_.vertices[a].y - m_.vertices[b].y);
    }

    // Faces around each vertex (CSR), for the surface's gradient at a surface point.
    void index_vertex_faces() {
        vfirst_.assign(m_.vertices.size() + 1, 0);
        for (const auto& f : m_.faces)
            for (auto v : f)
                ++vfirst_[v + 1];
        for (std::size_t v = 0; v + 1 < vfirst_.size(); ++v)
            vfirst_[v + 1] += vfirst_[v];
        vface_.resize(vfirst_.back());
        std::vector<std::uint32_t> fill(vfirst_.begin(), vfirst_.end() - 1);
        for (std::uint32_t f = 0; f < m_.faces.size(); ++f)
            for (auto v : m_.faces[f])
                vface_[fill[v]++] = f;
    }

    // A face at an ∞-point, removed only for its ∞-points / ∞-edges, with surface and ∞
    // vertices, no ∞-edge between two surface vertices and no surface–∞ edge over max_len.
    bool qualifies(const std::array<std::uint32_t, 3>& t, std::uint8_t c) const {
        int nout = 0;
        for (auto v : t)
            nout += out_v(v);
        bool ok = (c & kInfPoint) && (c & ~(kInfPoint | kInfEdge)) == 0 && nout > 0 && nout < 3;
        for (int i = 0; i < 3 && ok; ++i) {
            const std::uint32_t a = t[i], b = t[(i + 1) % 3];
            if (out_v(a) != out_v(b)) {
                ok = len(a, b) <= max_len_;
            } else if (!out_v(a)) {
                ok = !is_inf_edge(a, b);
            }
        }
        return ok;
    }

    // Steep surface–∞ edges (max_slope > 0): the halfway z would be a guess.
    bool too_steep(std::uint32_t a, std::uint32_t b, std::uint32_t o) const {
        if (!(max_slope_ > 0))
            return false;
        auto steep = [&](std::uint32_t u, std::uint32_t v) {
            const auto &P = m_.vertices[u], &Q = m_.vertices[v];
            return std::fabs(P.z - Q.z) > max_slope_ * std::hypot(P.x - Q.x, P.y - Q.y);
        };
        return steep(a, o) || steep(b, o);
    }

    // The foot at (or next to) the surface point: nothing to gain, no sliver.
    bool foot_at_surface(std::uint32_t a, std::uint32_t b, std::uint32_t o) {
        return foot_ && (split_point(a, o).t < foot_min_t_ || split_point(b, o).t < foot_min_t_);
    }

    // The kept pieces must stay ccw after rounding the midpoints (exact test).
    bool pieces_ccw(std::uint32_t a, std::uint32_t b, std::uint32_t o) {
        const SplitPoint spb = split_point(b, o);
        const SplitPoint spa = split_point(o, a);
        const double bx = spb.x, by = spb.y, ax = spa.x, ay = spa.y;
        const auto& A = m_.vertices[a];
        const auto& B = m_.vertices[b];
        const auto& O = m_.vertices[o];
        return out_v(o) ? geom::orient2d(A.x, A.y, B.x, B.y, bx, by) > 0 &&
                              geom::orient2d(A.x, A.y, bx, by, ax, ay) > 0
                        : geom::orient2d(O.x, O.y, ax, ay, bx, by) > 0;
    }

    // Face (a, b, o) cut at the midpoints mb on b–o and ma on o–a: the surface side kept.
    void split_face(std::uint32_t a, std::uint32_t b, std::uint32_t o, std::uint8_t c) {
        ++nsplit_;
        const std::uint32_t mb = midpoint(out_v(o) ? b : o, out_v(o) ? o : b);
        const std::uint32_t ma = midpoint(out_v(o) ? a : o, out_v(o) ? o : a);
        if (out_v(o)) { // a, b surface: keep the trapezoid a, b, mb, ma
            face(a, b, mb, kKeep);
            face(a, mb, ma, kKeep);
            face(ma, mb, o, c);
        } else { // o surface: keep the triangle o, ma, mb
            face(o, ma, mb, kKeep);
            face(ma, a, b, c);
            face(ma, b, mb, c);
        }
    }

    // The descent of the surface at sv towards iv: −∇z · (i − s)/|i − s|, ∇z the
    // least-squares gradient of the plane through s and its surface neighbours (each counted
    // once per face it shares with s); 0 when not determined or not descending.
    double descent(std::uint32_t sv, std::uint32_t iv) const {
        if (!foot_)
            return 0.0;
        const auto &S = m_.vertices[sv], &I = m_.vertices[iv];
        double sxx = 0, sxy = 0, syy = 0, sxz = 0, syz = 0;
        for (std::uint32_t k = vfirst_[sv]; k < vfirst_[sv + 1]; ++k)
            for (auto w : m_.faces[vface_[k]]) {
                if (w == sv || out_v(w))
                    continue;
                const auto& W = m_.vertices[w];
                const double dx = W.x - S.x, dy = W.y - S.y, dz = W.z - S.z;
                sxx += dx * dx;
                sxy += dx * dy;
                syy += dy * dy;
                sxz += dx * dz;
                syz += dy * dz;
            }
        const double det = sxx * syy - sxy * sxy;
        if (!(det > 1e-12 * (sxx + syy) * (sxx + syy)))
            return 0.0;
        const double gx = (sxz * syy - syz * sxy) / det, gy = (syz * sxx - sxz * sxy) / det;
        const double ix = I.x - S.x, iy = I.y - S.y, il = std::hypot(ix, iy);
        if (!(il > 0))
            return 0.0;
        const double g = -(gx * ix + gy * iy) / il;
        return g > 0 ? g : 0.0;
    }

    // The split point on surface–∞ edge u–v: half-way, or with a known descent g where the
    // surface, extrapolated from the surface end, reaches the ∞ end's level (the wall's foot)
    // if that is nearer; z on the edge. One computation per edge, shared by the orientation
    // test and, once the edge is split, by both faces.
    SplitPoint& split_point(std::uint32_t u, std::uint32_t v) {
        const std::uint32_t sv = out_v(u) ? v : u, iv = out_v(u) ? u : v;
        const Key k = ukey(sv, iv);
        if (auto it = where_.find(k); it != where_.end())
            return it->second;
        const auto &p = m_.vertices[sv], &q = m_.vertices[iv];
        SplitPoint c{0.5 * (p.x + q.x), 0.5 * (p.y + q.y), 0.5 * (p.z + q.z), 0.5};
        if (foot_) {
            // at i's level already: the foot is at s; else h / g along the edge when the
            // surface descends towards i, half-way when it does not
            const double g = p.z > q.z ? descent(sv, iv) : 0.0;
            const double t = !(p.z > q.z) ? 0.0
                             : g > 0      ? std::min(0.5, (p.z - q.z) / (g * len(sv, iv)))
                                          : 0.5;
            if (t < 0.5) {
                c.x = p.x + t * (q.x - p.x);
                c.y = p.y + t * (q.y - p.y);
                c.z = p.z + t * (q.z - p.z);
                c.t = t;
            }
        }
        return where_.emplace(k, c).first->second;
    }

    // The new vertex at the split point of edge sv–iv (made when first needed).
    std::uint32_t midpoint(std::uint32_t sv, std::uint32_t iv) {
        SplitPoint& sp = split_point(sv, iv);
        if (sp.vertex == UINT32_MAX) {
            PathPoint c;
            c.x = sp.x;
            c.y = sp.y;
            c.z = sp.z;
            c.steiner = true;
            sp.vertex = static_cast<std::uint32_t>(r_.vertices.size());
            r_.vertices.push_back(c);
        }
        return sp.vertex;
    }

    void face(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint8_t k) {
        r_.faces.push_back({a, b, c});
        rcls_.push_back(k);
    }

    const MeshData& m_;
    const double max_len_, max_slope_;
    const bool foot_;
    const double foot_min_t_;
    const std::vector<std::uint8_t> lone_;
    const EdgeTags tags_;
    std::vector<std::uint32_t> vfirst_, vface_;
    std::map<Key, SplitPoint> where_;
    MeshData r_;
    std::vector<std::uint8_t> rcls_;
    std::uint64_t nsplit_ = 0;
};

} // namespace

MeshData split_half_way(const MeshData& m, std::vector<std::uint8_t>& cls, double max_len,
                        std::uint64_t* split, double max_slope, const FootSplit& fs) {
    SCANPATH_ASSERT(cls.size() == m.faces.size(), "split_half_way: one flag per face");
    HalfWaySplitter sp(m, max_len, max_slope, fs);
    for (std::size_t f = 0; f < m.faces.size(); ++f)
        sp.add_face(f, cls[f]);
    sp.add_edges();
    cls = std::move(sp.classes());
    if (split)
        *split = sp.faces_split();
    return std::move(sp.mesh());
}

namespace {

// bnd: the boundary half-edges (no twin) sorted by (source, target), when the caller has
// them; else found here.
std::vector<std::vector<std::uint32_t>> boundary_loops(const Faces& faces, const HalfEdges& he,
                                                       std::optional<std::vector<Key>> given) {
    std::vector<Key> bnd;
    if (given) {
        bnd = std::move(*given);
    } else {
        for (const auto& [a, b, f] : he.h)
            if (he.face(b, a) == UINT32_MAX)
                bnd.emplace_back(a, b);
        std::sort(bnd.begin(), bnd.end());
    }
    std::vector<std::uint8_t> used(bnd.size(), 0);
    auto index_of = [&](std::uint32_t a, std::uint32_t b) {
        auto it = std::lower_bound(bnd.begin(), bnd.end(), Key{a, b});
        SCANPATH_ASSERT(it != bnd.end() && *it == Key(a, b), "boundary_loops: lost half-edge");
        return static_cast<std::size_t>(it - bnd.begin());
    };
    auto third = [&](std::uint32_t f, std::uint32_t a, std::uint32_t b) {
        for (auto v : faces[f])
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
            std::uint32_t w = third(f, u, v); // face (u, v, w): next half-edge v → w
            std::size_t g2 = 0;
            while (he.face(w, v) != UINT32_MAX) {
                SCANPATH_ASSERT(++g2 <= faces.size(), "boundary_loops: rotation runaway");
                f = he.face(w, v);
                w = third(f, w, v);
            }
            k = index_of(v, w);
        }
        loops.push_back(std::move(loop));
    }
    return loops;
}

} // namespace

std::vector<std::vector<std::uint32_t>> boundary_loops(const MeshData& m) {
    return boundary_loops(m.faces, HalfEdges(m));
}

std::vector<std::uint8_t> small_components(const MeshData& m, std::size_t min_faces) {
    const std::size_t nf = m.faces.size();
    std::vector<std::uint32_t> parent(nf);
    for (std::size_t f = 0; f < nf; ++f)
        parent[f] = static_cast<std::uint32_t>(f);
    auto find = [&](std::uint32_t f) {
        while (parent[f] != f)
            f = parent[f] = parent[parent[f]];
        return f;
    };
    // faces sharing an edge: sort the (smaller, larger vertex, face) triples
    std::vector<std::array<std::uint32_t, 3>> ends;
    ends.reserve(3 * nf);
    for (std::size_t f = 0; f < nf; ++f)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t a = m.faces[f][k], b = m.faces[f][(k + 1) % 3];
            ends.push_back({std::min(a, b), std::max(a, b), static_cast<std::uint32_t>(f)});
        }
    std::sort(ends.begin(), ends.end());
    for (std::size_t i = 1; i < ends.size(); ++i)
        if (ends[i][0] == ends[i - 1][0] && ends[i][1] == ends[i - 1][1]) {
            const std::uint32_t x = find(ends[i][2]), y = find(ends[i - 1][2]);
            if (x != y)
                parent[std::max(x, y)] = std::min(x, y);
        }
    std::vector<std::uint32_t> size(nf, 0);
    for (std::size_t f = 0; f < nf; ++f)
        ++size[find(static_cast<std::uint32_t>(f))];
    std::vector<std::uint8_t> drop(nf, 0);
    for (std::size_t f = 0; f < nf; ++f)
        drop[f] = size[find(static_cast<std::uint32_t>(f))] < min_faces;
    return drop;
}

namespace {

// The vertices of a mesh in local coordinates (relative to vertex 0) on a grid of square
// cells: a dense cell table (counting sort) when the cells are few enough, else (a few
// far-flung vertices) a sorted list. For the empty-triangle test of fill_notches.
class VertexGrid {
public:
    VertexGrid(const MeshData& m, double cell_size)
        : m_(m), h_(cell_size), ox_(m.vertices[0].x), oy_(m.vertices[0].y) {
        const std::size_t nv = m.vertices.size();
        for (std::uint32_t v = 0; v < nv; ++v) {
            const auto c = cell(X(v), Y(v));
            if (v == 0 || c.first < cx0_)
                cx0_ = c.first;
            if (v == 0 || c.first > cx1_)
                cx1_ = c.first;
            if (v == 0 || c.second < cy0_)
                cy0_ = c.second;
            if (v == 0 || c.second > cy1_)
                cy1_ = c.second;
        }
        const double ncells =
            (static_cast<double>(cx1_ - cx0_) + 1) * (static_cast<double>(cy1_ - cy0_) + 1);
        dense_ = ncells <= 8.0 * static_cast<double>(nv) + 1024;
        gw_ = cx1_ - cx0_ + 1;
        if (dense_)
            build_table(static_cast<std::size_t>(ncells));
        else
            build_list();
    }

    double X(std::uint32_t v) const { return m_.vertices[v].x - ox_; }
    double Y(std::uint32_t v) const { return m_.vertices[v].y - oy_; }

    double orient(std::uint32_t a, std::uint32_t b, std::uint32_t c) const {
        return geom::orient2d(X(a), Y(a), X(b), Y(b), X(c), Y(c));
    }

    // a, b, c ccw; true when no other vertex lies in the closed triangle.
    bool empty_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) const {
        const double x0 = std::min({X(a), X(b), X(c)}), x1 = std::max({X(a), X(b), X(c)});
        const double y0 = std::min({Y(a), Y(b), Y(c)}), y1 = std::max({Y(a), Y(b), Y(c)});
        const auto c0 = cell(x0, y0), c1 = cell(x1, y1);
        auto blocks = [&](std::uint32_t p) {
            if (p == a || p == b || p == c)
                return false;
            const double px = X(p), py = Y(p);
            if (px < x0 || px > x1 || py < y0 || py > y1)
                return false;
            return orient(a, b, p) >= 0 && orient(b, c, p) >= 0 && orient(c, a, p) >= 0;
        };
        for (long long i = c0.first; i <= c1.first; ++i)
            for (long long j = c0.second; j <= c1.second; ++j)
                if (for_cell(i, j, blocks))
                    return false;
        return true;
    }

private:
    using Cell = std::pair<long long, long long>;

    Cell cell(double x, double y) const {
        return std::make_pair(static_cast<long long>(std::floor(x / h_)),
                              static_cast<long long>(std::floor(y / h_)));
    }

    std::size_t index(const Cell& c) const {
        return static_cast<std::size_t>((c.second - cy0_) * gw_ + (c.first - cx0_));
    }

    void build_table(std::size_t ncells) {
        const std::size_t nv = m_.vertices.size();
        cfirst_.assign(ncells + 1, 0);
        for (std::uint32_t v = 0; v < nv; ++v)
            ++cfirst_[index(cell(X(v), Y(v))) + 1];
        for (std::size_t k = 0; k + 1 < cfirst_.size(); ++k)
            cfirst_[k + 1] += cfirst_[k];
        cverts_.resize(nv);
        std::vector<std::uint32_t> fill(cfirst_.begin(), cfirst_.end() - 1);
        for (std::uint32_t v = 0; v < nv; ++v)
            cverts_[fill[index(cell(X(v), Y(v)))]++] = v;
    }

    void build_list() {
        const std::size_t nv = m_.vertices.size();
        list_.reserve(nv);
        for (std::uint32_t v = 0; v < nv; ++v)
            list_.emplace_back(cell(X(v), Y(v)), v);
        std::sort(list_.begin(), list_.end());
    }

    // f(v) for the vertices of cell (i, j) until it returns true; whether it did.
    template <class F> bool for_cell(long long i, long long j, F&& f) const {
        if (dense_) {
            if (i < cx0_ || i > cx1_ || j < cy0_ || j > cy1_)
                return false;
            const auto k = static_cast<std::size_t>((j - cy0_) * gw_ + (i - cx0_));
            for (std::uint32_t q = cfirst_[k]; q < cfirst_[k + 1]; ++q)
                if (f(cverts_[q]))
                    return true;
            return false;
        }
        const Cell key{i, j};
        auto lo = std::lower_bound(list_.begin(), list_.end(), key,
                                   [](const auto& e, const Cell& kk) { return e.first < kk; });
        for (auto it = lo; it != list_.end() && it->first == key; ++it)
            if (f(it->second))
                return true;
        return false;
    }

    const MeshData& m_;
    const double h_, ox_, oy_;
    long long cx0_ = 0, cx1_ = 0, cy0_ = 0, cy1_ = 0, gw_ = 0;
    bool dense_ = true;
    std::vector<std::uint32_t> cfirst_, cverts_;
    std::vector<std::pair<Cell, std::uint32_t>> list_; // sorted by cell, then vertex
};

// The directed half-edges in use: those of the kept faces and those of added triangles.
struct UsedHalfEdges {
    const HalfEdges& base;
    std::set<std::pair<std::uint32_t, std::uint32_t>> added;
    bool operator()(std::uint32_t a, std::uint32_t b) const {
        return base.face(a, b) != UINT32_MAX || added.count({a, b}) > 0;
    }
    void add(std::uint32_t u, std::uint32_t w, std::uint32_t v) {
        added.insert({u, w});
        added.insert({w, v});
        added.insert({v, u});
    }
};

// Fills the notches of one boundary loop (fill_notches in boundary.hpp), appending the
// triangles to `added`, until no reflex corner qualifies.
void fill_loop_notches(std::vector<std::uint32_t> loop, const VertexGrid& g, UsedHalfEdges& used,
                       double l2max, std::vector<std::array<std::uint32_t, 3>>& added) {
    std::size_t guard = 0;
    bool changed = true;
    while (changed && loop.size() >= 3) {
        changed = false;
        for (std::size_t k = 0; k < loop.size() && loop.size() >= 3; ++k) {
            SCANPATH_ASSERT(++guard < 100 * (loop.size() + 10) * 10, "fill_notches: runaway");
            const std::size_t n = loop.size();
            const std::uint32_t u = loop[(k + n - 1) % n], v = loop[k], w = loop[(k + 1) % n];
            if (u == w || g.orient(u, v, w) >= 0)
                continue;
            const double dx = g.X(u) - g.X(w), dy = g.Y(u) - g.Y(w);
            if (dx * dx + dy * dy > l2max)
                continue;
            if (used(u, w) || used(w, v) || used(v, u))
                continue;
            if (!g.empty_triangle(u, w, v))
                continue;
            added.push_back({u, w, v});
            used.add(u, w, v);
            loop.erase(loop.begin() + static_cast<std::ptrdiff_t>(k));
            changed = true;
            if (k > 0)
                --k; // look at u again (its next changed)
        }
    }
}

} // namespace

std::vector<std::array<std::uint32_t, 3>>
fill_notches(const MeshData& m, const std::vector<std::uint8_t>& keep, double max_edge) {
    std::vector<std::array<std::uint32_t, 3>> added;
    if (!(max_edge > 0) || m.vertices.empty())
        return added;
    const HalfEdges used_base(m.faces, m.vertices.size(), &keep);
    UsedHalfEdges used{used_base, {}};
    const VertexGrid grid(m, max_edge); // cell = max_edge
    const double l2max = max_edge * max_edge;
    for (auto& loop : boundary_loops(m.faces, used_base))
        fill_loop_notches(std::move(loop), grid, used, l2max, added);
    return added;
}

} // namespace scanpath::trim
