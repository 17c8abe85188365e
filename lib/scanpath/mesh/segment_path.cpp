#include "scanpath/mesh/segment_path.hpp"

#include "scanpath/core/errors.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <new>
#include <string>

namespace scanpath::mesh {

namespace {

// Indexed 4-ary min-heap on (key, node) with decrease-key: every node is in the heap at most
// once, so the heap holds only the search frontier.
// Zero-filled array from calloc: pages the search never touches cost nothing.
template <class T> class ZeroArray {
public:
    explicit ZeroArray(std::size_t n) : p_(static_cast<T*>(std::calloc(n ? n : 1, sizeof(T)))) {
        if (!p_)
            throw std::bad_alloc();
    }
    ~ZeroArray() { std::free(p_); }
    ZeroArray(const ZeroArray&) = delete;
    ZeroArray& operator=(const ZeroArray&) = delete;
    T& operator[](std::size_t i) { return p_[i]; }
    const T& operator[](std::size_t i) const { return p_[i]; }

private:
    T* p_;
};

class NodeHeap {
public:
    // pos_: 0 unseen, 1 settled, i + 2 at heap index i.
    static constexpr std::uint32_t kUnseen = 0, kDone = 1;
    explicit NodeHeap(std::size_t n) : pos_(n) {}
    bool seen(std::uint32_t node) const { return pos_[node] != kUnseen; }
    bool empty() const { return heap_.empty(); }
    std::uint32_t state(std::uint32_t node) const { return pos_[node]; }
    bool done(std::uint32_t node) const { return pos_[node] == kDone; }
    void reset(std::uint32_t node) { pos_[node] = kUnseen; }
    // Insert, or lower the key of a node in the heap.
    void push_or_decrease(std::uint32_t node, double key) {
        std::size_t i = 0;
        if (pos_[node] == kUnseen) {
            i = heap_.size();
            heap_.push_back({key, node});
        } else {
            i = pos_[node] - 2;
            heap_[i].key = key;
        }
        sift_up(i);
    }
    std::uint32_t pop() {
        const std::uint32_t top = heap_[0].node;
        pos_[top] = kDone;
        const Entry last = heap_.back();
        heap_.pop_back();
        if (!heap_.empty()) {
            heap_[0] = last;
            sift_down(0);
        }
        return top;
    }
    void clear_heap() {
        for (const auto& e : heap_)
            pos_[e.node] = kUnseen;
        heap_.clear();
    }

private:
    struct Entry {
        double key;
        std::uint32_t node;
    };
    static bool less(const Entry& a, const Entry& b) {
        return a.key < b.key || (a.key == b.key && a.node < b.node);
    }
    void sift_up(std::size_t i) {
        const Entry e = heap_[i];
        while (i > 0) {
            const std::size_t p = (i - 1) / 4;
            if (!less(e, heap_[p]))
                break;
            heap_[i] = heap_[p];
            pos_[heap_[i].node] = static_cast<std::uint32_t>(i + 2);
            i = p;
        }
        heap_[i] = e;
        pos_[e.node] = static_cast<std::uint32_t>(i + 2);
    }
    void sift_down(std::size_t i) {
        const Entry e = heap_[i];
        const std::size_t n = heap_.size();
        while (true) {
            const std::size_t c0 = 4 * i + 1;
            if (c0 >= n)
                break;
            std::size_t best = c0;
            for (std::size_t c = c0 + 1; c < std::min(c0 + 4, n); ++c)
                if (less(heap_[c], heap_[best]))
                    best = c;
            if (!less(heap_[best], e))
                break;
            heap_[i] = heap_[best];
            pos_[heap_[i].node] = static_cast<std::uint32_t>(i + 2);
            i = best;
        }
        heap_[i] = e;
        pos_[e.node] = static_cast<std::uint32_t>(i + 2);
    }
    ZeroArray<std::uint32_t> pos_;
    std::vector<Entry> heap_;
};

double dist(const Vec3d& a, const Vec3d& b) {
    const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
    return std::sqrt(dx * dx + dy * dy + dz * dz);
}

} // namespace

PartitionGraph::PartitionGraph(const MeshData& mesh, const SegmentTopology& topo,
                               const std::vector<double>& curvature, const CutPathOptions& opt)
    : mesh_(mesh), topo_(topo), K_(curvature), beta_(opt.curvature_weight), nv_(topo.n_vertices) {
    SCANPATH_ASSERT(K_.size() == nv_, "curvature size");
    SCANPATH_ASSERT(!opt.edge_partition || opt.min_interval > 0, "min_interval must be > 0");
    const std::size_t ne = topo.n_edges();
    edge_node_start_.assign(ne + 1, 0);
    std::uint64_t total = 0;
    const std::uint64_t cap = std::max(1u, opt.max_intervals);
    for (std::size_t e = 0; e < ne; ++e) {
        edge_node_start_[e] = static_cast<std::uint32_t>(total);
        std::uint64_t n = 1;
        if (opt.edge_partition) {
            const auto& a = mesh.vertices[topo.edges[e][0]];
            const auto& b = mesh.vertices[topo.edges[e][1]];
            const double L = std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) +
                                       (a.z - b.z) * (a.z - b.z));
            const double q = std::floor(L / opt.min_interval);
            n = q < 1 ? 1 : q >= static_cast<double>(cap) ? cap : static_cast<std::uint64_t>(q);
        }
        total += n - 1;
        if (total + nv_ >= kNone)
            throw std::runtime_error("edge partition too fine: more than 4e9 graph nodes "
                                     "(raise --min-interval)");
    }
    edge_node_start_[ne] = static_cast<std::uint32_t>(total);
    n_nodes_ = nv_ + total;
    double kmin = 0;
    for (std::size_t v = 0; v < K_.size(); ++v)
        kmin = v == 0 ? K_[v] : std::min(kmin, K_[v]);
    c_min_ = std::exp(exponent(kmin));
}

