#include "scanpath/features/feature_graph.hpp"

#include "scanpath/core/parallel.hpp"
#include "scanpath/geom/segment_crossings.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numeric>
#include <queue>
#include <tuple>
#include <unordered_set>

namespace scanpath::features {

namespace {

constexpr double kPi = 3.14159265358979323846;

double median(std::vector<double> v) {
    if (v.empty())
        return 0;
    const std::size_t m = v.size() / 2;
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(m), v.end());
    return v[m];
}

double seg_dist(const std::array<double, 2>& p, const std::array<double, 2>& a,
                const std::array<double, 2>& b) {
    const double ux = b[0] - a[0], uy = b[1] - a[1];
    const double l2 = ux * ux + uy * uy;
    double t = l2 > 0 ? ((p[0] - a[0]) * ux + (p[1] - a[1]) * uy) / l2 : 0;
    t = std::clamp(t, 0.0, 1.0);
    const double dx = p[0] - a[0] - t * ux, dy = p[1] - a[1] - t * uy;
    return std::sqrt(dx * dx + dy * dy);
}

double dist3(const PathPoint& p, const std::array<double, 3>& q) {
    const double dx = p.x - q[0], dy = p.y - q[1], dz = p.z - q[2];
    return std::sqrt(dx * dx + dy * dy + dz * dz);
}

int kind_index(FeatureKind k) {
    return k == FeatureKind::Upper ? 0 : 1;
}

struct UnionFind {
    std::vector<std::uint32_t> p;
    explicit UnionFind(std::size_t n) : p(n) { std::iota(p.begin(), p.end(), 0u); }
    std::uint32_t find(std::uint32_t x) {
        while (p[x] != x)
            x = p[x] = p[p[x]];
        return x;
    }
    void unite(std::uint32_t a, std::uint32_t b) {
        a = find(a);
        b = find(b);
        if (a != b)
            p[std::max(a, b)] = std::min(a, b);
    }
};

// Points by uniform grid cell: the cells sorted, each cell's points in insertion order. A
// lookup structure only (never iterated for output).
class CellIndex {
public:
    using Cell = std::pair<long long, long long>;
    using Xyz = std::array<double, 3>;
    void add(Cell c, std::uint32_t v, const PathPoint& p) {
        items_.push_back({c, v, {p.x, p.y, p.z}});
    }
    void build() {
        std::stable_sort(items_.begin(), items_.end(),
                         [](const auto& x, const auto& y) { return x.cell < y.cell; });
        pts_.resize(items_.size());
        xyz_.resize(items_.size());
        for (std::size_t k = 0; k < items_.size(); ++k) {
            if (k == 0 || items_[k].cell != items_[k - 1].cell) {
                cells_.push_back(items_[k].cell);
                begin_.push_back(static_cast<std::uint32_t>(k));
            }
            pts_[k] = items_[k].v;
            xyz_[k] = items_[k].xyz;
        }
        begin_.push_back(static_cast<std::uint32_t>(items_.size()));
        items_.clear();
        items_.shrink_to_fit();
    }
    // The items of the cells (cx, cy) with cy_lo <= cy <= cy_hi, as item positions [first,
    // last): cells sort by (x, y), so one row's cells and their points are consecutive.
    std::pair<std::size_t, std::size_t> find_row(long long cx, long long cy_lo,
                                                 long long cy_hi) const {
        auto it = std::lower_bound(cells_.begin(), cells_.end(), Cell{cx, cy_lo});
        auto last = it;
        while (last != cells_.end() && *last <= Cell{cx, cy_hi})
            ++last;
        return {begin_[static_cast<std::size_t>(it - cells_.begin())],
                begin_[static_cast<std::size_t>(last - cells_.begin())]};
    }
    std::uint32_t point(std::size_t k) const { return pts_[k]; }
    // x, y, z of item k (a copy kept in cell order: the scans read memory in order)
    const Xyz& xyz(std::size_t k) const { return xyz_[k]; }

private:
    struct Item {
        Cell cell;
        std::uint32_t v;
        Xyz xyz;
    };
    std::vector<Item> items_;
    std::vector<Cell> cells_;
    std::vector<std::uint32_t> begin_, pts_;
    std::vector<Xyz> xyz_;
};

// Vertex pair → verdict, open addressing with linear probing (one cache line per lookup, no
// node allocation). Lookups only; never iterated. Key 0 (the pair 0–0) is never stored.
class PairCache {
public:
    PairCache() : keys_(1u << 12, 0), vals_(1u << 12, 0) {}
    // The stored verdict of key, or nullptr.
    const std::uint8_t* find(std::uint64_t key) const {
        for (std::size_t k = slot(key);; k = (k + 1) & (keys_.size() - 1)) {
            if (keys_[k] == key)
                return &vals_[k];
            if (keys_[k] == 0)
                return nullptr;
        }
    }
    void insert(std::uint64_t key, bool v) {
        if (2 * (n_ + 1) > keys_.size())
            grow();
        std::size_t k = slot(key);
        while (keys_[k] != 0 && keys_[k] != key)
            k = (k + 1) & (keys_.size() - 1);
        n_ += keys_[k] == 0;
        keys_[k] = key;
        vals_[k] = v;
    }

private:
    std::size_t slot(std::uint64_t key) const {
        return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> 32) & (keys_.size() - 1);
    }
    void grow() {
        std::vector<std::uint64_t> ok(keys_.size() * 2, 0);
        std::vector<std::uint8_t> ov(keys_.size() * 2, 0);
        ok.swap(keys_);
        ov.swap(vals_);
        n_ = 0;
        for (std::size_t k = 0; k < ok.size(); ++k)
            if (ok[k] != 0)
                insert(ok[k], ov[k] != 0);
    }
    std::vector<std::uint64_t> keys_;
    std::vector<std::uint8_t> vals_;
    std::size_t n_ = 0;
};

