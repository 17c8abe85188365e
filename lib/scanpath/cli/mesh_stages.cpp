// mesh_stages.cpp: the whole-mesh tools path-triangulate, feature-graph and trim-boundary as
// MeshStage units (cli/tool_main.hpp): their options, work and output in one place, so the tool
// (stage_main) and the in-process chain (chain_main, scanpath-mesh) are the same code.
#include "scanpath/cli/mesh_stages.hpp"

#include "scanpath/cli/phase_progress.hpp"
#include "scanpath/core/errors.hpp"
#include "scanpath/io/path_stream.hpp"
#include "scanpath/io/ply.hpp"
#include "scanpath/mesh/openmesh_io.hpp"
#include "scanpath/stages/feature_graph.hpp"
#include "scanpath/stages/path_triangulate.hpp"
#include "scanpath/stages/trim_boundary.hpp"

#include <memory>

namespace scanpath::cli {

MeshStage path_triangulate_stage() {
    struct State {
        PathTriangulateOptions opt;
        std::string criterion = "delaunay", optimize = "none", steiner_z = "weighted";
        bool check = false;
    };
    auto S = std::make_shared<State>();
    MeshStage st;
    ToolInfo& info = st.info;
    info.name = "path-triangulate";
    info.purpose = "Triangulate scan paths: constrained Delaunay triangulation of the projected "
                   "points with every path edge present (Steiner points at crossings)";
    info.example = "scanpath-split scan.xyz --plate auto | tds-reduce --epsilon 0.01 | "
                   "path-filter | bend-detect | path-triangulate --report tri.json -o mesh.ply";
    info.memory = Memory::WholeInput;
    info.notes =
        "Method (SPEC §5, Alberts 2004 §5): the points are projected on the x-y plane (in a\n"
        "local frame at the first point, so UTM-like coordinates keep full precision) and\n"
        "triangulated incrementally with exact orientation and in-circle predicates (BRIO\n"
        "rounds, scan order within a round). Every path edge is then forced by flips\n"
        "(flipable first, forceable next, unforceable never); where it crosses an earlier\n"
        "path edge a Steiner point is inserted (steiner=1), its z interpolated on both edges\n"
        "and combined with reciprocal-length weights (--steiner-z first: the earlier path's\n"
        "z). Lawson flips of non-path edges then give the constrained Delaunay triangulation.\n"
        "∞-paths (runs of inf=1 points) keep only their first and last point; edges with an\n"
        "∞ endpoint are ∞-edges (kind 2), the others path edges (kind 1).\n"
        "Merging: points with identical x-y are one vertex: the first in input order, with\n"
        "the mean z of the group, the strongest feature (largest value), inf only if all\n"
        "merged points are ∞-points. A path edge through an existing vertex is split there.\n"
        "--criterion abn|tac: greedy improving flips of non-path edges (convex quadrilaterals)\n"
        "minimising the angle between normals (ABN) or the total absolute curvature (TAC).\n"
        "--optimize ea: evolutionary TAC search [W] from the TAC-greedy result; seeded.\n"
        "Output: ASCII PLY mesh stream (vertex flags inf feature value steiner; an edge\n"
        "element with the path/∞ edges); faces canonical (smallest index first, sorted).";
    st.setup = [S](CLI::App& app, CommonOptions&) {
        auto& opt = S->opt;
        auto& criterion = S->criterion;
        auto& optimize = S->optimize;
        auto& steiner_z = S->steiner_z;
        auto& check = S->check;
        app.add_option("--criterion", criterion,
                       "delaunay (default: the constrained Delaunay triangulation) | abn | "
                       "tac (data-dependent, by improving flips of non-path edges)")
            ->check(CLI::IsMember({"delaunay", "abn", "tac"}));
        app.add_option("--optimize", optimize,
                       "none (default) | ea: evolutionary TAC optimisation [W]")
            ->check(CLI::IsMember({"none", "ea"}));
        app.add_option("--seed", opt.ea.seed, "Seed of --optimize ea (default 1)");
        app.add_option("--generations", opt.ea.generations,
                       "Generations of --optimize ea (default 60)")
            ->check(CLI::Range(0, 1000000));
        app.add_option("--population", opt.ea.parents,
                       "Parents kept per generation of --optimize ea (default 4)")
            ->check(CLI::Range(1, 1000));
        app.add_option("--offspring", opt.ea.offspring,
                       "Offspring per generation of --optimize ea (default 8)")
            ->check(CLI::Range(1, 1000));
        app.add_option("--mutation", opt.ea.mutation,
                       "Random flips in the first generation, as a fraction of the free "
                       "edges (default 0.02); decreases as 1/(1+generation)")
            ->check(CLI::Range(0.0, 1.0));
        app.add_option("--steiner-z", steiner_z,
                       "z of a Steiner point: weighted (reciprocal-length mean of both "
                       "edges, default) | first (the earlier path's edge)")
            ->check(CLI::IsMember({"weighted", "first"}));
        app.add_flag("--check", check, "Validate the triangulation (slow; for debugging)");
    };
    st.run = [S](Context& ctx, MeshData* in) {
        if (in)
            throw UsageError("path-triangulate reads a path stream: it starts a chain");
        auto& opt = S->opt;
        opt.criterion = S->criterion == "abn"   ? tri::Criterion::Abn
                        : S->criterion == "tac" ? tri::Criterion::Tac
                                                : tri::Criterion::Delaunay;
        opt.optimize_ea = S->optimize == "ea";
        opt.tri.steiner_z =
            S->steiner_z == "first" ? tri::SteinerZ::FirstPath : tri::SteinerZ::Weighted;
        opt.tri.check = S->check;
        if (!ctx.common.report.empty())
            opt.energies = true;
        io::PathReader reader(ctx.input());
        io::Json rep = io::Json::object();
        PhaseProgress progress(ctx.progress_enabled(), "path-triangulate");
        PathTriangulateOptions run_opt = opt; // with the display, which lives here only
        run_opt.progress = progress.callback();
        MeshData m = read_and_triangulate(reader, run_opt, ctx.history, &ctx.log, rep);
        ctx.report = std::move(rep);
        return m;
    };
    st.write = [](Context& ctx, MeshData& m) { write_mesh_timed(ctx.output(), m, ctx.report); };
    return st;
}

namespace {

// feature-graph's options as given (the --no-* flags turn the defaults off).
struct FeatureGraphState {
    FeatureGraphStageOptions opt;
    bool no_crease = false, no_leaves = false, no_insert = false, no_restore = false,
         no_refine = false;
};

// feature-graph's --help: name, purpose, example and method notes.
ToolInfo feature_graph_info() {
    ToolInfo info;
    info.name = "feature-graph";
    info.purpose = "Connect sharp feature points into feature graphs and force their edges into "
                   "the triangulation";
    info.example = "scanpath-split scan.xyz --plate auto | tds-reduce | path-filter | "
                   "bend-detect | path-triangulate | feature-graph --report fg.json | "
                   "trim-boundary -o part.ply";
    info.memory = Memory::WholeInput;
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
    return info;
}

// feature-graph's own options.
void add_feature_graph_options(CLI::App& app, FeatureGraphState& st) {
    auto& opt = st.opt;
    auto& no_crease = st.no_crease;
    auto& no_leaves = st.no_leaves;
    auto& no_insert = st.no_insert;
    auto& no_restore = st.no_restore;
    auto& no_refine = st.no_refine;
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
    app.add_flag("--no-crease-test", no_crease, "Connect by distance only, as Alberts 2004 does");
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
                   "Threads for the crease fit and the feature graphs (default 0 = all "
                   "cores; the output is the same for any number)");
    app.add_option("--trace-step", opt.trace_step,
                   "Crease fit: trace each fitted crease in steps of this many path "
                   "spacings, adding feature points between the paths (default 1; 0 "
                   "= no tracing)")
        ->check(CLI::NonNegativeNumber);
    app.add_option(
           "--max-turn", opt.graph.max_turn_deg,
           "Direction test: a connection runs within this many degrees of the "
           "fitted crease direction at its ends (default 20, the tolerance a crease edge is "
           "measured with)")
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
}

// feature-graph's work: the options from the flags, the mesh read or taken over, the graphs.
MeshData run_feature_graph_stage(FeatureGraphState& st, Context& ctx, MeshData* in) {
    auto& opt = st.opt;
    opt.graph.crease_test = !st.no_crease;
    opt.graph.connect_leaves = !st.no_leaves;
    opt.refine = !st.no_refine;
    opt.insert = !st.no_insert;
    opt.restore_delaunay = !st.no_restore;
    opt.delaunay_fraction = !ctx.common.report.empty(); // only the report needs it
    MeshData read;
    if (!in)
        read = io::read_ply(ctx.input());
    // The input is not needed afterwards (the chain's carry or the file's mesh): handed
    // over, so its memory is reused.
    PhaseProgress progress(ctx.progress_enabled(), "feature-graph");
    FeatureGraphStageOptions run_opt = opt; // with the display, which lives here only
    run_opt.progress = progress.callback();
    MeshData out = run_feature_graph(std::move(in ? *in : read), run_opt,
                                     ctx.report["feature_graph"], &ctx.log);
    out.header.history.push_back(ctx.history);
    return out;
}

} // namespace