void PartitionGraph::locate(std::uint32_t node, std::uint32_t& edge, std::uint32_t& k,
                            std::uint32_t& n) const {
    SCANPATH_ASSERT(node >= nv_ && node < n_nodes_, "not an edge node");
    const std::uint32_t i = node - nv_;
    // The last edge whose start is <= i and that has inner nodes.
    auto it = std::upper_bound(edge_node_start_.begin(), edge_node_start_.end(), i);
    edge = static_cast<std::uint32_t>(it - edge_node_start_.begin()) - 1;
    k = i - edge_node_start_[edge] + 1;
    n = intervals(edge);
}

std::uint32_t PartitionGraph::edge_node(std::uint32_t edge, std::uint32_t k) const {
    const std::uint32_t n = intervals(edge);
    if (k == 0)
        return topo_.edges[edge][0];
    if (k >= n)
        return topo_.edges[edge][1];
    return nv_ + edge_node_start_[edge] + k - 1;
}

Vec3d PartitionGraph::position(std::uint32_t node) const {
    if (node < nv_) {
        const auto& p = mesh_.vertices[node];
        return {p.x, p.y, p.z};
    }
    std::uint32_t e = 0, k = 0, n = 1;
    locate(node, e, k, n);
    const auto& a = mesh_.vertices[topo_.edges[e][0]];
    const auto& b = mesh_.vertices[topo_.edges[e][1]];
    const double t = static_cast<double>(k) / n;
    return {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.z + (b.z - a.z) * t};
}

double PartitionGraph::curvature(std::uint32_t node) const {
    if (node < nv_)
        return K_[node];
    std::uint32_t e = 0, k = 0, n = 1;
    locate(node, e, k, n);
    const double t = static_cast<double>(k) / n;
    return K_[topo_.edges[e][0]] * (1 - t) + K_[topo_.edges[e][1]] * t;
}

double PartitionGraph::cost_factor(std::uint32_t node) const {
    return std::exp(exponent(curvature(node)));
}

namespace {

// Emits the neighbours of a node, each as (edge, k) with k in 0..n on that edge.
template <class Emit>
void for_each_neighbor(const PartitionGraph& g, const SegmentTopology& topo, std::uint32_t node,
                       Emit&& emit) {
    if (g.is_vertex(node)) {
        const std::uint32_t v = node;
        for (auto it = topo.vertex_faces_begin(v); it != topo.vertex_faces_end(v); ++it) {
            for (auto e : topo.face_edges[*it]) {
                const std::uint32_t n = g.intervals(e);
                if (topo.edges[e][0] == v)
                    emit(e, 1u, n);
                else if (topo.edges[e][1] == v)
                    emit(e, n - 1, n);
                else
                    for (std::uint32_t k = 1; k < n; ++k)
                        emit(e, k, n);
            }
        }
        return;
    }
    std::uint32_t e = 0, k = 0, n = 1;
    g.locate(node, e, k, n);
    emit(e, k - 1, n);
    emit(e, k + 1, n);
    const auto a = topo.edges[e][0], b = topo.edges[e][1];
    for (auto it = topo.edge_faces_begin(e); it != topo.edge_faces_end(e); ++it) {
        bool opposite_done = false;
        for (auto e2 : topo.face_edges[*it]) {
            if (e2 == e)
                continue;
            const std::uint32_t n2 = g.intervals(e2);
            for (std::uint32_t j = 0; j <= n2; ++j) {
                if (j == 0 || j == n2) {
                    const auto m = topo.edges[e2][j == 0 ? 0 : 1];
                    if (m == a || m == b)
                        continue;
                    if (opposite_done) // the vertex opposite e, shared by both other edges
                        continue;
                    opposite_done = true;
                }
                emit(e2, j, n2);
            }
        }
    }
}

} // namespace

