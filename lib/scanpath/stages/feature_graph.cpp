#include "scanpath/stages/feature_graph.hpp"

#include "scanpath/features/editable_triangulation.hpp"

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

// Steps 0–5 on `tri`, built from a mesh with this header in t_build seconds.
MeshData feature_graph_steps(EditableTriangulation& tri, const StreamHeader& header, double t_build,
                             const FeatureGraphStageOptions& opt, io::Json& report,
                             spdlog::logger* log) {
    const double t1 = now_s();
    features::FeatureGraphOptions gopt = opt.graph;
    if (!(gopt.path_spacing > 0))
        if (auto s = header.stat_number("path_spacing"); s && *s > 0)
            gopt.path_spacing = *s;
    const bool estimated = !(gopt.path_spacing > 0);
    if (estimated) {
        report_progress(opt.progress, "path spacing");
        gopt.path_spacing = features::estimate_path_spacing(tri);
    }
    const double t2 = now_s();
    const unsigned threads =
        opt.threads > 0 ? opt.threads : std::max(1u, std::thread::hardware_concurrency());
    gopt.threads = threads;
    // Step 0 (beyond [A]): fit the crease at each feature point.
    features::CreaseRefineResult fit;
    if (opt.refine && gopt.path_spacing > 0) {
        features::CreaseRefineOptions ro = opt.refine_opt;
        ro.radius = opt.refine_radius * gopt.path_spacing;
        ro.trace_step = opt.trace_step * gopt.path_spacing;
        ro.threads = threads;
        ro.radius_max = opt.refine_radius_max * gopt.path_spacing;
        if (auto pr = header.stat_number("precision"); pr && *pr > 0 && std::isfinite(*pr))
            ro.noise = *pr;
        if (auto sx = header.stat_number("sigma_xy"); sx && *sx > 0 && std::isfinite(*sx))
            ro.noise_xy = *sx;
        if (auto phi = header.stat_number("phi"); phi && *phi > 0 && std::isfinite(*phi))
            ro.chord_min_length = 3 * *phi;
        report_progress(opt.progress, "crease fit");
        fit = features::refine_creases(tri, ro);
        gopt.crease_dir = &fit.dir;
        if (log)
            log->info("crease fit: {} of {} feature points fitted ({} to a nearer crease), {} "
                      "dropped (smooth within the noise); {} moved to a path vertex, {} to a "
                      "new Steiner vertex, {} merged; tracing added {} (+{} on vertices)",
                      fit.fitted, fit.features, fit.nearer, fit.dropped, fit.moved, fit.inserted,
                      fit.merged, fit.traced, fit.traced_onto);
    }
    const double t3 = now_s();
    report_progress(opt.progress, "feature graphs");
    const auto G = features::build_feature_graphs(tri, gopt);
    const double t4 = now_s();
    if (log) {
        log->info("path spacing {} (estimated: {}), d_max {}", G.path_spacing,
                  estimated ? "yes" : "no", G.max_distance);
        log->info("feature points: {} upper, {} lower; {} feature edges", G.points[0], G.points[1],
                  G.edges.size());
    }
    // Share of the feature edges that are not Delaunay edges ([A] §8: 33.5–86.7%).
    std::uint64_t not_in_input = 0, not_delaunay = 0;
    for (const auto& e : G.edges)
        not_in_input += !tri.has_edge(e.a, e.b);
    if (opt.delaunay_fraction && !G.edges.empty()) {
        report_progress(opt.progress, "Delaunay fraction");
        EditableTriangulation dt = tri;
        dt.make_delaunay(true);
        for (const auto& e : G.edges)
            not_delaunay += !dt.has_edge(e.a, e.b);
    }
    const double t5 = now_s();
    // Step 4: insertion.
    std::uint64_t inserted = 0, failed = 0, pieces = 0, steiner = 0, flips = 0;
    std::uint64_t per_kind[2] = {0, 0};
    if (opt.insert) {
        for (const auto& e : G.edges) {
            if ((inserted + failed) % 1024 == 0)
                report_progress(opt.progress, "inserting edges", inserted + failed, G.edges.size());
            auto r = tri.insert_constraint(e.a, e.b, EdgeKind::Feature, opt.restore_delaunay);
            pieces += r.pieces.size();
            steiner += r.steiner;
            flips += r.flips;
            if (r.ok) {
                ++inserted;
            } else {
                ++failed;
                if (log)
                    log->warn("feature edge {}-{} not inserted: {}", e.a, e.b, r.why);
            }
        }
    }
    for (const auto& e : G.edges)
        ++per_kind[e.kind == FeatureKind::Upper ? 0 : 1];
    const double t6 = now_s();
    report_progress(opt.progress, "output mesh");
    MeshData out = tri.to_mesh();
    const double t7 = now_s();
    if (!out.header.stat("path_spacing"))
        out.header.set_stat("path_spacing", G.path_spacing);
    out.header.set_stat("feature_dmax", G.max_distance);

    auto& R = report;
    R["seconds"]["build"] = t_build;
    R["seconds"]["path_spacing"] = t2 - t1;
    R["seconds"]["crease_fit"] = t3 - t2;
    R["seconds"]["graphs"] = t4 - t3;
    R["seconds"]["delaunay_fraction"] = t5 - t4;
    R["seconds"]["insertion"] = t6 - t5;
    R["seconds"]["output"] = t7 - t6;
    R["feature_points"]["upper"] = G.points[0];
    R["feature_points"]["lower"] = G.points[1];
    R["path_spacing"] = G.path_spacing;
    R["max_distance"] = G.max_distance;
    R["crease_test"] = opt.graph.crease_test;
    R["refine"]["enabled"] = opt.refine;
    R["refine"]["features"] = fit.features;
    R["refine"]["fitted"] = fit.fitted;
    R["refine"]["nearer_crease"] = fit.nearer;
    R["refine"]["dropped_smooth"] = fit.dropped;
    R["refine"]["smooth_by_neighbour"] = fit.shared;
    R["refine"]["moved"] = fit.moved;
    R["refine"]["inserted"] = fit.inserted;
    R["refine"]["merged"] = fit.merged;
    R["refine"]["apex_capped"] = fit.capped;
    R["refine"]["traced"] = fit.traced;
    R["refine"]["traced_onto_vertices"] = fit.traced_onto;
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
    R["not_in_input_triangulation_fraction"] =
        G.edges.empty() ? 0.0 : static_cast<double>(not_in_input) / G.edges.size();
    if (opt.delaunay_fraction)
        R["not_delaunay_fraction"] =
            G.edges.empty() ? 0.0 : static_cast<double>(not_delaunay) / G.edges.size();
    R["inserted"]["edges"] = inserted;
    R["inserted"]["failed"] = failed;
    R["inserted"]["pieces"] = pieces;
    R["inserted"]["steiner_points"] = steiner;
    R["inserted"]["flips"] = flips;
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
