#include "scanpath/stages/mesh_segment.hpp"

#include "scanpath/core/errors.hpp"
#include "scanpath/geom/directional_curvature.hpp"
#include "scanpath/io/format_number.hpp"
#include "scanpath/mesh/mesh_metrics.hpp"
#include "scanpath/mesh/segment_topology.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

namespace scanpath {

namespace {

// Phase timing for -vv (stderr only; never in data or report).
class PhaseClock {
public:
    explicit PhaseClock(spdlog::logger* log) : log_(log), t_(std::chrono::steady_clock::now()) {}
    void lap(const char* phase) {
        const auto now = std::chrono::steady_clock::now();
        if (log_)
            log_->debug("{}: {:.3f} s", phase, std::chrono::duration<double>(now - t_).count());
        t_ = now;
    }

private:
    spdlog::logger* log_;
    std::chrono::steady_clock::time_point t_;
};

io::Json vec_json(const mesh::Vec3d& p) {
    io::Json a = io::Json::array();
    for (double c : p)
        a.push_back(c);
    return a;
}

void check_options(const std::vector<mesh::Vec3d>& control, const MeshSegmentOptions& opt) {
    const double ul =
        std::sqrt(opt.up[0] * opt.up[0] + opt.up[1] * opt.up[1] + opt.up[2] * opt.up[2]);
    if (!(ul > 0) || !std::isfinite(ul))
        throw UsageError("--up must be a non-zero finite vector");
    if (control.size() < 2)
        throw UsageError("need at least 2 control points (got " + std::to_string(control.size()) +
                         ")");
    if (opt.closed && control.size() < 3)
        throw UsageError("--closed needs at least 3 control points");
    if (std::isnan(opt.curvature_weight) || !std::isfinite(opt.curvature_weight))
        throw UsageError("--curvature-weight must be a finite number >= 0 (or auto)");
    if (opt.curvature_weight < 0 && !(opt.weight_scale > 0 && opt.weight_quantile > 0 &&
                                      opt.weight_quantile < 1 && opt.fallback_weight >= 0))
        throw UsageError("automatic curvature weight: scale > 0, quantile in (0, 1)");
    const auto& L = opt.labels;
    if (!L.top_above && !(L.top_fraction > 0 && L.top_fraction < 1))
        throw UsageError("--top-fraction must be in (0, 1)");
    if (!L.bottom_below && !(L.bottom_fraction > 0 && L.bottom_fraction < 1))
        throw UsageError("--bottom-fraction must be in (0, 1)");
}

double mean_edge_length(const MeshData& m, const mesh::SegmentTopology& topo) {
    double sum = 0;
    for (const auto& e : topo.edges) {
        const auto& a = m.vertices[e[0]];
        const auto& b = m.vertices[e[1]];
        sum += std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) +
                         (a.z - b.z) * (a.z - b.z));
    }
    if (topo.edges.empty())
        throw std::runtime_error("the mesh has no usable triangles");
    const double mean = sum / static_cast<double>(topo.edges.size());
    if (!(mean > 0))
        throw std::runtime_error("all mesh edges have zero length");
    return mean;
}

// K_ref: the q-quantile of |K| by vertex area (a third of each usable incident face's area).
double curvature_reference(const MeshData& m, const mesh::SegmentTopology& topo,
                           const std::vector<double>& K, double q) {
    std::vector<double> area(K.size(), 0);
    double total = 0;
    for (std::uint32_t f = 0; f < topo.n_faces; ++f) {
        if (!topo.face_ok[f])
            continue;
        const auto& t = m.faces[f];
        const double third =
            mesh::triangle_area(mesh::v3(m.vertices[t[0]]), mesh::v3(m.vertices[t[1]]),
                                mesh::v3(m.vertices[t[2]])) /
            3;
        for (auto v : t)
            area[v] += third;
        total += 3 * third;
    }
    std::vector<std::pair<double, double>> by_k; // (|K|, area)
    by_k.reserve(K.size());
    for (std::size_t v = 0; v < K.size(); ++v)
        if (area[v] > 0)
            by_k.emplace_back(std::fabs(K[v]), area[v]);
    std::sort(by_k.begin(), by_k.end());
    double acc = 0;
    for (const auto& [k, a] : by_k) {
        acc += a;
        if (acc >= q * total)
            return k;
    }
    return by_k.empty() ? 0 : by_k.back().first;
}

// β: the given one, or weight_scale / K_ref (fallback_weight when K_ref = 0).
void choose_curvature_weight(const MeshData& m, const mesh::SegmentTopology& topo,
                             const MeshSegmentOptions& opt, MeshSegmentResult& r,
                             spdlog::logger* log) {
    if (opt.curvature_weight >= 0) {
        r.curvature_weight = opt.curvature_weight;
        return;
    }
    r.curvature_reference = curvature_reference(m, topo, r.curvature, opt.weight_quantile);
    r.curvature_weight =
        r.curvature_reference > 0 ? opt.weight_scale / r.curvature_reference : opt.fallback_weight;
    if (log)
        log->info("curvature weight {} per radian (auto: {} / K_ref, K_ref = {} rad, the {} "
                  "quantile of |K| by area)",
                  r.curvature_weight, opt.weight_scale, r.curvature_reference, opt.weight_quantile);
}