std::uint64_t pair_key(std::uint32_t a, std::uint32_t b) {
    return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
}

} // namespace

double estimate_path_spacing(const EditableTriangulation& tri) {
    std::vector<double> d;
    std::vector<double> all;
    bool any_path = false;
    const std::size_t nv = tri.vertex_count();
    // Per vertex v, the smallest distance to a path (or ∞) edge p-q of a triangle (v, p, q)
    // whose edges at v are free: one pass over the triangles (the minimum over v's star).
    // Paths as components of the path and ∞-edges (union-find): on dense noisy data a path's
    // samples zig-zag, and a triangle (v, p, q) with p–q a few samples along v's own path
    // would count the jitter, not the spacing.
    std::vector<std::uint32_t> comp(nv);
    std::iota(comp.begin(), comp.end(), 0u);
    auto find = [&](std::uint32_t a) {
        while (comp[a] != a) {
            comp[a] = comp[comp[a]];
            a = comp[a];
        }
        return a;
    };
    for (std::uint32_t t = 0; t < tri.triangle_count(); ++t) {
        const auto& f = tri.tri(t);
        for (int j = 0; j < 3; ++j) {
            const EdgeKind k = tri.edge_kind(t, j); // the edge opposite f[j]
            if (k != EdgeKind::Path && k != EdgeKind::Inf)
                continue;
            const std::uint32_t a = find(f[(j + 1) % 3]), b = find(f[(j + 2) % 3]);
            if (a != b)
                comp[std::max(a, b)] = std::min(a, b);
        }
    }
    std::vector<double> best(nv, -1);
    for (std::uint32_t t = 0; t < tri.triangle_count(); ++t) {
        const auto& f = tri.tri(t);
        for (int j = 0; j < 3; ++j) {
            const std::uint32_t v = f[j];
            if (tri.point(v).inf)
                continue;
            const int jn = (j + 1) % 3, jp = (j + 2) % 3;
            const EdgeKind kpq = tri.edge_kind(t, j); // p → q
            if (kpq != EdgeKind::Path && kpq != EdgeKind::Inf)
                continue;
            any_path = true;
            const EdgeKind kqv = tri.edge_kind(t, jn); // q → v
            const EdgeKind kvp = tri.edge_kind(t, jp); // v → p
            if (kqv == EdgeKind::Path || kvp == EdgeKind::Path || kqv == EdgeKind::Inf ||
                kvp == EdgeKind::Inf || find(v) == find(f[jn]))
                continue;
            const double dd = seg_dist(tri.xy(v), tri.xy(f[jn]), tri.xy(f[jp]));
            if (best[v] < 0 || dd < best[v])
                best[v] = dd;
        }
    }
    for (std::uint32_t v = 0; v < nv; ++v)
        if (best[v] > 0 && tri.vertex_triangle(v) != kNone)
            d.push_back(best[v]);
    if (any_path && !d.empty())
        return median(std::move(d));
    // Fallback: every edge of every star, in the same order (only needed here).
    for (std::uint32_t v = 0; v < nv; ++v) {
        if (tri.point(v).inf || tri.vertex_triangle(v) == kNone)
            continue;
        tri.for_each_star(v, [&](std::uint32_t t) {
            const auto& f = tri.tri(t);
            int j = 0;
            while (f[j] != v)
                ++j;
            const auto &A = tri.xy(v), &B = tri.xy(f[(j + 1) % 3]);
            all.push_back(std::hypot(A[0] - B[0], A[1] - B[1]));
        });
    }
    return median(std::move(all));
}