void PartitionGraph::neighbors(std::uint32_t node, std::vector<std::uint32_t>& out) const {
    out.clear();
    for_each_neighbor(*this, topo_, node, [&](std::uint32_t e, std::uint32_t k, std::uint32_t) {
        out.push_back(edge_node(e, k));
    });
}

void PartitionGraph::neighbors(std::uint32_t node, std::vector<Neighbor>& out) const {
    out.clear();
    for_each_neighbor(*this, topo_, node, [&](std::uint32_t e, std::uint32_t k, std::uint32_t n) {
        const auto va = topo_.edges[e][0], vb = topo_.edges[e][1];
        const auto& a = mesh_.vertices[va];
        const auto& b = mesh_.vertices[vb];
        if (k == 0) {
            out.push_back({va, {a.x, a.y, a.z}, K_[va]});
        } else if (k >= n) {
            out.push_back({vb, {b.x, b.y, b.z}, K_[vb]});
        } else {
            const double t = static_cast<double>(k) / n;
            out.push_back({nv_ + edge_node_start_[e] + k - 1,
                           {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.z + (b.z - a.z) * t},
                           K_[va] * (1 - t) + K_[vb] * t});
        }
    });
}

CutPath shortest_cut_path(const PartitionGraph& g, const std::vector<std::uint32_t>& control,
                          bool closed) {
    CutPath path;
    if (control.empty())
        return path;
    const std::size_t N = g.n_nodes();
    // dist_to and pred are valid only for nodes the heap has seen.
    ZeroArray<double> dist_to(N);
    ZeroArray<std::uint32_t> pred(N);
    NodeHeap open(N);
    std::vector<std::uint32_t> touched, rev;
    std::vector<PartitionGraph::Neighbor> nb;
    const double hscale = 2 * g.min_cost_factor();
    const std::size_t n_legs = closed ? control.size() : control.size() - 1;
    path.nodes.push_back(control[0]);
    for (std::size_t leg = 0; leg < n_legs; ++leg) {
        const std::uint32_t s = control[leg], t = control[(leg + 1) % control.size()];
        CutLeg L;
        L.from = s;
        L.to = t;
        L.first_node = path.nodes.size() - 1;
        if (s == t) {
            path.legs.push_back(L);
            continue;
        }
        const Vec3d pt = g.position(t);
        auto h = [&](std::uint32_t u) { return hscale * dist(g.position(u), pt); };
        dist_to[s] = 0;
        touched.push_back(s);
        open.push_or_decrease(s, h(s));
        bool found = false;
        while (!open.empty()) {
            const std::uint32_t u = open.pop();
            ++L.settled;
            if (u == t) {
                found = true;
                break;
            }
            const Vec3d pu = g.position(u);
            const double cu = g.cost_factor(u);
            g.neighbors(u, nb);
            for (const auto& q : nb) {
                const auto w = q.node;
                if (open.done(w))
                    continue;
                const Vec3d& pw = q.p;
                const double nd = dist_to[u] + dist(pu, pw) * (cu + g.cost_of(q.K));
                const bool fresh = !open.seen(w);
                if (fresh || nd < dist_to[w]) {
                    if (fresh)
                        touched.push_back(w);
                    dist_to[w] = nd;
                    pred[w] = u;
                    open.push_or_decrease(w, nd + hscale * dist(pw, pt));
                }
            }
        }
        if (!found)
            throw NoPathError(leg, "control points " + std::to_string(leg + 1) + " and " +
                                       std::to_string((leg + 1) % control.size() + 1) +
                                       " are not connected on the mesh (different components?)");
        L.cost = dist_to[t];
        rev.clear();
        for (std::uint32_t u = t; u != s; u = pred[u])
            rev.push_back(u);
        Vec3d prev = g.position(s);
        for (auto it = rev.rbegin(); it != rev.rend(); ++it) {
            const Vec3d p = g.position(*it);
            L.length += dist(prev, p);
            prev = p;
            path.nodes.push_back(*it);
        }
        path.length += L.length;
        path.cost += L.cost;
        path.legs.push_back(L);
        open.clear_heap();
        for (auto u : touched)
            open.reset(u);
        touched.clear();
    }
    return path;
}

} // namespace scanpath::mesh