// Control points snapped to the nearest vertex that has a usable triangle (into r).
void snap_control_points(const MeshData& m, const mesh::SegmentTopology& topo,
                         const std::vector<mesh::Vec3d>& control, MeshSegmentResult& r,
                         spdlog::logger* log) {
    const double inf = std::numeric_limits<double>::infinity();
    for (const auto& p : control) {
        double best = inf;
        std::uint32_t bv = 0;
        for (std::uint32_t v = 0; v < topo.n_vertices; ++v) {
            if (topo.vertex_faces_begin(v) == topo.vertex_faces_end(v))
                continue;
            const auto& q = m.vertices[v];
            const double d = (q.x - p[0]) * (q.x - p[0]) + (q.y - p[1]) * (q.y - p[1]) +
                             (q.z - p[2]) * (q.z - p[2]);
            if (d < best) {
                best = d;
                bv = v;
            }
        }
        r.control_vertices.push_back(bv);
        r.snap_distance.push_back(std::sqrt(best));
        if (log && std::sqrt(best) > 5 * r.mean_edge_length)
            log->warn("control point ({}, {}, {}) is {} from the mesh (> 5 mean edge lengths)",
                      p[0], p[1], p[2], std::sqrt(best));
    }
}

io::Json mesh_report(const MeshData& m, const mesh::SegmentTopology& topo, std::uint32_t n_comp,
                     double mean_edge) {
    io::Json M;
    M["vertices"] = static_cast<unsigned long long>(m.vertices.size());
    M["faces"] = static_cast<unsigned long long>(m.faces.size());
    M["edges"] = static_cast<unsigned long long>(topo.edges.size());
    M["components"] = static_cast<unsigned long long>(n_comp);
    M["boundary_edges"] = static_cast<unsigned long long>(topo.boundary_edges);
    M["nonmanifold_edges"] = static_cast<unsigned long long>(topo.nonmanifold_edges);
    M["degenerate_faces"] = static_cast<unsigned long long>(topo.degenerate_faces);
    M["mean_edge_length"] = mean_edge;
    return M;
}

io::Json curvature_report(const MeshSegmentResult& r, const MeshSegmentOptions& opt) {
    io::Json C;
    const double inf = std::numeric_limits<double>::infinity();
    double kmin = inf, kmax = -inf, ksum = 0;
    unsigned long long neg = 0, pos = 0;
    for (double k : r.curvature) {
        kmin = std::min(kmin, k);
        kmax = std::max(kmax, k);
        ksum += k;
        neg += k < 0;
        pos += k > 0;
    }
    C["up"] = vec_json(opt.up);
    C["min"] = kmin;
    C["max"] = kmax;
    C["mean"] = r.curvature.empty() ? 0.0 : ksum / static_cast<double>(r.curvature.size());
    C["concave_vertices"] = neg;
    C["convex_vertices"] = pos;
    C["cost_map"] = "c(K) = exp(" + io::format_number(r.curvature_weight) + " K)";
    C["curvature_weight"] = r.curvature_weight;
    C["weight"] = opt.curvature_weight >= 0 ? "given" : "auto";
    if (opt.curvature_weight < 0) {
        C["weight_reference"] = r.curvature_reference;
        C["weight_rule"] = io::format_number(opt.weight_scale) + " / (the " +
                           io::format_number(opt.weight_quantile) +
                           " quantile of |K| by vertex area)";
    }
    return C;
}

io::Json path_report(const MeshSegmentResult& r, const std::vector<mesh::Vec3d>& control,
                     const MeshSegmentOptions& opt, std::size_t graph_nodes) {
    io::Json P;
    P["closed"] = opt.closed;
    P["edge_partition"] = opt.edge_partition;
    P["min_interval"] = r.min_interval;
    P["graph_nodes"] = static_cast<unsigned long long>(graph_nodes);
    P["points"] = static_cast<unsigned long long>(r.path.nodes.size());
    P["length"] = r.path.length;
    P["cost"] = r.path.cost;
    io::Json cps = io::Json::array();
    for (std::size_t i = 0; i < control.size(); ++i) {
        io::Json c;
        c["input"] = vec_json(control[i]);
        c["vertex"] = static_cast<unsigned long long>(r.control_vertices[i]);
        c["snap_distance"] = r.snap_distance[i];
        cps.push_back(c);
    }
    P["control_points"] = cps;
    io::Json legs = io::Json::array();
    for (const auto& lg : r.path.legs) {
        io::Json l;
        l["from"] = static_cast<unsigned long long>(lg.from);
        l["to"] = static_cast<unsigned long long>(lg.to);
        l["length"] = lg.length;
        l["cost"] = lg.cost;
        l["settled_nodes"] = static_cast<unsigned long long>(lg.settled);
        legs.push_back(l);
    }
    P["legs"] = legs;
    return P;
}