bool is_outside_triangle(const EditableTriangulation& tri, std::uint32_t t) {
    const auto& f = tri.tri(t);
    for (int i = 0; i < 3; ++i)
        if (tri.point(f[i]).inf || tri.edge_kind(t, i) == EdgeKind::Inf)
            return true;
    return false;
}

bool connection_allowed(const EditableTriangulation& tri, std::uint32_t a, std::uint32_t b) {
    bool ok = true;
    tri.walk(a, b, {}, [&](const WalkEvent& e) {
        switch (e.type) {
        case WalkEvent::Triangle:
            if (is_outside_triangle(tri, e.t))
                ok = false;
            break;
        case WalkEvent::CrossEdge:
        case WalkEvent::AlongEdge: // along an edge: fine between inside and outside
            if (e.kind == EdgeKind::Inf || e.kind == EdgeKind::Boundary)
                ok = false;
            break;
        case WalkEvent::HitVertex:
            if (e.c != b && tri.point(e.c).inf)
                ok = false;
            break;
        case WalkEvent::LeftHull:
        case WalkEvent::EndInside:
            ok = false;
            break;
        }
        return ok;
    });
    return ok;
}

CreaseVerdict crease_test(const EditableTriangulation& tri, std::uint32_t a, std::uint32_t b,
                          FeatureKind kind, double spacing, double min_bend_deg) {
    const auto &A = tri.xy(a), &B = tri.xy(b);
    const double za = tri.point(a).z, zb = tri.point(b).z;
    const double ux = B[0] - A[0], uy = B[1] - A[1];
    const double len = std::hypot(ux, uy);
    if (!(len > 0) || !(spacing > 0))
        return CreaseVerdict::Undecided;
    const double nx = -uy / len, ny = ux / len; // left normal
    const double sign = kind == FeatureKind::Upper ? 1.0 : -1.0;
    const double min_bend = min_bend_deg * kPi / 180.0;
    // Per position: -1 no profile, 0 no bend, 1 bend. Offsets 1, 0.5, 2 spacings; the first
    // that shows the bend decides.
    auto position = [&](double t) {
        const std::array<double, 2> m{A[0] + t * ux, A[1] + t * uy};
        const double zm = za + t * (zb - za);
        const std::uint32_t from = t <= 0.5 ? a : b;
        bool have = false;
        for (double hf : {1.0, 0.5, 2.0}) {
            const double h = hf * spacing;
            double zl = 0, zr = 0;
            if (!tri.height_at(from, {m[0] + h * nx, m[1] + h * ny}, zl) ||
                !tri.height_at(from, {m[0] - h * nx, m[1] - h * ny}, zr))
                continue;
            have = true;
            if (sign * (std::atan((zm - zl) / h) - std::atan((zr - zm) / h)) >= min_bend)
                return 1;
        }
        return have ? 0 : -1;
    };
    const int e0 = position(0);
    if (e0 == 0)
        return CreaseVerdict::NoCrease;
    const int e1 = position(1);
    if (e1 == 0)
        return CreaseVerdict::NoCrease;
    int decided = 0, pass = 0;
    for (double t : {0.5, 0.25, 0.75}) {
        const int r = position(t);
        if (r < 0)
            continue;
        ++decided;
        pass += r;
    }
    if (decided == 0 && e0 < 0 && e1 < 0)
        return CreaseVerdict::Undecided;
    if (e0 == 0 || e1 == 0)
        return CreaseVerdict::NoCrease;
    return 2 * pass >= decided ? CreaseVerdict::Crease : CreaseVerdict::NoCrease;
}

