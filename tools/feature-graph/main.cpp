// feature-graph: sharp feature graphs forced into a path-adaptive triangulation (SPEC §6).
#include "scanpath/cli/tool_main.hpp"
#include "scanpath/io/ply.hpp"
#include "scanpath/stages/feature_graph.hpp"

int main(int argc, char** argv) {
    using namespace scanpath;
    FeatureGraphStageOptions opt;
    bool no_crease = false, no_leaves = false, no_insert = false, no_restore = false,
         no_refine = false;
    cli::ToolInfo info;
    info.name = "feature-graph";
    info.purpose = "Connect sharp feature points into feature graphs and force their edges into "
                   "the triangulation";
    info.example = "scanpath-split scan.xyz --plate auto | tds-reduce | path-filter | "
                   "bend-detect | path-triangulate | feature-graph --report fg.json | "
                   "trim-boundary -o part.ply";
    info.memory = cli::Memory::WholeInput;
    info.notes =
        "Method (SPEC §6, Alberts 2004 §6): per kind (upper with upper, lower with lower) a\n"
        "modified Prim grows feature trees: from the lowest-numbered unused feature point it\n"
        "adds the feature point closest (3D) to the tree, as long as it is within d_max and the\n"
        "straight x-y connection stays inside the triangulation, crosses no ∞- or boundary edge\n"
        "and no outside triangle (one with an ∞-point or ∞-edge). Leaves (degree 1) are then\n"
        "joined in increasing distance, each at most once, closing loops such as a rim. Upper\n"
        "and lower edges that cross are both removed (of two crossing edges of one kind, the\n"
        "longer). Each remaining edge is forced into the triangulation: where it crosses a\n"
        "path edge a Steiner point is inserted with the path edge's z (path edges win), elsewhere\n"
        "crossed edges are flipped (flipable before forceable, [A] §5.3); the free edges around\n"
        "it are then flipped back to constrained Delaunay (--no-delaunay-restore keeps them).\n"
        "Inserted edges are tagged 'feature' (kind 3) in the PLY edge element.\n"
        "Crease test (beyond [A], on by default): a candidate connection is kept only when the\n"
        "surface bends across it: cross-sections perpendicular to it at its ends and at 1/4,\n"
        "1/2, 3/4 must bend (ridge for upper, valley for lower) by at least --crease-angle\n"
        "degrees, using offsets 0.5, 1 and 2 path spacings (both ends and half the inner\n"
        "sections). Default d_max: 3 x the path spacing, estimated as the median distance from\n"
        "a vertex to the nearest path edge of another path in its triangles (stat path_spacing\n"
        "when the header has one). --report: feature points, trees, graphs and edges per kind,\n"
        "rejected candidates, and the fraction of feature edges that are not edges of the\n"
        "Delaunay triangulation of the mesh's vertices (Alberts reports 33.5-86.7%).";
    return cli::tool_main(
        argc, argv, info,
        [&](CLI::App& app, cli::CommonOptions&) {
            app.add_option("--max-distance", opt.graph.max_distance,
                           "d_max: longest feature edge, 3D, input units (default: "
                           "--max-distance-factor x path spacing)")
                ->check(CLI::PositiveNumber);
            app.add_option("--max-distance-factor", opt.graph.max_distance_factor,
                           "Default d_max in path spacings (default 3)")
                ->check(CLI::PositiveNumber);
            app.add_option("--path-spacing", opt.graph.path_spacing,
                           "Distance between neighbouring scan paths, input units (default: "
                           "estimated from the mesh)")
                ->check(CLI::PositiveNumber);
            app.add_flag("--no-crease-test", no_crease,
                         "Connect by distance only, as Alberts 2004 does");
            app.add_option("--crease-angle", opt.graph.crease_angle_deg,
                           "Crease test: minimum bend across a connection, degrees (default 10)")
                ->check(CLI::Range(0.0, 180.0));
            app.add_flag("--no-refine", no_refine,
                         "Skip step 0, the crease fit (relocation onto the fitted crease and "
                         "the direction test), as Alberts 2004");
            app.add_option("--refine-radius", opt.refine_radius,
                           "Crease fit: neighbourhood radius in path spacings (default 1.5)")
                ->check(CLI::PositiveNumber);
            app.add_option("--refine-radius-max", opt.refine_radius_max,
                           "Crease fit: the larger neighbourhood tried where --refine-radius "
                           "shows no crease, in path spacings (default 2.5; <= "
                           "--refine-radius: one scale only)")
                ->check(CLI::NonNegativeNumber);
            app.add_option("--threads", opt.threads,
                           "Threads for the crease fit (default 0 = all cores; the output is "
                           "the same for any number)");
            app.add_option("--trace-step", opt.trace_step,
                           "Crease fit: trace each fitted crease in steps of this many path "
                           "spacings, adding feature points between the paths (default 1; 0 "
                           "= no tracing)")
                ->check(CLI::NonNegativeNumber);
            app.add_option("--max-turn", opt.graph.max_turn_deg,
                           "Direction test: a connection runs within this many degrees of the "
                           "fitted crease direction at its ends (default 30)")
                ->check(CLI::Range(0.0, 90.0));
            app.add_option("--refine-bend", opt.refine_opt.min_bend_deg,
                           "Crease fit: the two planes must bend by this, degrees (default 10)")
                ->check(CLI::Range(0.0, 180.0));
            app.add_flag("--no-leaf-connection", no_leaves,
                         "Feature trees only (skip step 2, the leaf connections)");
            app.add_flag("--no-insert", no_insert,
                         "Compute and report the graphs but leave the triangulation as it is");
            app.add_flag("--no-delaunay-restore", no_restore,
                         "Keep the edges the forcing flips produced (no Lawson flips after)");
        },
        [&](cli::Context& ctx) {
            opt.graph.crease_test = !no_crease;
            opt.graph.connect_leaves = !no_leaves;
            opt.refine = !no_refine;
            opt.insert = !no_insert;
            opt.restore_delaunay = !no_restore;
            opt.delaunay_fraction = !ctx.common.report.empty(); // only the report needs it
            MeshData in = io::read_ply(ctx.input());
            MeshData out = run_feature_graph(in, opt, ctx.report["feature_graph"], &ctx.log);
            out.header.history.push_back(ctx.history);
            io::write_ply(ctx.output(), out);
        });
}
