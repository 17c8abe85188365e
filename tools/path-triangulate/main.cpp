// path-triangulate: path-adaptive triangulation of scan paths (SPEC §5).
#include "scanpath/cli/tool_main.hpp"
#include "scanpath/core/errors.hpp"
#include "scanpath/io/path_stream.hpp"
#include "scanpath/stages/path_triangulate.hpp"

int main(int argc, char** argv) {
    using namespace scanpath;
    PathTriangulateOptions opt;
    std::string criterion = "delaunay", optimize = "none", steiner_z = "weighted";
    bool check = false;
    cli::ToolInfo info;
    info.name = "path-triangulate";
    info.purpose = "Triangulate scan paths: constrained Delaunay triangulation of the projected "
                   "points with every path edge present (Steiner points at crossings)";
    info.example = "scanpath-split scan.xyz --plate auto | tds-reduce --epsilon 0.01 | "
                   "path-filter | bend-detect | path-triangulate --report tri.json -o mesh.ply";
    info.memory = cli::Memory::WholeInput;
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
    return cli::tool_main(
        argc, argv, info,
        [&](CLI::App& app, cli::CommonOptions&) {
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
        },
        [&](cli::Context& ctx) {
            opt.criterion = criterion == "abn"   ? tri::Criterion::Abn
                            : criterion == "tac" ? tri::Criterion::Tac
                                                 : tri::Criterion::Delaunay;
            opt.optimize_ea = optimize == "ea";
            opt.tri.steiner_z =
                steiner_z == "first" ? tri::SteinerZ::FirstPath : tri::SteinerZ::Weighted;
            opt.tri.check = check;
            if (!ctx.common.report.empty())
                opt.energies = true;
            io::PathReader in(ctx.input());
            auto rep = run_path_triangulate(in, ctx.output(), opt, ctx.history, &ctx.log);
            ctx.report = std::move(rep);
        });
}