namespace {

// The edges and counts of one kind's graphs (steps 1 and 2).
struct KindResult {
    std::vector<FeatureEdge> tree_edges, leaf_edges;
    FeatureGraphs counts; // the rejected_* and per-kind counts of this kind
};

// Steps 1 and 2 for the feature points P of one kind: the modified Prim trees over the
// candidate pairs within d_max, then the leaf connections. The two kinds share nothing but
// the degree array (a point has one kind), so they may run side by side.
class KindGraphBuilder {
  public:
    KindGraphBuilder(const EditableTriangulation& tri, const FeatureGraphOptions& opt,
                     double path_spacing, double dmax, int ki, const std::vector<std::uint32_t>& P,
                     std::vector<std::uint32_t>& degree, KindResult& out)
        : tri_(tri), opt_(opt), spacing_(path_spacing), dmax_(dmax), ki_(ki),
          kind_(ki == 0 ? FeatureKind::Upper : FeatureKind::Lower), P_(P), degree_(degree),
          out_(out), C_(out.counts), cos_turn_(std::cos(opt.max_turn_deg * kPi / 180)) {
        for (std::uint32_t v : P_)
            grid_.add(cell(v), v, tri_.point(v));
        grid_.build();
    }

    void build() {
        grow_trees();
        if (opt_.connect_leaves)
            connect_leaves();
    }

  private:
    // Uniform grid of cell size d_max over the x–y positions.
    std::pair<long long, long long> cell(std::uint32_t v) const {
        const auto& q = tri_.xy(v);
        return std::make_pair(static_cast<long long>(std::floor(q[0] / dmax_)),
                              static_cast<long long>(std::floor(q[1] / dmax_)));
    }

    // Direction test (cheap, before the walk): the pair runs along both points' crease
    // directions to within max_turn.
    bool along(std::uint32_t i, std::uint32_t j) const {
        if (!opt_.crease_dir)
            return true;
        const auto& D = *opt_.crease_dir;
        const auto &A = tri_.xy(i), &B = tri_.xy(j);
        const double ux = B[0] - A[0], uy = B[1] - A[1];
        const double l = std::hypot(ux, uy);
        if (!(l > 0))
            return true;
        for (std::uint32_t e : {i, j}) {
            if (e >= D.size() || (D[e][0] == 0 && D[e][1] == 0))
                continue;
            if (std::fabs(ux * D[e][0] + uy * D[e][1]) < cos_turn_ * l)
                return false;
        }
        return true;
    }

    // Candidate test with a cache (pairs are tested once): direction, connection, crease.
    bool allowed(std::uint32_t i, std::uint32_t j) {
        const auto key = std::make_pair(std::min(i, j), std::max(i, j));
        if (const std::uint8_t* hit = cache_.find(pair_key(i, j)))
            return *hit != 0;
        if (!along(key.first, key.second)) {
            ++C_.rejected_direction;
            cache_.insert(pair_key(i, j), false);
            return false;
        }
        bool ok = connection_allowed(tri_, key.first, key.second);
        if (!ok) {
            ++C_.rejected_connection;
        } else if (opt_.crease_test) {
            const auto verdict = crease_test(tri_, key.first, key.second, kind_, spacing_,
                                             opt_.crease_angle_deg);
            if (verdict == CreaseVerdict::NoCrease) {
                ok = false;
                ++C_.rejected_crease;
            } else if (verdict == CreaseVerdict::Undecided) {
                ++C_.crease_undecided;
            }
        }
        cache_.insert(pair_key(i, j), ok);
        return ok;
    }

    // The points within d_max of v, by (distance, index): the 3 x 3 cells around v's, one
    // row of 3 cells at a time. The result lives until the next call.
    const std::vector<std::pair<double, std::uint32_t>>& candidates(std::uint32_t v) {
        cand_.clear();
        const auto c = cell(v);
        const PathPoint& p = tri_.point(v);
        for (long long dx = -1; dx <= 1; ++dx) {
            const auto [first, last] = grid_.find_row(c.first + dx, c.second - 1, c.second + 1);
            for (std::size_t k = first; k != last; ++k) {
                const std::uint32_t w = grid_.point(k);
                if (w == v)
                    continue;
                const double d = dist3(p, grid_.xyz(k));
                if (d <= dmax_)
                    cand_.emplace_back(d, w);
            }
        }
        std::sort(cand_.begin(), cand_.end());
        return cand_;
    }

