#include "scanpath/mesh/segment_labels.hpp"

#include "scanpath/core/errors.hpp"

#include <algorithm>
#include <boost/graph/boykov_kolmogorov_max_flow.hpp>
#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/property_map/property_map.hpp>
#include <boost/range/iterator_range.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace scanpath::mesh {

namespace {

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

Vec3d sub(const Vec3d& a, const Vec3d& b) {
    return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
Vec3d cross(const Vec3d& a, const Vec3d& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec3d& a, const Vec3d& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
Vec3d vpos(const MeshData& m, std::uint32_t v) {
    return {m.vertices[v].x, m.vertices[v].y, m.vertices[v].z};
}

// Where a path node sits: a vertex, or an inner point of an edge.
struct NodeSite {
    std::uint32_t vertex = kNone; // when a vertex
    std::uint32_t edge = kNone;   // when an inner edge point
};

NodeSite site_of(const PartitionGraph& g, std::uint32_t node) {
    NodeSite s;
    if (g.is_vertex(node)) {
        s.vertex = node;
    } else {
        std::uint32_t k = 0, n = 0;
        g.locate(node, s.edge, k, n);
    }
    return s;
}

bool edge_has(const SegmentTopology& t, std::uint32_t e, std::uint32_t v) {
    return t.edges[e][0] == v || t.edges[e][1] == v;
}

std::uint32_t find_edge(const SegmentTopology& t, std::uint32_t a, std::uint32_t b) {
    for (auto it = t.vertex_faces_begin(a); it != t.vertex_faces_end(a); ++it)
        for (auto e : t.face_edges[*it])
            if (edge_has(t, e, a) && edge_has(t, e, b))
                return e;
    return kNone;
}

bool face_has_vertex(const MeshData& m, std::uint32_t f, std::uint32_t v) {
    const auto& q = m.faces[f];
    return q[0] == v || q[1] == v || q[2] == v;
}

bool face_has_edge(const SegmentTopology& t, std::uint32_t f, std::uint32_t e) {
    const auto& fe = t.face_edges[f];
    return fe[0] == e || fe[1] == e || fe[2] == e;
}

struct CutSegment {
    std::uint32_t face;
    Vec3d p, q;
    NodeSite sp, sq;
};

using Graph =
    boost::compressed_sparse_row_graph<boost::directedS, boost::no_property, boost::no_property,
                                       boost::no_property, std::uint32_t, std::uint32_t>;
using GEdge = boost::graph_traits<Graph>::edge_descriptor;

// Step 1: the path's blocked edges and cut triangles (one segment each, the first that
// crosses it).
struct AlongStep {
    std::uint32_t edge;
    Vec3d p, q;
};

struct Blocking {
    std::vector<std::uint8_t> blocked;  // per edge
    std::vector<std::uint32_t> cut_seg; // per face: index into segs, or kNone
    std::vector<CutSegment> segs;
    std::vector<AlongStep> along; // the steps along edges, in path order
};

// The edge a path step runs along (kNone when it crosses a face).
std::uint32_t step_edge(const SegmentTopology& topo, const NodeSite& sa, const NodeSite& sb) {
    if (sa.vertex != kNone && sb.vertex != kNone)
        return find_edge(topo, sa.vertex, sb.vertex);
    if (sa.edge != kNone && sb.edge != kNone && sa.edge == sb.edge)
        return sa.edge;
    if (sa.vertex != kNone && sb.edge != kNone && edge_has(topo, sb.edge, sa.vertex))
        return sb.edge;
    if (sb.vertex != kNone && sa.edge != kNone && edge_has(topo, sa.edge, sb.vertex))
        return sa.edge;
    return kNone;
}

// The face holding both sites of a crossing step: searched among the faces of an edge site.
std::uint32_t step_face(const MeshData& mesh, const SegmentTopology& topo, const NodeSite& sa,
                        const NodeSite& sb) {
    const std::uint32_t e0 = sa.edge != kNone ? sa.edge : sb.edge;
    SCANPATH_ASSERT(e0 != kNone, "path step between two vertices without an edge");
    const NodeSite& other = sa.edge == e0 ? sb : sa;
    for (auto it = topo.edge_faces_begin(e0); it != topo.edge_faces_end(e0); ++it)
        if (other.vertex != kNone ? face_has_vertex(mesh, *it, other.vertex)
                                  : face_has_edge(topo, *it, other.edge))
            return *it;
    SCANPATH_ASSERT(false, "path step without a common face");
    return kNone;
}

Blocking block_along_path(const MeshData& mesh, const SegmentTopology& topo,
                          const PartitionGraph& graph, const CutPath& path) {
    Blocking b;
    b.blocked.assign(topo.n_edges(), 0);
    b.cut_seg.assign(topo.n_faces, kNone);
    for (std::size_t i = 0; i + 1 < path.nodes.size(); ++i) {
        const auto a = path.nodes[i], c = path.nodes[i + 1];
        if (a == c)
            continue;
        const NodeSite sa = site_of(graph, a), sc = site_of(graph, c);
        if (const std::uint32_t along = step_edge(topo, sa, sc); along != kNone) {
            b.blocked[along] = 1;
            b.along.push_back({along, graph.position(a), graph.position(c)});
            continue;
        }
        const std::uint32_t face = step_face(mesh, topo, sa, sc);
        if (b.cut_seg[face] == kNone) {
            b.cut_seg[face] = static_cast<std::uint32_t>(b.segs.size());
            b.segs.push_back({face, graph.position(a), graph.position(c), sa, sc});
        }
    }
    return b;
}

// Integer capacity per mesh edge (0 = blocked), in units of 1e-4 × the mean edge length.
struct Capacities {
    std::vector<std::int64_t> ecap;
    double unit = 1;
    double mean_edge = 0;
};

Capacities edge_capacities(const MeshData& mesh, const SegmentTopology& topo,
                           const PartitionGraph& graph, const std::vector<std::uint8_t>& blocked,
                           CutCapacity kind) {
    const std::size_t ne = topo.n_edges();
    double mean_len = 0;
    std::vector<double> elen(ne);
    for (std::size_t e = 0; e < ne; ++e) {
        const Vec3d d = sub(vpos(mesh, topo.edges[e][0]), vpos(mesh, topo.edges[e][1]));
        elen[e] = std::sqrt(dot(d, d));
        mean_len += elen[e];
    }
    mean_len = ne ? mean_len / static_cast<double>(ne) : 1;
    Capacities c;
    c.mean_edge = mean_len;
    c.unit = mean_len > 0 ? mean_len * 1e-4 : 1e-12;
    c.ecap.assign(ne, 0);
    long double cap_sum = 0;
    for (std::size_t e = 0; e < ne; ++e) {
        if (blocked[e])
            continue;
        double v = elen[e];
        if (kind == CutCapacity::Cost)
            v *= 0.5 * (graph.cost_factor(topo.edges[e][0]) + graph.cost_factor(topo.edges[e][1]));
        const double q = std::round(v / c.unit);
        c.ecap[e] = q < 1      ? 1
                    : q > 1e12 ? static_cast<std::int64_t>(1e12)
                               : static_cast<std::int64_t>(q);
        cap_sum += static_cast<long double>(c.ecap[e]);
    }
    if (cap_sum > 1e17L)
        throw std::runtime_error("graph cut capacities overflow (mesh edge lengths too uneven)");
    return c;
}

// Step 2: face heights h = centroid·u and the seed levels (into st).
std::vector<double> face_heights(const MeshData& mesh, const SegmentTopology& topo, const Vec3d& u,
                                 LabelStats& st) {
    const std::uint32_t nf = topo.n_faces;
    std::vector<double> h(nf, 0);
    bool any = false;
    for (std::uint32_t f = 0; f < nf; ++f) {
        const auto& q = mesh.faces[f];
        const Vec3d c{(mesh.vertices[q[0]].x + mesh.vertices[q[1]].x + mesh.vertices[q[2]].x) / 3,
                      (mesh.vertices[q[0]].y + mesh.vertices[q[1]].y + mesh.vertices[q[2]].y) / 3,
                      (mesh.vertices[q[0]].z + mesh.vertices[q[1]].z + mesh.vertices[q[2]].z) / 3};
        h[f] = dot(c, u);
        if (!topo.face_ok[f])
            continue;
        st.h_min = any ? std::min(st.h_min, h[f]) : h[f];
        st.h_max = any ? std::max(st.h_max, h[f]) : h[f];
        any = true;
    }
    if (!any)
        throw InputError("", 0, "the mesh has no usable triangles"); // tool_main names the input
    return h;
}

// The heights of the cut path's nodes: {min, max}; {+inf, -inf} for an empty path.
std::pair<double, double> path_height_range(const PartitionGraph& graph, const CutPath& path,
                                            const Vec3d& u) {
    std::pair<double, double> r{std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity()};
    for (auto n : path.nodes) {
        const double h = dot(graph.position(n), u);
        r.first = std::min(r.first, h);
        r.second = std::max(r.second, h);
    }
    return r;
}

// The seed levels: the fractions (or the given heights); with seeds = PathLevels pulled in to
// the path's height range widened by path_margin mean edge lengths.
void seed_levels(const LabelOptions& opt, std::pair<double, double> path_range, double mean_edge,
                 LabelStats& st) {
    const double range = st.h_max - st.h_min;
    if (!(range > 0))
        throw InputError("", 0, "the mesh has no extent along the up vector (flat across --up)");
    st.top_level = opt.top_above ? *opt.top_above : st.h_max - opt.top_fraction * range;
    st.bottom_level = opt.bottom_below ? *opt.bottom_below : st.h_min + opt.bottom_fraction * range;
    const double margin = opt.path_margin * mean_edge;
    if (opt.seeds == SeedMode::PathLevels && path_range.first <= path_range.second) {
        if (!opt.top_above)
            st.top_level = std::min(st.top_level, path_range.second + margin);
        if (!opt.bottom_below)
            st.bottom_level = std::max(st.bottom_level, path_range.first - margin);
    }
    if (st.bottom_level >= st.top_level)
        throw UsageError("top and bottom seed levels overlap (bottom " +
                         std::to_string(st.bottom_level) + " >= top " +
                         std::to_string(st.top_level) + ")");
}

// Everything the labelling steps share.
struct Labelling {
    const MeshData& mesh;
    const SegmentTopology& topo;
    LabelStats& st;
    const Blocking& blocking;
    const Capacities& caps;
    std::vector<double> h;
    std::vector<std::uint8_t> label;
    std::vector<std::uint8_t> seed = {}; // per face: kUpper, kLower or 0 (seed_faces)

    bool is_cut(std::uint32_t f) const { return blocking.cut_seg[f] != kNone; }
    bool arc_ok(std::uint32_t f, std::uint32_t e, std::uint32_t g) const {
        return g != f && topo.face_ok[g] && caps.ecap[e] > 0 && !is_cut(f) && !is_cut(g);
    }
    bool is_top(std::uint32_t f) const { return seed[f] == kUpper; }
    bool is_bottom(std::uint32_t f) const { return seed[f] == kLower; }
    double mid() const { return 0.5 * (st.top_level + st.bottom_level); }
    template <class F> void for_arcs(std::uint32_t f, F&& visit) const {
        for (auto e : topo.face_edges[f])
            for (auto it = topo.edge_faces_begin(e); it != topo.edge_faces_end(e); ++it)
                if (arc_ok(f, e, *it))
                    visit(e, *it);
    }
};

// Step 2: seeds by height: h ≥ top_level top, h ≤ bottom_level bottom (cut faces never).
void seed_faces(Labelling& L) {
    const std::uint32_t nf = L.topo.n_faces;
    L.seed.assign(nf, 0);
    for (std::uint32_t f = 0; f < nf; ++f)
        if (!L.is_cut(f))
            L.seed[f] = L.h[f] >= L.st.top_level      ? kUpper
                        : L.h[f] <= L.st.bottom_level ? kLower
                                                      : 0;
}

// One component's dual graph between the two terminals, as CSR arrays sorted by source.
struct FlowArcs {
    std::vector<std::uint32_t> row, src, tgt, arc_edge;
    std::vector<std::int64_t> res;
    std::vector<std::pair<std::uint32_t, std::int64_t>> to_s, to_t;
};

// Arcs between the non-seed faces of a component (local numbers), and to the terminals S = n,
// T = n + 1 (seed faces merged into them). The faces' arcs first, then the terminals'.
FlowArcs flow_arcs(const Labelling& L, const std::vector<std::uint32_t>& members,
                   const std::vector<std::uint32_t>& local, std::uint32_t n) {
    FlowArcs A;
    const std::uint32_t S = n, T = n + 1;
    A.row.assign(static_cast<std::size_t>(n) + 3, 0);
    const std::size_t guess = static_cast<std::size_t>(n) * 3 + 16;
    A.src.reserve(guess);
    A.tgt.reserve(guess);
    A.res.reserve(guess);
    A.arc_edge.reserve(guess);
    auto add = [&](std::uint32_t x, std::uint32_t y, std::int64_t c, std::uint32_t e) {
        A.src.push_back(x);
        A.tgt.push_back(y);
        A.res.push_back(c);
        A.arc_edge.push_back(e);
    };
    for (auto f : members) {
        const auto x = local[f];
        if (x == kNone)
            continue;
        A.row[x] = static_cast<std::uint32_t>(A.tgt.size());
        std::int64_t cs = 0, ct = 0;
        L.for_arcs(f, [&](std::uint32_t e, std::uint32_t g) {
            if (local[g] != kNone)
                add(x, local[g], L.caps.ecap[e], e);
            else if (L.is_top(g))
                cs += L.caps.ecap[e];
            else
                ct += L.caps.ecap[e];
        });
        for (int term = 0; term < 2; ++term) {
            const std::int64_t c = term ? ct : cs;
            if (!c)
                continue;
            add(x, term ? T : S, c, kNone);
            (term ? A.to_t : A.to_s).emplace_back(x, c);
        }
    }
    for (int term = 0; term < 2; ++term) {
        A.row[term ? T : S] = static_cast<std::uint32_t>(A.tgt.size());
        for (const auto& [v, c] : term ? A.to_t : A.to_s)
            add(term ? T : S, v, c, kNone);
    }
    A.row[T + 1] = static_cast<std::uint32_t>(A.tgt.size());
    return A;
}

// The reverse of every arc (a terminal's arcs and the arcs to it are in increasing order).
std::vector<GEdge> reverse_arcs(const FlowArcs& A, std::uint32_t S, std::uint32_t T) {
    std::vector<GEdge> rev(A.tgt.size());
    for (std::uint32_t x = 0; x <= T; ++x) {
        for (std::uint32_t a2 = A.row[x]; a2 < A.row[x + 1]; ++a2) {
            const std::uint32_t y = A.tgt[a2];
            std::uint32_t b2 = kNone;
            if (x == S || x == T) {
                for (std::uint32_t c = A.row[y + 1]; c-- > A.row[y];)
                    if (A.tgt[c] == x) {
                        b2 = c;
                        break;
                    }
            } else if (y == S || y == T) {
                const auto* lo = A.tgt.data() + A.row[y];
                const auto* hi = A.tgt.data() + A.row[y + 1];
                b2 = static_cast<std::uint32_t>(std::lower_bound(lo, hi, x) - A.tgt.data());
            } else {
                for (std::uint32_t c = A.row[y]; c < A.row[y + 1]; ++c)
                    if (A.tgt[c] == x && A.arc_edge[c] == A.arc_edge[a2]) {
                        b2 = c;
                        break;
                    }
            }
            SCANPATH_ASSERT(b2 != kNone && b2 < A.row[y + 1] && A.tgt[b2] == x, "reverse arc");
            rev[a2] = GEdge(y, b2);
        }
    }
    return rev;
}

// The in-place histogram sort must have kept our (already sorted) arc order: then every arc's
// reverse starts at its target and points back to its source.
void check_csr(const Graph& g, const std::vector<GEdge>& rev, std::uint32_t T) {
    std::size_t i = 0;
    for (std::uint32_t x = 0; x <= T; ++x)
        for (const auto& ed : boost::make_iterator_range(out_edges(x, g))) {
            const auto& r = rev[get(boost::edge_index, g, ed)];
            SCANPATH_ASSERT(get(boost::edge_index, g, ed) == i && r.src == target(ed, g),
                            "CSR arc order");
            ++i;
        }
    for (const auto& ed : boost::make_iterator_range(edges(g)))
        SCANPATH_ASSERT(target(rev[get(boost::edge_index, g, ed)], g) == source(ed, g),
                        "CSR reverse arc");
}

// Boykov–Kolmogorov max-flow from S to T; per node: in the source's residual tree (black).
std::vector<boost::default_color_type> max_flow_sides(FlowArcs& A, std::uint32_t n,
                                                      std::int64_t& flow) {
    const std::uint32_t S = n, T = n + 1;
    std::vector<GEdge> rev = reverse_arcs(A, S, T);
    std::vector<std::uint32_t>().swap(A.arc_edge);
    Graph g(boost::construct_inplace_from_sources_and_targets, A.src, A.tgt, n + 2);
    std::vector<std::uint32_t>().swap(A.src);
    check_csr(g, rev, T);
    std::vector<GEdge> pred(static_cast<std::size_t>(n) + 2);
    std::vector<boost::default_color_type> color(static_cast<std::size_t>(n) + 2);
    std::vector<std::uint32_t> distv(static_cast<std::size_t>(n) + 2, 0);
    const auto eidx = get(boost::edge_index, g);
    const auto vidx = get(boost::vertex_index, g);
    auto resmap = boost::make_iterator_property_map(A.res.begin(), eidx);
    flow = boost::boykov_kolmogorov_max_flow(
        g, resmap, resmap, boost::make_iterator_property_map(rev.begin(), eidx),
        boost::make_iterator_property_map(pred.begin(), vidx),
        boost::make_iterator_property_map(color.begin(), vidx),
        boost::make_iterator_property_map(distv.begin(), vidx), vidx, S, T);
    return color;
}

// A component holding both seeds: seed faces keep their side, the faces between them are cut
// by max-flow/min-cut. `local` is all kNone on entry and on return.
void cut_component(Labelling& L, std::vector<std::uint32_t>& members,
                   std::vector<std::uint32_t>& local) {
    ++L.st.graph_cut;
    L.st.graph_cut_faces += members.size();
    std::sort(members.begin(), members.end());
    std::uint32_t n = 0;
    for (auto f : members) {
        if (L.is_top(f))
            L.label[f] = kUpper;
        else if (L.is_bottom(f))
            L.label[f] = kLower;
        else
            local[f] = n++;
    }
    std::int64_t direct = 0; // top seed next to bottom seed: always cut
    for (auto f : members)
        if (local[f] == kNone && L.is_top(f))
            L.for_arcs(f, [&](std::uint32_t e, std::uint32_t g) {
                if (L.is_bottom(g))
                    direct += L.caps.ecap[e];
            });
    L.st.flow += static_cast<double>(direct) * L.caps.unit;
    FlowArcs A = flow_arcs(L, members, local, n);
    auto release = [&](auto side) {
        for (auto f : members)
            if (local[f] != kNone) {
                L.label[f] = side(local[f]);
                local[f] = kNone;
            }
    };
    if (n == 0 || A.to_s.empty() || A.to_t.empty()) {
        // The faces between the seeds touch at most one seed region: they join it.
        const std::uint8_t l = A.to_s.empty() ? kLower : kUpper;
        release([l](std::uint32_t) { return l; });
        return;
    }
    std::int64_t flow = 0;
    const auto color = max_flow_sides(A, n, flow);
    L.st.flow += static_cast<double>(flow) * L.caps.unit;
    const auto black = boost::color_traits<boost::default_color_type>::black();
    release([&](std::uint32_t x) { return color[x] == black ? kUpper : kLower; });
}

// Step 3: components over arcs of capacity > 0; one seed kind (or none) labels a component,
// both seeds send it to the graph cut.
void label_components(Labelling& L) {
    const std::uint32_t nf = L.topo.n_faces;
    std::vector<std::uint32_t> comp(nf, kNone), members, stack, local(nf, kNone);
    std::uint32_t ncomp = 0;
    for (std::uint32_t s = 0; s < nf; ++s) {
        if (!L.topo.face_ok[s] || L.is_cut(s) || comp[s] != kNone)
            continue;
        members.clear();
        comp[s] = ncomp;
        stack.push_back(s);
        bool top = false, bottom = false;
        double hsum = 0;
        while (!stack.empty()) {
            const auto f = stack.back();
            stack.pop_back();
            members.push_back(f);
            if (L.is_top(f)) {
                top = true;
                ++L.st.top_seeds;
            } else if (L.is_bottom(f)) {
                bottom = true;
                ++L.st.bottom_seeds;
            }
            hsum += L.h[f];
            L.for_arcs(f, [&](std::uint32_t, std::uint32_t g) {
                if (comp[g] == kNone) {
                    comp[g] = ncomp;
                    stack.push_back(g);
                }
            });
        }
        ++ncomp;
        if (top && bottom) {
            cut_component(L, members, local);
            continue;
        }
        const std::uint8_t l = top                                                    ? kUpper
                               : bottom                                               ? kLower
                               : hsum / static_cast<double>(members.size()) > L.mid() ? kUpper
                                                                                      : kLower;
        (top ? L.st.upper_only : bottom ? L.st.lower_only : L.st.unseeded)++;
        for (auto f : members)
            L.label[f] = l;
    }
    L.st.components = ncomp;
}

// Step 4 for one cut triangle: the area fraction on the segment's left, and the labels of its
// uncut neighbours across edges the segment does not split, by side ([left?][label]).
struct SideInfo {
    double left_fraction = 0.5;
    int votes[2][3] = {{0, 0, 0}, {0, 0, 0}};
};

SideInfo side_info(const Labelling& L, const CutSegment& sg) {
    SideInfo info;
    const auto& q = L.mesh.faces[sg.face];
    const Vec3d v[3] = {vpos(L.mesh, q[0]), vpos(L.mesh, q[1]), vpos(L.mesh, q[2])};
    const Vec3d n = cross(sub(v[1], v[0]), sub(v[2], v[0]));
    const Vec3d dir = sub(sg.q, sg.p);
    auto side = [&](const Vec3d& x) { return dot(cross(dir, sub(x, sg.p)), n); };
    // Area on the left (side ≥ 0) by clipping the triangle at the segment's line.
    double d[3];
    for (int k = 0; k < 3; ++k)
        d[k] = side(v[k]);
    Vec3d poly[4];
    int np = 0;
    for (int k = 0; k < 3; ++k) {
        const int j = (k + 1) % 3;
        if (d[k] >= 0)
            poly[np++] = v[k];
        if ((d[k] > 0 && d[j] < 0) || (d[k] < 0 && d[j] > 0)) {
            const double t = d[k] / (d[k] - d[j]);
            poly[np++] = {v[k][0] + (v[j][0] - v[k][0]) * t, v[k][1] + (v[j][1] - v[k][1]) * t,
                          v[k][2] + (v[j][2] - v[k][2]) * t};
        }
    }
    const double nn = dot(n, n);
    double aleft = 0;
    for (int k = 1; k + 1 < np; ++k)
        aleft += dot(cross(sub(poly[k], poly[0]), sub(poly[k + 1], poly[0])), n);
    if (nn > 0)
        info.left_fraction = std::clamp(aleft / nn, 0.0, 1.0);
    for (int k = 0; k < 3; ++k) {
        const auto e = L.topo.face_edges[sg.face][static_cast<std::size_t>(k)];
        if (sg.sp.edge == e || sg.sq.edge == e)
            continue;
        const Vec3d m{0.5 * (v[k][0] + v[(k + 1) % 3][0]), 0.5 * (v[k][1] + v[(k + 1) % 3][1]),
                      0.5 * (v[k][2] + v[(k + 1) % 3][2])};
        const double s = side(m);
        if (s == 0)
            continue;
        const int left = s > 0 ? 1 : 0;
        for (auto it = L.topo.edge_faces_begin(e); it != L.topo.edge_faces_end(e); ++it)
            if (*it != sg.face && !L.is_cut(*it) && L.label[*it])
                ++info.votes[left][L.label[*it]];
    }
    return info;
}

// Step 4: a cut triangle goes to the side of its segment with more of its area; which side is
// which part comes from its own neighbours, else from the majority over all cut triangles.
void label_cut_faces(Labelling& L) {
    const auto& segs = L.blocking.segs;
    std::vector<SideInfo> info(segs.size());
    long long global[2][3] = {{0, 0, 0}, {0, 0, 0}};
    for (std::size_t i = 0; i < segs.size(); ++i) {
        info[i] = side_info(L, segs[i]);
        for (int s = 0; s < 2; ++s)
            for (int l = 0; l < 3; ++l)
                global[s][l] += info[i].votes[s][l];
    }
    auto other = [](std::uint8_t l) { return l == kUpper ? kLower : kUpper; };
    auto majority = [](long long up, long long lo) -> std::uint8_t {
        return up > lo ? kUpper : lo > up ? kLower : 0;
    };
    const std::uint8_t g_left =
        majority(global[1][kUpper] + global[0][kLower], global[1][kLower] + global[0][kUpper]);
    for (std::size_t i = 0; i < segs.size(); ++i) {
        const auto& I = info[i];
        std::uint8_t left = majority(I.votes[1][kUpper], I.votes[1][kLower]);
        std::uint8_t right = majority(I.votes[0][kUpper], I.votes[0][kLower]);
        if (!left && right)
            left = other(right);
        if (!right && left)
            right = other(left);
        if (!left) {
            ++L.st.cut_faces_by_majority;
            left = g_left ? g_left : kUpper;
            right = other(left);
        }
        L.label[segs[i].face] = I.left_fraction >= 0.5 ? left : right;
    }
}

// Degenerate faces: a neighbour's label, else by height.
void label_degenerate_faces(Labelling& L) {
    for (std::uint32_t f = 0; f < L.topo.n_faces; ++f) {
        if (L.label[f])
            continue;
        for (auto v : L.mesh.faces[f])
            if (!L.label[f] && L.topo.vertex_faces_begin(v) != L.topo.vertex_faces_end(v))
                L.label[f] = L.label[*L.topo.vertex_faces_begin(v)];
        if (!L.label[f])
            L.label[f] = L.h[f] > L.mid() ? kUpper : kLower;
    }
}

} // namespace

std::vector<std::uint8_t> label_faces(const MeshData& mesh, const SegmentTopology& topo,
                                      const PartitionGraph& graph, const CutPath& path,
                                      const LabelOptions& opt, LabelStats& st) {
    Vec3d u = opt.up;
    const double l = std::sqrt(dot(u, u));
    SCANPATH_ASSERT(l > 0, "up vector is zero");
    for (auto& c : u)
        c /= l;
    const Blocking blocking = block_along_path(mesh, topo, graph, path);
    st.cut_faces = blocking.segs.size();
    st.blocked_edges =
        static_cast<std::uint64_t>(std::count(blocking.blocked.begin(), blocking.blocked.end(), 1));
    const Capacities caps = edge_capacities(mesh, topo, graph, blocking.blocked, opt.capacity);
    Labelling L{mesh,
                topo,
                st,
                blocking,
                caps,
                face_heights(mesh, topo, u, st),
                std::vector<std::uint8_t>(topo.n_faces, 0)};
    seed_levels(opt, path_height_range(graph, path, u), caps.mean_edge, st);
    seed_faces(L);
    label_components(L);
    label_cut_faces(L);
    label_degenerate_faces(L);
    for (auto x : L.label)
        (x == kUpper ? st.upper_faces : st.lower_faces)++;
    return std::move(L.label);
}

} // namespace scanpath::mesh