MeshStage feature_graph_stage() {
    auto S = std::make_shared<FeatureGraphState>();
    MeshStage st;
    st.info = feature_graph_info();
    st.setup = [S](CLI::App& app, CommonOptions&) { add_feature_graph_options(app, *S); };
    st.run = [S](Context& ctx, MeshData* in) { return run_feature_graph_stage(*S, ctx, in); };
    st.write = [](Context& ctx, MeshData& m) { io::write_ply(ctx.output(), m); };
    return st;
}

namespace {

// trim-boundary's options as given, and the last run's boundary for the writer.
struct TrimBoundaryState {
    TrimOptions opt;
    std::string format = "ply", boundary;
    bool no_inf = false, no_fill = false, no_half_way = false, no_foot = false;
    bool no_jumps = false, keep_frame = false;
    double slope = -1;       // --half-way-slope, when given
    std::vector<Path> loops; // the last run's boundary, for write
};

// trim-boundary's --help: name, purpose, example and method notes.
ToolInfo trim_boundary_info() {
    ToolInfo info;
    info.name = "trim-boundary";
    info.purpose = "Remove the triangles outside the object (at ∞-points and ∞-edges) and "
                   "extract the boundary";
    info.example = "scanpath-split scan.xyz --plate auto | tds-reduce | path-filter | "
                   "bend-detect | path-triangulate | feature-graph | trim-boundary "
                   "--boundary outline.txt -o part.ply";
    info.memory = Memory::WholeInput;
    info.notes =
        "Method (SPEC §7, Alberts 2004 §7): every triangle with an ∞-point (a point off the\n"
        "object, z <= z_plate) or an ∞-edge is removed; the edges of the remaining mesh that\n"
        "bordered a removed triangle, plus the convex-hull edges that remain, are the boundary.\n"
        "Since ∞-paths are edges of the path-adaptive triangulation, kept triangles stay inside\n"
        "the object except across ∞-runs shortened to one ∞-edge (bridge peeling). Without "
        "∞-points nothing is removed unless --max-edge K asks for\n"
        "the heuristic Alberts compares against: remove triangles with an edge longer than\n"
        "K x phi (x-y length; phi, the mean point spacing, from the header). --no-inf applies\n"
        "that heuristic alone, to compare both on the same mesh.\n"
        "Notch filling (beyond Alberts, on by default, --no-fill): removing every triangle at an\n"
        "∞-point leaves a staircase where a path's last surface point was joined to the next\n"
        "path through that path's ∞-point. A boundary corner u-v-w turning away from the mesh\n"
        "is filled with the triangle u-w-v when u-w is at most --fill-factor (2) path spacings\n"
        "long and no vertex at all (surface or ∞) lies in it: no ∞ evidence, so the notch is\n"
        "taken as object. Repeated until nothing changes.\n"
        "Bridge peeling (beyond Alberts, with the ∞ rule, on by default): an ∞-path reaches the\n"
        "triangulation as one ∞-edge between its end points, so on noisy data surface points at\n"
        "both ends of an ∞-run (the walls of a hole) can form a sliver across the whole ∞ region\n"
        "that touches neither an ∞-point nor an ∞-edge. A kept face is removed when a free edge\n"
        "of it borders a removed face and is longer than 2 x its longest path edge\n"
        "+ --span-factor (4) path spacings; repeated until none is left. --span-factor 0 = off.\n"
        "Half-way boundary (beyond Alberts, with the ∞ rule, on by default, --no-half-way): the\n"
        "true outline lies between a surface point and its ∞ neighbours, so a removed face with\n"
        "both kinds of vertices (surface-∞ edges at most --half-way-factor (2) path spacings)\n"
        "is split at the midpoints of those edges and its surface side kept; the midpoints are\n"
        "new vertices (steiner flag, z halfway). Faces with a surface-∞ edge steeper than\n"
        "--half-way-slope (3; 4 with measurable noise) are not split: on a steep wall the\n"
        "halfway z is a guess off by up\n"
        "to half the wall. Without it the boundary runs through the last\n"
        "surface points, always inside the outline.\n"
        "Foot split (with the half-way rule, where the header's precision is at most 1% of\n"
        "phi, i.e. no measurable noise; --no-foot): the split point is where the surface,\n"
        "descending from the surface point with its fitted gradient, reaches the ∞-point's\n"
        "level (at most half-way; none when the point is at that level already).\n"
        "Output: the kept triangles; vertices no kept triangle uses are dropped (the others\n"
        "keep their order); boundary edges are tagged 'boundary' (kind 4) in the PLY edge\n"
        "element unless they are feature edges. --format off|obj|stl writes geometry only:\n"
        "to a file -o FILE through OpenMesh (STL binary), to stdout as ASCII (STL too).\n"
        "--boundary FILE writes the boundary loops as a path stream: one closed path per loop\n"
        "(first point repeated, attribute closed=1), the object on the left (outer loops\n"
        "counter-clockwise, holes clockwise).\n"
        "Scans without a plate (SPEC §9; header outline=scan from scanpath-split): the depth\n"
        "jumps, gaps and path ends scanpath-split marked are ∞-points and ∞-edges like a\n"
        "plate's; besides, every triangle with an edge between two surface points whose\n"
        "height jump exceeds max(jump_sigmas x precision, jump_slope x footprint length)\n"
        "(the header's values: 8, tan 80 deg) spans an occlusion and is removed (--no-jumps\n"
        "keeps them); components of fewer than --min-component (10) faces, the islands that\n"
        "grazing returns and mixed pixels leave beside a silhouette, are dropped. Scanner frames "
        "(header frame=...): the mesh and the boundary are\n"
        "written in world coordinates (--keep-frame: in the frame).";
    return info;
}

// trim-boundary's own options.
void add_trim_boundary_options(CLI::App& app, TrimBoundaryState& st) {
    auto& opt = st.opt;
    auto& format = st.format;
    auto& boundary = st.boundary;
    auto& no_inf = st.no_inf;
    auto& no_fill = st.no_fill;
    auto& no_half_way = st.no_half_way;
    auto& no_foot = st.no_foot;
    app.add_option("--format", format, "Output format: ply (mesh stream), off, obj, stl")
        ->check(CLI::IsMember({"ply", "off", "obj", "stl"}));
    app.add_option("--boundary", boundary, "Write the boundary loops to FILE as a path stream");
    app.add_option("--max-edge", opt.max_edge,
                   "Also remove triangles with an edge longer than K x phi (K > 0)")
        ->check(CLI::PositiveNumber);
    app.add_option("--phi", opt.phi,
                   "Mean point spacing for --max-edge, input units (default: header "
                   "stat phi)")
        ->check(CLI::PositiveNumber);
    app.add_flag("--no-half-way", no_half_way,
                 "Keep boundary faces whole: the boundary runs through the last surface "
                 "points");
    app.add_option("--half-way-slope", st.slope,
                   "Half-way split: only where the surface-∞ edges are at most this "
                   "steep (|dz| / x-y length; default 3, 4 on scans with measurable "
                   "noise; 0 = any slope)")
        ->check(CLI::NonNegativeNumber);
    app.add_flag("--no-foot", no_foot,
                 "Half-way split even on noise-free scans (default there: split where the "
                 "surface, extrapolated from the last surface point, reaches the "
                 "∞-point's level)");
    app.add_option("--half-way-factor", opt.half_way_factor,
                   "Half-way split: longest surface-∞ edge in path spacings (default 2)")
        ->check(CLI::PositiveNumber);
    app.add_flag("--no-fill", no_fill, "Do not fill boundary notches (Alberts' rule exactly)");
    app.add_option("--fill-factor", opt.fill_factor,
                   "Notch filling: longest new edge in path spacings (default 2)")
        ->check(CLI::PositiveNumber);
    app.add_option("--span-factor", opt.span_factor,
                   "Peel faces bridging an ∞ region: a free edge next to a removed face "
                   "longer than 2 x the face's longest path edge + F path spacings "
                   "(default 4; 0 = off)")
        ->check(CLI::NonNegativeNumber);
    app.add_flag("--no-inf", no_inf,
                 "Ignore ∞-points and ∞-edges (use with --max-edge to compare)");
    app.add_flag("--no-jumps", st.no_jumps,
                 "Keep triangles spanning a depth jump (default: removed where "
                 "scanpath-split marked the outline, header outline=scan)");
    app.add_option("--min-component", opt.min_component_faces,
                   "Where the outline was marked without a plate: drop mesh components of "
                   "fewer faces (default 10; 0 keeps all)");
    app.add_option("--points", opt.points,
                   "Audit: how far the points of FILE (the scan, the removed points included: "
                   "a path stream, e.g. scanpath-split's output, or x y z) lie from the mesh; "
                   "in the log and the report's \"deviation\"");
    app.add_flag("--keep-frame", st.keep_frame,
                 "Write a scanner-frame mesh in its frame coordinates (u v h) instead of "
                 "world coordinates");
}

// The options from the flags; usage errors (--no-inf without --max-edge, a bad --format).
void resolve_trim_options(TrimBoundaryState& st) {
    auto& opt = st.opt;
    opt.use_inf = !st.no_inf;
    opt.fill = !st.no_fill;
    opt.half_way = !st.no_half_way;
    opt.foot = !st.no_foot;
    opt.jumps = !st.no_jumps;
    opt.world = !st.keep_frame;
    if (st.slope >= 0)
        opt.half_way_slope = opt.half_way_slope_noisy = st.slope;
    if (st.no_inf && !(opt.max_edge > 0))
        throw UsageError("--no-inf without --max-edge would trim nothing");
    parse_mesh_format(st.format);
}

// The history line without the boundary file's name and without the --points audit: that is
// I/O, not processing, so the same options give the same bytes whatever the files are called
// and whether the mesh was audited.
std::string history_without_boundary_file(std::string hist) {
    // the option's " --name=value" token (to its next blank) replaced by `by`
    auto replace_token = [&](const char* name, const char* by) {
        if (const auto k = hist.find(name); k != std::string::npos) {
            const auto e = hist.find(' ', k + 1);
            hist.replace(k, (e == std::string::npos ? hist.size() : e) - k, by);
        }
    };
    replace_token(" --boundary=", " --boundary");
    replace_token(" --points=", "");
    return hist;
}

// trim-boundary's work: the mesh read or taken over, trimmed; the boundary kept for write.
MeshData run_trim_boundary_stage(TrimBoundaryState& st, Context& ctx, MeshData* in) {
    resolve_trim_options(st);
    MeshData read;
    if (!in)
        read = io::read_ply(ctx.input());
    // The input is not needed afterwards: handed over, so its memory is reused.
    PhaseProgress progress(ctx.progress_enabled(), "trim-boundary");
    TrimOptions run_opt = st.opt; // with the display, which lives here only
    run_opt.progress = progress.callback();
    TrimResult res = run_trim_boundary(std::move(in ? *in : read), run_opt,
                                       ctx.report["trim_boundary"], &ctx.log);
    res.mesh.header.history.push_back(history_without_boundary_file(ctx.history));
    st.loops = std::move(res.boundary);
    return std::move(res.mesh);
}

// trim-boundary's output: the boundary loops (--boundary FILE) and the mesh in its format.
void write_trim_boundary(const TrimBoundaryState& st, Context& ctx, MeshData& m) {
    if (!st.boundary.empty()) {
        io::Output bout(st.boundary);
        StreamHeader h = m.header;
        h.kind = "paths";
        h.columns = {"x", "y", "z"};
        io::PathWriter w(bout, h);
        for (const auto& p : st.loops)
            w.write(p);
        w.finish();
        bout.commit();
    }
    const MeshFormat f = parse_mesh_format(st.format);
    if (f != MeshFormat::Ply && ctx.common.output != "-" && !ctx.common.output.empty())
        mesh::write_mesh_as(m, ctx.common.output, st.format); // OpenMesh writers
    else
        write_mesh_format(ctx.output(), m, f);
}

} // namespace

MeshStage trim_boundary_stage() {
    auto S = std::make_shared<TrimBoundaryState>();
    MeshStage st;
    st.info = trim_boundary_info();
    st.setup = [S](CLI::App& app, CommonOptions&) { add_trim_boundary_options(app, *S); };
    st.run = [S](Context& ctx, MeshData* in) { return run_trim_boundary_stage(*S, ctx, in); };
    st.write = [S](Context& ctx, MeshData& m) { write_trim_boundary(*S, ctx, m); };
    return st;
}

} // namespace scanpath::cli