io::Json graph_cut_report(const mesh::LabelStats& S, const mesh::LabelOptions& opt) {
    io::Json G;
    G["capacity"] = opt.capacity == mesh::CutCapacity::Length ? "length" : "cost";
    G["seeds"] = opt.seeds == mesh::SeedMode::Height ? "height" : "path";
    if (opt.seeds == mesh::SeedMode::PathLevels)
        G["path_margin"] = opt.path_margin;
    G["height_min"] = S.h_min;
    G["height_max"] = S.h_max;
    G["top_level"] = S.top_level;
    G["bottom_level"] = S.bottom_level;
    G["top_seeds"] = static_cast<unsigned long long>(S.top_seeds);
    G["bottom_seeds"] = static_cast<unsigned long long>(S.bottom_seeds);
    G["cut_faces"] = static_cast<unsigned long long>(S.cut_faces);
    G["blocked_edges"] = static_cast<unsigned long long>(S.blocked_edges);
    G["cut_faces_by_majority"] = static_cast<unsigned long long>(S.cut_faces_by_majority);
    G["regions"] = static_cast<unsigned long long>(S.components);
    G["regions_upper_only"] = static_cast<unsigned long long>(S.upper_only);
    G["regions_lower_only"] = static_cast<unsigned long long>(S.lower_only);
    G["regions_unseeded"] = static_cast<unsigned long long>(S.unseeded);
    G["regions_max_flow"] = static_cast<unsigned long long>(S.graph_cut);
    G["max_flow_faces"] = static_cast<unsigned long long>(S.graph_cut_faces);
    G["min_cut"] = S.flow;
    return G;
}

} // namespace

MeshSegmentResult segment_mesh(const MeshData& m, const std::vector<mesh::Vec3d>& control,
                               const MeshSegmentOptions& opt, spdlog::logger* log) {
    check_options(control, opt);
    MeshSegmentResult r;
    PhaseClock clock(log);
    const mesh::SegmentTopology topo = mesh::build_segment_topology(m);
    std::vector<std::uint32_t> comp;
    const std::uint32_t n_comp = mesh::face_components(topo, comp);
    std::vector<std::uint32_t>().swap(comp);
    if (topo.degenerate_faces && log)
        log->warn("{} faces with a repeated vertex are skipped (labelled like a neighbour)",
                  topo.degenerate_faces);
    if (topo.nonmanifold_edges && log)
        log->info("{} non-manifold edges (> 2 triangles)", topo.nonmanifold_edges);
    r.mean_edge_length = mean_edge_length(m, topo);
    r.min_interval = opt.min_interval > 0 ? opt.min_interval : r.mean_edge_length / 3;
    if (log)
        log->info("{} vertices, {} faces, {} edges, mean edge {}, d_min {}", m.vertices.size(),
                  m.faces.size(), topo.edges.size(), r.mean_edge_length, r.min_interval);
    clock.lap("topology");
    r.curvature = geom::directional_curvature(m, opt.up, topo.face_ok);
    choose_curvature_weight(m, topo, opt, r, log);
    clock.lap("curvature");
    snap_control_points(m, topo, control, r, log);
    clock.lap("snap");

    mesh::CutPathOptions copt;
    copt.edge_partition = opt.edge_partition;
    copt.min_interval = r.min_interval;
    copt.curvature_weight = r.curvature_weight;
    const mesh::PartitionGraph graph(m, topo, r.curvature, copt);
    r.path = mesh::shortest_cut_path(graph, r.control_vertices, opt.closed);
    clock.lap("cut path");
    r.path_points.reserve(r.path.nodes.size());
    for (auto n : r.path.nodes)
        r.path_points.push_back(graph.position(n));
    if (log)
        log->info("cut path: {} points, length {}, cost {}", r.path.nodes.size(), r.path.length,
                  r.path.cost);

    mesh::LabelOptions lopt = opt.labels;
    lopt.up = opt.up;
    r.part = mesh::label_faces(m, topo, graph, r.path, lopt, r.labels);
    clock.lap("labels");
    if (log)
        log->info("graph cut: capacity {}, seed levels {} (top >= {}, bottom <= {}; {} top, {} "
                  "bottom seeds), {} regions, {} by max-flow; {} upper, {} lower faces",
                  lopt.capacity == mesh::CutCapacity::Cost ? "cost" : "length",
                  lopt.seeds == mesh::SeedMode::Height ? "by height" : "by height and path",
                  r.labels.top_level, r.labels.bottom_level, r.labels.top_seeds,
                  r.labels.bottom_seeds, r.labels.components, r.labels.graph_cut,
                  r.labels.upper_faces, r.labels.lower_faces);

    r.report["mesh"] = mesh_report(m, topo, n_comp, r.mean_edge_length);
    r.report["curvature"] = curvature_report(r, opt);
    r.report["path"] = path_report(r, control, opt, graph.n_nodes());
    r.report["graph_cut"] = graph_cut_report(r.labels, lopt);
    auto& Pt = r.report["parts"];
    Pt["upper_faces"] = static_cast<unsigned long long>(r.labels.upper_faces);
    Pt["lower_faces"] = static_cast<unsigned long long>(r.labels.lower_faces);
    return r;
}

} // namespace scanpath
