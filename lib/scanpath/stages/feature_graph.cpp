#include "scanpath/stages/feature_graph.hpp"

#include "scanpath/features/editable_triangulation.hpp"
#include "scanpath/geom/reduce_scanline.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

namespace scanpath {

using features::EditableTriangulation;

namespace {
double now_s() {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}
} // namespace

namespace {

// Step 0 (beyond [A]): fit the crease at each feature point; its lengths are multiples of
// the path spacing, its noise figures come from the header.
features::CreaseRefineResult fit_creases(EditableTriangulation& tri, const StreamHeader& header,
                                         const FeatureGraphStageOptions& opt, double spacing,
                                         unsigned threads, spdlog::logger* log) {
    features::CreaseRefineOptions ro = opt.refine_opt;
    ro.radius = opt.refine_radius * spacing;
    ro.trace_step = opt.trace_step * spacing;
    ro.threads = threads;
    ro.radius_max = opt.refine_radius_max * spacing;
    if (auto pr = header.stat_number("precision"); pr && *pr > 0 && std::isfinite(*pr))
        ro.noise = *pr;
    if (auto sx = header.stat_number("sigma_xy"); sx && *sx > 0 && std::isfinite(*sx))
        ro.noise_xy = *sx;
    if (auto phi = header.stat_number("phi"); phi && *phi > 0 && std::isfinite(*phi))
        ro.chord_min_length = 3 * *phi;
    if (const double tol = geom::chord_tolerance(header.stat("reduction_method").value_or(""),
                                                 header.stat_number("epsilon").value_or(0.0));
        tol > 0)
        ro.chord_max_dz = tol + 3 * std::hypot(ro.noise, ro.noise_xy);
    features::CreaseRefineResult fit = features::refine_creases(tri, ro);
    if (log)
        log->info("crease fit: {} of {} feature points fitted ({} to a nearer crease), {} "
                  "dropped (smooth within the noise); {} moved to a path vertex, {} to a "
                  "new Steiner vertex, {} merged; tracing added {} (+{} on vertices)",
                  fit.fitted, fit.features, fit.nearer, fit.dropped, fit.moved, fit.inserted,
                  fit.merged, fit.traced, fit.traced_onto);
    return fit;
}

// Feature edges that are not edges of the input triangulation, and (when asked) of its plain
// Delaunay triangulation ([A] §8: 33.5–86.7%).
struct EdgeShares {
    std::uint64_t not_in_input = 0, not_delaunay = 0;
};

EdgeShares edge_shares(const EditableTriangulation& tri, const features::FeatureGraphs& G,
                       bool delaunay) {
    EdgeShares s;
    for (const auto& e : G.edges)
        s.not_in_input += !tri.has_edge(e.a, e.b);
    if (delaunay && !G.edges.empty()) {
        EditableTriangulation dt = tri;
        dt.make_delaunay(true);
        for (const auto& e : G.edges)
            s.not_delaunay += !dt.has_edge(e.a, e.b);
    }
    return s;
}

// Step 4: the feature edges inserted as constrained edges.
struct Insertion {
    std::uint64_t inserted = 0, failed = 0, pieces = 0, steiner = 0, flips = 0;
};

Insertion insert_feature_edges(EditableTriangulation& tri, const features::FeatureGraphs& G,
                               bool restore_delaunay, const ProgressFn& progress,
                               spdlog::logger* log) {
    Insertion n;
    for (const auto& e : G.edges) {
        if ((n.inserted + n.failed) % 1024 == 0)
            report_progress(progress, "inserting edges", n.inserted + n.failed, G.edges.size());
        auto r = tri.insert_constraint(e.a, e.b, EdgeKind::Feature, restore_delaunay);
        n.pieces += r.pieces.size();
        n.steiner += r.steiner;
        n.flips += r.flips;
        if (r.ok) {
            ++n.inserted;
        } else {
            ++n.failed;
            if (log)
                log->warn("feature edge {}-{} not inserted: {}", e.a, e.b, r.why);
        }
    }
    return n;
}

// The report's "refine" member.
void report_crease_fit(io::Json& R, bool enabled, const features::CreaseRefineResult& fit) {
    R["enabled"] = enabled;
    R["features"] = fit.features;
    R["fitted"] = fit.fitted;
    R["nearer_crease"] = fit.nearer;
    R["dropped_smooth"] = fit.dropped;
    R["smooth_by_neighbour"] = fit.shared;
    R["moved"] = fit.moved;
    R["inserted"] = fit.inserted;
    R["merged"] = fit.merged;
    R["apex_capped"] = fit.capped;
    R["traced"] = fit.traced;
    R["traced_onto_vertices"] = fit.traced_onto;
}

// The report's graph members: trees, singletons, graphs, edges, rejections, crossings.
void report_graphs(io::Json& R, const features::FeatureGraphs& G) {
    std::uint64_t per_kind[2] = {0, 0};
    for (const auto& e : G.edges)
        ++per_kind[e.kind == FeatureKind::Upper ? 0 : 1];
    R["trees"]["upper"] = G.trees[0];
    R["trees"]["lower"] = G.trees[1];
    R["singletons"]["upper"] = G.singletons[0];
    R["singletons"]["lower"] = G.singletons[1];
    R["graphs"]["upper"] = G.graphs[0];
    R["graphs"]["lower"] = G.graphs[1];
    R["edges"]["upper"] = per_kind[0];
    R["edges"]["lower"] = per_kind[1];
    R["edges"]["leaf_connections"] = G.leaf_edges[0] + G.leaf_edges[1];
    R["rejected"]["boundary_or_inf"] = G.rejected_connection;
    R["rejected"]["crease_test"] = G.rejected_crease;
    R["rejected"]["direction"] = G.rejected_direction;
    R["rejected"]["crease_undecided_kept"] = G.crease_undecided;
    R["removed_crossings"]["upper_lower"] = G.removed_crossing_kinds;
    R["removed_crossings"]["same_kind"] = G.removed_crossing_same;
}

// The report's edge shares and insertion counts.
void report_edges(io::Json& R, const features::FeatureGraphs& G, const EdgeShares& sh,
                  bool delaunay, const Insertion& ins) {
    R["not_in_input_triangulation_fraction"] =
        G.edges.empty() ? 0.0 : static_cast<double>(sh.not_in_input) / G.edges.size();
    if (delaunay)
        R["not_delaunay_fraction"] =
            G.edges.empty() ? 0.0 : static_cast<double>(sh.not_delaunay) / G.edges.size();
    R["inserted"]["edges"] = ins.inserted;
    R["inserted"]["failed"] = ins.failed;
    R["inserted"]["pieces"] = ins.pieces;
    R["inserted"]["steiner_points"] = ins.steiner;
    R["inserted"]["flips"] = ins.flips;
}

// Steps 0–5 on `tri`, built from a mesh with this header in t_build seconds.
MeshData feature_graph_steps(EditableTriangulation& tri, const StreamHeader& header, double t_build,
                             const FeatureGraphStageOptions& opt, io::Json& report,
                             spdlog::logger* log) {
    double t[8] = {0, now_s()};
    features::FeatureGraphOptions gopt = opt.graph;
    if (!(gopt.path_spacing > 0))
        if (auto s = header.stat_number("path_spacing"); s && *s > 0)
            gopt.path_spacing = *s;
    const bool estimated = !(gopt.path_spacing > 0);
    if (estimated) {
        report_progress(opt.progress, "path spacing");
        gopt.path_spacing = features::estimate_path_spacing(tri);
    }
    t[2] = now_s();
    gopt.threads =
        opt.threads > 0 ? opt.threads : std::max(1u, std::thread::hardware_concurrency());
    features::CreaseRefineResult fit;
    if (opt.refine && gopt.path_spacing > 0) {
        report_progress(opt.progress, "crease fit");
        fit = fit_creases(tri, header, opt, gopt.path_spacing, gopt.threads, log);
        gopt.crease_dir = &fit.dir;
    }
    t[3] = now_s();
    report_progress(opt.progress, "feature graphs");
    const auto G = features::build_feature_graphs(tri, gopt);
    t[4] = now_s();
    if (log) {
        log->info("path spacing {} (estimated: {}), d_max {}", G.path_spacing,
                  estimated ? "yes" : "no", G.max_distance);
        log->info("feature points: {} upper, {} lower; {} feature edges", G.points[0], G.points[1],
                  G.edges.size());
    }
    if (opt.delaunay_fraction && !G.edges.empty())
        report_progress(opt.progress, "Delaunay fraction");
    const EdgeShares shares = edge_shares(tri, G, opt.delaunay_fraction);
    t[5] = now_s();
    const Insertion ins =
        opt.insert ? insert_feature_edges(tri, G, opt.restore_delaunay, opt.progress, log)
                   : Insertion{};
    t[6] = now_s();
    report_progress(opt.progress, "output mesh");
    MeshData out = tri.to_mesh();
    t[7] = now_s();
    if (!out.header.stat("path_spacing"))
        out.header.set_stat("path_spacing", G.path_spacing);
    out.header.set_stat("feature_dmax", G.max_distance);
    auto& R = report;
    const char* names[] = {"path_spacing",      "crease_fit", "graphs",
                           "delaunay_fraction", "insertion",  "output"};
    R["seconds"]["build"] = t_build;
    for (int k = 0; k < 6; ++k)
        R["seconds"][names[k]] = t[k + 2] - t[k + 1];
    R["feature_points"]["upper"] = G.points[0];
    R["feature_points"]["lower"] = G.points[1];
    R["path_spacing"] = G.path_spacing;
    R["max_distance"] = G.max_distance;
    R["crease_test"] = opt.graph.crease_test;
    report_crease_fit(R["refine"], opt.refine, fit);
    report_graphs(R, G);
    report_edges(R, G, shares, opt.delaunay_fraction, ins);
    R["vertices"] = static_cast<unsigned long long>(out.vertices.size());
    R["faces"] = static_cast<unsigned long long>(out.faces.size());
    return out;
}

} // namespace

MeshData run_feature_graph(const MeshData& in, const FeatureGraphStageOptions& opt,
                           io::Json& report, spdlog::logger* log) {
    const double t0 = now_s();
    EditableTriangulation tri(in);
    return feature_graph_steps(tri, in.header, now_s() - t0, opt, report, log);
}

MeshData run_feature_graph(MeshData&& in, const FeatureGraphStageOptions& opt, io::Json& report,
                           spdlog::logger* log) {
    const double t0 = now_s();
    EditableTriangulation tri(in);
    const StreamHeader header = in.header;
    in = MeshData{}; // its memory is reused by the steps below (no fresh pages to clear)
    return feature_graph_steps(tri, header, now_s() - t0, opt, report, log);
}

} // namespace scanpath
