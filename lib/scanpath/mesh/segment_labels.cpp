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

} // namespace

std::vector<std::uint8_t> label_faces(const MeshData& mesh, const SegmentTopology& topo,
                                      const PartitionGraph& graph, const CutPath& path,
                                      const LabelOptions& opt, LabelStats& st) {
    const std::uint32_t nf = topo.n_faces;
    const std::size_t ne = topo.n_edges();
    std::vector<std::uint8_t> label(nf, 0);
    Vec3d u = opt.up;
    {
        const double l = std::sqrt(dot(u, u));
        SCANPATH_ASSERT(l > 0, "up vector is zero");
        for (auto& c : u)
            c /= l;
    }
    // --- 1. Block the mesh along the path.
    std::vector<std::uint8_t> blocked(ne, 0);
    std::vector<std::uint32_t> cut_seg(nf, kNone);
    std::vector<CutSegment> segs;
    for (std::size_t i = 0; i + 1 < path.nodes.size(); ++i) {
        const auto a = path.nodes[i], b = path.nodes[i + 1];
        if (a == b)
            continue;
        const NodeSite sa = site_of(graph, a), sb = site_of(graph, b);
        std::uint32_t along = kNone;
        if (sa.vertex != kNone && sb.vertex != kNone)
            along = find_edge(topo, sa.vertex, sb.vertex);
        else if (sa.edge != kNone && sb.edge != kNone && sa.edge == sb.edge)
            along = sa.edge;
        else if (sa.vertex != kNone && sb.edge != kNone && edge_has(topo, sb.edge, sa.vertex))
            along = sb.edge;
        else if (sb.vertex != kNone && sa.edge != kNone && edge_has(topo, sa.edge, sb.vertex))
            along = sa.edge;
        if (along != kNone) {
            blocked[along] = 1;
            continue;
        }
        // A face holding both: search the faces of an edge site.
        std::uint32_t face = kNone;
        const std::uint32_t e0 = sa.edge != kNone ? sa.edge : sb.edge;
        SCANPATH_ASSERT(e0 != kNone, "path step between two vertices without an edge");
        for (auto it = topo.edge_faces_begin(e0); it != topo.edge_faces_end(e0) && face == kNone;
             ++it) {
            const NodeSite& other = sa.edge == e0 ? sb : sa;
            if (other.vertex != kNone ? face_has_vertex(mesh, *it, other.vertex)
                                      : face_has_edge(topo, *it, other.edge))
                face = *it;
        }
        SCANPATH_ASSERT(face != kNone, "path step without a common face");
        if (cut_seg[face] == kNone) {
            cut_seg[face] = static_cast<std::uint32_t>(segs.size());
            segs.push_back({face, graph.position(a), graph.position(b), sa, sb});
        }
    }
    st.cut_faces = segs.size();
    st.blocked_edges = static_cast<std::uint64_t>(std::count(blocked.begin(), blocked.end(), 1));

    // --- capacities per mesh edge (0 = blocked), integer units.
    double mean_len = 0;
    std::vector<double> elen(ne);
    for (std::size_t e = 0; e < ne; ++e) {
        const Vec3d d = sub(vpos(mesh, topo.edges[e][0]), vpos(mesh, topo.edges[e][1]));
        elen[e] = std::sqrt(dot(d, d));
        mean_len += elen[e];
    }
    mean_len = ne ? mean_len / static_cast<double>(ne) : 1;
    const double unit = mean_len > 0 ? mean_len * 1e-4 : 1e-12;
    std::vector<std::int64_t> ecap(ne, 0);
    long double cap_sum = 0;
    for (std::size_t e = 0; e < ne; ++e) {
        if (blocked[e])
            continue;
        double c = elen[e];
        if (opt.capacity == CutCapacity::Cost)
            c *= 0.5 * (graph.cost_factor(topo.edges[e][0]) + graph.cost_factor(topo.edges[e][1]));
        const double q = std::round(c / unit);
        ecap[e] = q < 1      ? 1
                  : q > 1e12 ? static_cast<std::int64_t>(1e12)
                             : static_cast<std::int64_t>(q);
        cap_sum += static_cast<long double>(ecap[e]);
    }
    std::vector<double>().swap(elen);
    if (cap_sum > 1e17L)
        throw std::runtime_error("graph cut capacities overflow (mesh edge lengths too uneven)");
    auto arc_ok = [&](std::uint32_t f, std::uint32_t e, std::uint32_t g) {
        return g != f && topo.face_ok[g] && ecap[e] > 0 && cut_seg[f] == kNone &&
               cut_seg[g] == kNone;
    };

    // --- 2. Seeds by height.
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
    const double range = st.h_max - st.h_min;
    if (!(range > 0))
        throw InputError("", 0, "the mesh has no extent along the up vector (flat across --up)");
    st.top_level = opt.top_above ? *opt.top_above : st.h_max - opt.top_fraction * range;
    st.bottom_level = opt.bottom_below ? *opt.bottom_below : st.h_min + opt.bottom_fraction * range;
    if (st.bottom_level >= st.top_level)
        throw UsageError("top and bottom seed levels overlap (bottom " +
                         std::to_string(st.bottom_level) + " >= top " +
                         std::to_string(st.top_level) + ")");
    const double mid = 0.5 * (st.top_level + st.bottom_level);
    auto is_top = [&](std::uint32_t f) { return h[f] >= st.top_level && cut_seg[f] == kNone; };
    auto is_bottom = [&](std::uint32_t f) {
        return h[f] <= st.bottom_level && cut_seg[f] == kNone;
    };

    // --- 3. Components over arcs with capacity > 0.
    std::vector<std::uint32_t> comp(nf, kNone);
    std::vector<std::uint32_t> members, stack, local(nf, kNone);
    std::vector<std::uint32_t> row, src, tgt, arc_edge;
    std::vector<std::int64_t> res;
    std::vector<GEdge> rev;
    std::uint32_t ncomp = 0;
    for (std::uint32_t s = 0; s < nf; ++s) {
        if (!topo.face_ok[s] || cut_seg[s] != kNone || comp[s] != kNone)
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
            if (is_top(f)) {
                top = true;
                ++st.top_seeds;
            } else if (is_bottom(f)) {
                bottom = true;
                ++st.bottom_seeds;
            }
            hsum += h[f];
            for (auto e : topo.face_edges[f])
                for (auto it = topo.edge_faces_begin(e); it != topo.edge_faces_end(e); ++it)
                    if (comp[*it] == kNone && arc_ok(f, e, *it)) {
                        comp[*it] = ncomp;
                        stack.push_back(*it);
                    }
        }
        ++ncomp;
        if (!top || !bottom) {
            std::uint8_t l = top                                                ? kUpper
                             : bottom                                           ? kLower
                             : hsum / static_cast<double>(members.size()) > mid ? kUpper
                                                                                : kLower;
            if (top)
                ++st.upper_only;
            else if (bottom)
                ++st.lower_only;
            else
                ++st.unseeded;
            for (auto f : members)
                label[f] = l;
            continue;
        }
        // Both seeds: max-flow on this component. Seed faces are merged into the terminals
        // (they hang on them with infinite capacity anyway), so only the faces between the
        // two seed regions become graph nodes.
        ++st.graph_cut;
        st.graph_cut_faces += members.size();
        std::sort(members.begin(), members.end());
        std::uint32_t n = 0;
        for (auto f : members) {
            if (is_top(f))
                label[f] = kUpper;
            else if (is_bottom(f))
                label[f] = kLower;
            else
                local[f] = n++;
        }
        const std::uint32_t S = n, T = n + 1;
        src.clear();
        tgt.clear();
        res.clear();
        arc_edge.clear();
        row.assign(static_cast<std::size_t>(n) + 3, 0);
        std::vector<std::pair<std::uint32_t, std::int64_t>> to_s, to_t;
        const std::size_t guess = static_cast<std::size_t>(n) * 3 + 16;
        src.reserve(guess);
        tgt.reserve(guess);
        res.reserve(guess);
        arc_edge.reserve(guess);
        std::int64_t direct = 0; // top seed next to bottom seed: always cut
        for (auto f : members) {
            if (local[f] != kNone)
                continue;
            if (!is_top(f))
                continue;
            for (auto e : topo.face_edges[f])
                for (auto it = topo.edge_faces_begin(e); it != topo.edge_faces_end(e); ++it)
                    if (arc_ok(f, e, *it) && is_bottom(*it))
                        direct += ecap[e];
        }
        for (auto f : members) {
            const auto x = local[f];
            if (x == kNone)
                continue;
            row[x] = static_cast<std::uint32_t>(tgt.size());
            std::int64_t cs = 0, ct = 0;
            for (auto e : topo.face_edges[f])
                for (auto it = topo.edge_faces_begin(e); it != topo.edge_faces_end(e); ++it) {
                    const auto g2 = *it;
                    if (!arc_ok(f, e, g2))
                        continue;
                    if (local[g2] != kNone) {
                        src.push_back(x);
                        tgt.push_back(local[g2]);
                        res.push_back(ecap[e]);
                        arc_edge.push_back(e);
                    } else if (is_top(g2)) {
                        cs += ecap[e];
                    } else {
                        ct += ecap[e];
                    }
                }
            for (int term = 0; term < 2; ++term) {
                const std::int64_t c = term ? ct : cs;
                if (!c)
                    continue;
                src.push_back(x);
                tgt.push_back(term ? T : S);
                res.push_back(c);
                arc_edge.push_back(kNone);
                (term ? to_t : to_s).emplace_back(x, c);
            }
        }
        for (int term = 0; term < 2; ++term) {
            row[term ? T : S] = static_cast<std::uint32_t>(tgt.size());
            for (const auto& [v, c] : term ? to_t : to_s) {
                src.push_back(term ? T : S);
                tgt.push_back(v);
                res.push_back(c);
                arc_edge.push_back(kNone);
            }
        }
        row[T + 1] = static_cast<std::uint32_t>(tgt.size());
        st.flow += static_cast<double>(direct) * unit;
        if (n == 0 || to_s.empty() || to_t.empty()) {
            // The faces between the seeds touch at most one seed region: they join it.
            const std::uint8_t l = to_s.empty() ? kLower : kUpper;
            for (auto f : members)
                if (local[f] != kNone) {
                    label[f] = l;
                    local[f] = kNone;
                }
            continue;
        }
        const std::size_t na = tgt.size();
        rev.assign(na, GEdge());
        for (std::uint32_t x = 0; x <= T; ++x) {
            for (std::uint32_t a2 = row[x]; a2 < row[x + 1]; ++a2) {
                const std::uint32_t y = tgt[a2];
                std::uint32_t b2 = kNone;
                if (x == S || x == T) {
                    for (std::uint32_t c = row[y + 1]; c-- > row[y];)
                        if (tgt[c] == x) {
                            b2 = c;
                            break;
                        }
                } else if (y == S || y == T) {
                    const auto* lo = tgt.data() + row[y];
                    const auto* hi = tgt.data() + row[y + 1];
                    b2 = static_cast<std::uint32_t>(std::lower_bound(lo, hi, x) - tgt.data());
                } else {
                    for (std::uint32_t c = row[y]; c < row[y + 1]; ++c)
                        if (tgt[c] == x && arc_edge[c] == arc_edge[a2]) {
                            b2 = c;
                            break;
                        }
                }
                SCANPATH_ASSERT(b2 != kNone && b2 < row[y + 1] && tgt[b2] == x, "reverse arc");
                rev[a2] = GEdge(y, b2);
            }
        }
        std::vector<std::uint32_t>().swap(arc_edge);
        Graph g(boost::construct_inplace_from_sources_and_targets, src, tgt, n + 2);
        std::vector<std::uint32_t>().swap(src);
        {
            // The in-place histogram sort must have kept our (already sorted) arc order: then
            // every arc's reverse starts at its target and points back to its source.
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
        {
            std::vector<GEdge> pred(static_cast<std::size_t>(n) + 2);
            std::vector<boost::default_color_type> color(static_cast<std::size_t>(n) + 2);
            std::vector<std::uint32_t> distv(static_cast<std::size_t>(n) + 2, 0);
            const auto eidx = get(boost::edge_index, g);
            const auto vidx = get(boost::vertex_index, g);
            auto resmap = boost::make_iterator_property_map(res.begin(), eidx);
            const std::int64_t flow = boost::boykov_kolmogorov_max_flow(
                g, resmap, resmap, boost::make_iterator_property_map(rev.begin(), eidx),
                boost::make_iterator_property_map(pred.begin(), vidx),
                boost::make_iterator_property_map(color.begin(), vidx),
                boost::make_iterator_property_map(distv.begin(), vidx), vidx, S, T);
            st.flow += static_cast<double>(flow) * unit;
            const auto black = boost::color_traits<boost::default_color_type>::black();
            for (auto f : members)
                if (local[f] != kNone) {
                    label[f] = color[local[f]] == black ? kUpper : kLower;
                    local[f] = kNone;
                }
        }
        std::vector<std::int64_t>().swap(res);
        std::vector<GEdge>().swap(rev);
        std::vector<std::uint32_t>().swap(tgt);
    }
    st.components = ncomp;

    // --- 4. Cut triangles: area side, side identity from uncut neighbours.
    struct SideInfo {
        double left_fraction = 0.5;
        int votes[2][3] = {{0, 0, 0}, {0, 0, 0}}; // [left?][label]
    };
    std::vector<SideInfo> info(segs.size());
    long long global[2][3] = {{0, 0, 0}, {0, 0, 0}};
    for (std::size_t i = 0; i < segs.size(); ++i) {
        const auto& sg = segs[i];
        const auto& q = mesh.faces[sg.face];
        const Vec3d v[3] = {vpos(mesh, q[0]), vpos(mesh, q[1]), vpos(mesh, q[2])};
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
            info[i].left_fraction = std::clamp(aleft / nn, 0.0, 1.0);
        // Votes from uncut neighbours across edges the segment does not split.
        for (int k = 0; k < 3; ++k) {
            const auto e = topo.face_edges[sg.face][static_cast<std::size_t>(k)];
            if (sg.sp.edge == e || sg.sq.edge == e)
                continue;
            const Vec3d m{0.5 * (v[k][0] + v[(k + 1) % 3][0]), 0.5 * (v[k][1] + v[(k + 1) % 3][1]),
                          0.5 * (v[k][2] + v[(k + 1) % 3][2])};
            const double s = side(m);
            if (s == 0)
                continue;
            const int left = s > 0 ? 1 : 0;
            for (auto it = topo.edge_faces_begin(e); it != topo.edge_faces_end(e); ++it)
                if (*it != sg.face && cut_seg[*it] == kNone && label[*it]) {
                    ++info[i].votes[left][label[*it]];
                    ++global[left][label[*it]];
                }
        }
    }
    auto other = [](std::uint8_t l) { return l == kUpper ? kLower : kUpper; };
    auto majority = [](long long up, long long lo) -> std::uint8_t {
        return up > lo ? kUpper : lo > up ? kLower : 0;
    };
    const std::uint8_t g_left =
        majority(global[1][kUpper] + global[0][kLower], global[1][kLower] + global[0][kUpper]);
    for (std::size_t i = 0; i < segs.size(); ++i) {
        const auto& I = info[i];
        std::uint8_t L = majority(I.votes[1][kUpper], I.votes[1][kLower]);
        std::uint8_t R = majority(I.votes[0][kUpper], I.votes[0][kLower]);
        if (!L && R)
            L = other(R);
        if (!R && L)
            R = other(L);
        if (!L) {
            ++st.cut_faces_by_majority;
            L = g_left ? g_left : kUpper;
            R = other(L);
        }
        label[segs[i].face] = I.left_fraction >= 0.5 ? L : R;
    }
    // Degenerate faces: a neighbour's label, else by height.
    for (std::uint32_t f = 0; f < nf; ++f) {
        if (label[f])
            continue;
        for (auto v : mesh.faces[f])
            if (!label[f] && topo.vertex_faces_begin(v) != topo.vertex_faces_end(v))
                label[f] = label[*topo.vertex_faces_begin(v)];
        if (!label[f])
            label[f] = h[f] > mid ? kUpper : kLower;
    }
    for (auto l : label)
        (l == kUpper ? st.upper_faces : st.lower_faces)++;
    return label;
}

} // namespace scanpath::mesh