    // Step 1: modified Prim, a tree from each point not yet in one.
    void grow_trees() {
        std::vector<std::int32_t> tree_of(tri_.vertex_count(), -1);
        std::int32_t ntrees = 0;
        for (std::uint32_t start : P_) {
            if (tree_of[start] >= 0)
                continue;
            const std::int32_t id = ntrees++;
            tree_of[start] = id;
            if (grow_tree(start, id, tree_of))
                ++C_.trees[ki_];
            else
                ++C_.singletons[ki_];
        }
    }

    // Grow tree `id` from start by the shortest allowed candidate pair; true when it got an
    // edge.
    bool grow_tree(std::uint32_t start, std::int32_t id, std::vector<std::int32_t>& tree_of) {
        using Item = std::tuple<double, std::uint32_t, std::uint32_t>;
        std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
        for (const auto& [d, w] : candidates(start))
            heap.emplace(d, start, w);
        std::size_t added = 0;
        while (!heap.empty()) {
            const auto [d, i, j] = heap.top();
            heap.pop();
            if (tree_of[j] >= 0)
                continue;
            if (!allowed(i, j))
                continue;
            tree_of[j] = id;
            ++added;
            out_.tree_edges.push_back({std::min(i, j), std::max(i, j), kind_, d, false});
            ++degree_[i];
            ++degree_[j];
            for (const auto& [d2, w] : candidates(j))
                if (tree_of[w] < 0)
                    heap.emplace(d2, j, w);
        }
        return added > 0;
    }

    // Step 2: connect leaves (degree 1; a root with one child is one too), shortest pairs
    // first, each leaf once.
    void connect_leaves() {
        const std::size_t nv = tri_.vertex_count();
        std::vector<std::uint8_t> is_leaf(nv, 0), used(nv, 0);
        for (std::uint32_t v : P_)
            is_leaf[v] = degree_[v] == 1;
        std::vector<std::tuple<double, std::uint32_t, std::uint32_t>> pairs;
        for (std::uint32_t v : P_) {
            if (!is_leaf[v])
                continue;
            for (const auto& [d, w] : candidates(v))
                if (w > v && is_leaf[w])
                    pairs.emplace_back(d, v, w);
        }
        std::sort(pairs.begin(), pairs.end());
        std::unordered_set<std::uint64_t> existing; // lookups only
        for (const auto& e : out_.tree_edges)
            existing.insert(pair_key(e.a, e.b));
        for (const auto& [d, i, j] : pairs) {
            if (used[i] || used[j] || existing.count(pair_key(i, j)))
                continue;
            if (!allowed(i, j))
                continue;
            used[i] = used[j] = 1;
            out_.leaf_edges.push_back({i, j, kind_, d, true});
            ++C_.leaf_edges[ki_];
        }
    }

    const EditableTriangulation& tri_;
    const FeatureGraphOptions& opt_;
    const double spacing_, dmax_;
    const int ki_;
    const FeatureKind kind_;
    const std::vector<std::uint32_t>& P_;
    std::vector<std::uint32_t>& degree_;
    KindResult& out_;
    FeatureGraphs& C_;
    const double cos_turn_;
    PairCache cache_;
    CellIndex grid_;
    std::vector<std::pair<double, std::uint32_t>> cand_;
};

// Feature points per kind (surface points in some triangle), in vertex order.
void collect_feature_points(const EditableTriangulation& tri, std::vector<std::uint32_t> fp[2]) {
    for (std::uint32_t v = 0; v < tri.vertex_count(); ++v) {
        const auto& p = tri.point(v);
        if (p.feature == FeatureKind::None || p.inf || tri.vertex_triangle(v) == kNone)
            continue;
        fp[kind_index(p.feature)].push_back(v);
    }
}

// Both kinds' edges (tree edges, then leaf edges, each in kind order) and their counts in G:
// the same for any thread count.
std::vector<FeatureEdge> merge_kinds(const KindResult (&per_kind)[2], FeatureGraphs& G) {
    std::vector<FeatureEdge> tree_edges, leaf_edges;
    for (int ki = 0; ki < 2; ++ki) {
        const KindResult& K = per_kind[ki];
        tree_edges.insert(tree_edges.end(), K.tree_edges.begin(), K.tree_edges.end());
        leaf_edges.insert(leaf_edges.end(), K.leaf_edges.begin(), K.leaf_edges.end());
        G.trees[ki] = K.counts.trees[ki];
        G.singletons[ki] = K.counts.singletons[ki];
        G.leaf_edges[ki] = K.counts.leaf_edges[ki];
        G.rejected_connection += K.counts.rejected_connection;
        G.rejected_crease += K.counts.rejected_crease;
        G.rejected_direction += K.counts.rejected_direction;
        G.crease_undecided += K.counts.crease_undecided;
    }
    std::vector<FeatureEdge> all = tree_edges;
    all.insert(all.end(), leaf_edges.begin(), leaf_edges.end());
    return all;
}

// Step 3: crossings. Upper and lower edges that cross are both removed; of two crossing
// edges of one kind (possible with 3D distances and leaf connections) the longer goes.
// Returns per edge whether it is removed.
std::vector<std::uint8_t> remove_crossings(const EditableTriangulation& tri,
                                           const std::vector<FeatureEdge>& all, FeatureGraphs& G) {
    const std::size_t nv = tri.vertex_count();
    std::vector<std::array<double, 2>> xy(nv);
    for (std::uint32_t v = 0; v < nv; ++v)
        xy[v] = tri.xy(v);
    std::vector<geom::Seg> segs;
    segs.reserve(all.size());
    for (const auto& e : all)
        segs.push_back({e.a, e.b});
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    if (!segs.empty())
        geom::find_segment_crossings(xy, segs, {},
                                     [&](std::uint32_t i, std::uint32_t j, geom::CrossingKind) {
                                         pairs.emplace_back(i, j);
                                     });
    std::vector<std::uint8_t> removed(all.size(), 0);
    for (const auto& [i, j] : pairs)
        if (all[i].kind != all[j].kind) {
            G.removed_crossing_kinds += !removed[i] + !removed[j];
            removed[i] = removed[j] = 1;
        }
    for (const auto& [i, j] : pairs) {
        if (all[i].kind != all[j].kind || removed[i] || removed[j])
            continue;
        const std::uint32_t drop = std::tie(all[i].length, i) > std::tie(all[j].length, j) ? i : j;
        removed[drop] = 1;
        ++G.removed_crossing_same;
    }
    return removed;
}

// The edges left into G.edges, and the connected graphs per kind.
void keep_edges(const EditableTriangulation& tri, const std::vector<FeatureEdge>& all,
                const std::vector<std::uint8_t>& removed, FeatureGraphs& G) {
    const std::size_t nv = tri.vertex_count();
    UnionFind uf(nv);
    std::vector<std::uint8_t> touched(nv, 0);
    for (std::size_t k = 0; k < all.size(); ++k) {
        if (removed[k])
            continue;
        G.edges.push_back(all[k]);
        uf.unite(all[k].a, all[k].b);
        touched[all[k].a] = touched[all[k].b] = 1;
    }
    for (std::uint32_t v = 0; v < nv; ++v)
        if (touched[v] && uf.find(v) == v)
            ++G.graphs[kind_index(tri.point(v).feature)];
}

} // namespace

FeatureGraphs build_feature_graphs(const EditableTriangulation& tri,
                                   const FeatureGraphOptions& opt) {
    FeatureGraphs G;
    G.path_spacing = opt.path_spacing > 0 ? opt.path_spacing : estimate_path_spacing(tri);
    G.max_distance =
        opt.max_distance > 0 ? opt.max_distance : opt.max_distance_factor * G.path_spacing;
    std::vector<std::uint32_t> fp[2];
    collect_feature_points(tri, fp);
    G.points[0] = fp[0].size();
    G.points[1] = fp[1].size();
    if (!(G.max_distance > 0))
        return G;
    KindResult per_kind[2];
    std::vector<std::uint32_t> degree(tri.vertex_count(), 0);
    auto build_kind = [&](int ki) {
        if (!fp[ki].empty())
            KindGraphBuilder(tri, opt, G.path_spacing, G.max_distance, ki, fp[ki], degree,
                             per_kind[ki])
                .build();
    };
    if (opt.threads > 1 && !fp[0].empty() && !fp[1].empty()) {
        run_side_by_side([&] { build_kind(0); }, [&] { build_kind(1); });
    } else {
        build_kind(0);
        build_kind(1);
    }
    const std::vector<FeatureEdge> all = merge_kinds(per_kind, G);
    keep_edges(tri, all, remove_crossings(tri, all, G), G);
    return G;
}

} // namespace scanpath::features
