// tds-reduce: keep the relevant points of each scan path (SPEC §2, [A] §2.2, [W]).
#include "scanpath/cli/path_tools.hpp"
#include "scanpath/cli/tool_main.hpp"
#include "scanpath/core/errors.hpp"
#include "scanpath/io/path_stream.hpp"
#include "scanpath/stages/tds_reduce.hpp"

#include <cmath>

namespace {

// --target-points: read the paths once, search the tolerance, reduce with it.
void reduce_to_target(scanpath::cli::Context& ctx, scanpath::io::PathReader& in,
                      scanpath::ReduceOptions& opt, std::size_t target, const std::string& units) {
    using namespace scanpath;
    const std::vector<Path> paths = in.read_all();
    const ToleranceSearch found = search_tolerance(paths, in.header(), opt, target);
    (tolerance_is_gamma(opt.method) ? opt.gamma : opt.epsilon) = found.tolerance;
    const char* what = tolerance_is_gamma(opt.method) ? "gamma" : "epsilon";
    if (found.reached)
        ctx.log.info("--target-points {}: {} {} keeps {} points ({} trials)", target, what,
                     found.tolerance, found.points, found.trials);
    else
        ctx.log.warn("--target-points {}: no {} keeps {} points +-1 %; the nearest, {}, keeps {}",
                     target, what, target, found.tolerance, found.points);
    const auto s = reduce_paths(paths, in.header(), ctx.output(), opt, ctx.history, &ctx.log,
                                !ctx.common.report.empty());
    ctx.report["units"] = units;
    io::Json r = summary_json(s, opt);
    io::Json t = io::Json::object();
    t["points"] = static_cast<unsigned long long>(target);
    t["reached"] = found.reached;
    t[what] = found.tolerance;
    t["trials"] = found.trials;
    r["target"] = std::move(t);
    ctx.report["reduction"] = std::move(r);
}

} // namespace

int scanpath::cli::tds_reduce_main(int argc, char** argv) {
    using namespace scanpath;
    ReduceOptions opt;
    std::string method = "tds";
    double epsilon = -1, gamma = -1, noise_floor = -1;
    bool ignore_inf = false, literal = false;
    long long target_points = 0;
    CLI::Option *eps_opt = nullptr, *gamma_opt = nullptr, *nf_opt = nullptr;
    cli::ToolInfo info;
    info.name = "tds-reduce";
    info.purpose = "Keep the relevant points of each scan path within an auditable tolerance "
                   "(TDS, ATDSO, ATDSZ, ULREG, MLREG, 2DTDS, DTPSS)";
    info.example = "scanpath-split scan.xyz --plate auto | tds-reduce --method atdso --epsilon "
                   "0.01 --report red.json | path-filter | bend-detect | path-triangulate -o "
                   "mesh.ply";
    info.memory = cli::Memory::PerPath;
    info.notes =
        "Methods (SPEC §2; every path keeps its first and last point, nothing is merged across\n"
        "paths):\n"
        "  tds    axis through the run's first two points; points within --epsilon (3D) of the\n"
        "         axis line are dropped, the last one inside is kept and starts the next run.\n"
        "         Removed points lie within eps of the axis, within 2 eps of the chord on paths\n"
        "         that advance along it. Default; TDS-inf on streams with an inf column.\n"
        "  atdso  adaptive: axis p_0 -> last point read; p_i-1 dropped while every point since\n"
        "         p_0 is within eps (3D) of the chord. Removed points within eps of their chord.\n"
        "  atdsz  atdso with the vertical distance (z) to the chord.\n"
        "  ulreg  running regression of z on the projected arc length; the run stops when\n"
        "         1 - |r| > --gamma (r := 1 while s_z <= --noise-floor); the last point read is\n"
        "         kept and starts the next run.\n"
        "  mlreg  quadtree over x-y, plane fit per square, quartered while 1 - R > --gamma and\n"
        "         more than 3 points; each final square gives its centre of gravity. It ignores\n"
        "         paths: it WRITES ONE-POINT PATHS (no path edges for the triangulator), then\n"
        "         every inf-run as a 2-point path (kind=inf). Memory: whole input.\n"
        "  2dtds  order-independent, over the projected Delaunay graph of ALL surface points:\n"
        "         flood fill of slabs of height 2 eps around planes through three relevant\n"
        "         neighbouring points; the hull, path ends and each slab's border stay. Every\n"
        "         removed point and all its Delaunay neighbours lie within eps (orthogonal, 3D)\n"
        "         of its slab's plane. Memory: whole input.\n"
        "  dtpss  Delaunay triangulation of ALL surface points; repeatedly removes the interior\n"
        "         vertex with the smallest total absolute curvature TAC < eps (RADIANS, not a\n"
        "         length; default 0.01 in any units) and re-triangulates its hole (Delaunay).\n"
        "         No distance bound; the report gives each removed point's vertical distance\n"
        "         from its re-triangulated hole. Memory: whole input. O(n log n).\n"
        "  2dtds and dtpss KEEP THE PATHS: a point stays in its path when selected; every path\n"
        "  keeps its first and last point (and the ends of each surface run next to an\n"
        "  inf-run); points with identical x-y are all kept. Paths are never merged.\n"
        "inf-points (column inf): each inf-run collapses to its first and last point, and the\n"
        "surface runs between are reduced separately, so the surface points next to every\n"
        "inf-run stay (TDS-inf; the same rule for atdso/atdsz/ulreg). --ignore-inf treats\n"
        "inf-points as ordinary points (the papers' plain schemes).\n"
        "Speed: ATDSO/ATDSZ are O(k^2) per run as published; this build re-tests a point only\n"
        "when the axis has moved enough to possibly push it out (kinetic bounds on the axis\n"
        "rotation resp. slope change, with a rounding margin): same output as the literal\n"
        "algorithm (tested; --literal-atds runs it), typically O(k log k).\n"
        "Distances: atdso/atdsz measure to the chord segment (clamped), so the bound holds on\n"
        "paths that fold back. Header: stats epsilon= (or gamma=, noise_floor=; dtpss:\n"
        "tac_epsilon=) and reduction_method= are set; all other stats, history and per-point "
        "columns of kept\n"
        "points are copied. --report: points in/out per path and in total, ratio (out/in),\n"
        "max and mean deviation of removed surface points from the reduced polyline (3D for\n"
        "tds/atdso/2dtds/dtpss, vertical for atdsz/ulreg; mlreg: vertical residual from the\n"
        "square's plane); 2dtds adds slabs and the max plane distance, dtpss the max TAC removed\n"
        "and the hole deviations. Memory: per path except mlreg, 2dtds, dtpss (whole input).\n"
        "--target-points N: search the method's tolerance (--epsilon, or --gamma for ulreg and\n"
        "mlreg; the option's value is the start) until N points +-1 % are kept: brackets by\n"
        "factors of 4, then bisects on a log scale (at most 80 trial reductions of the input,\n"
        "held in memory: Memory: whole input). The tolerance found is in the header stats and\n"
        "the report (reduction.target); a warning when no tolerance keeps N points +-1 %.";
    return cli::tool_main(
        argc, argv, info,
        [&](CLI::App& app, cli::CommonOptions&) {
            app.add_option("--method", method,
                           "tds (default), atdso, atdsz, ulreg, mlreg, 2dtds, dtpss");
            eps_opt = app.add_option("--epsilon", epsilon,
                                     "Tolerance for tds/atdso/atdsz/2dtds, input units, >= 0 "
                                     "(default 0.01 mm in the data's units); dtpss: TAC "
                                     "threshold in radians (default 0.01)");
            gamma_opt = app.add_option("--gamma", gamma,
                                       "Correlation tolerance for ulreg/mlreg, >= 0 (default "
                                       "0.001 for ulreg, 0.03 for mlreg)");
            nf_opt = app.add_option("--noise-floor", noise_floor,
                                    "ulreg/mlreg: s_z at or below this counts as a perfect fit, "
                                    "input units (default: the header's precision stat, else 0)");
            app.add_flag("--ignore-inf", ignore_inf,
                         "Treat inf-points as ordinary points (no inf-run handling)");
            app.add_option("--target-points", target_points,
                           "Search the tolerance until this many points (+-1 %) are kept")
                ->check(CLI::PositiveNumber);
            app.add_flag("--literal-atds", literal,
                         "atdso/atdsz: run the literal O(k^2) algorithm (same output, slower)");
        },
        [&](cli::Context& ctx) {
            opt.method = parse_reduce_method(method);
            if (eps_opt->count() && !(epsilon >= 0 && std::isfinite(epsilon)))
                throw UsageError("--epsilon must be >= 0 (input units), got " +
                                 eps_opt->results().front());
            if (gamma_opt->count() && !(gamma >= 0 && std::isfinite(gamma)))
                throw UsageError("--gamma must be >= 0, got " + gamma_opt->results().front());
            if (nf_opt->count() && !(noise_floor >= 0 && std::isfinite(noise_floor)))
                throw UsageError("--noise-floor must be >= 0 (input units), got " +
                                 nf_opt->results().front());
            const bool regression =
                opt.method == ReduceMethod::Ulreg || opt.method == ReduceMethod::Mlreg;
            if (regression && eps_opt->count())
                ctx.log.warn("--epsilon is not used by {} (it uses --gamma)", method);
            if (!regression && (gamma_opt->count() || nf_opt->count()))
                ctx.log.warn("--gamma/--noise-floor are not used by {} (it uses --epsilon)",
                             method);
            io::PathReader in(ctx.input());
            const std::string units = ctx.units(in.header().stat("units"));
            const double mm = cli::mm_per_unit(units);
            opt.epsilon =
                eps_opt->count() ? epsilon : (opt.method == ReduceMethod::Dtpss ? 0.01 : 0.01 / mm);
            opt.gamma =
                gamma_opt->count() ? gamma : (opt.method == ReduceMethod::Mlreg ? 0.03 : 0.001);
            if (nf_opt->count()) {
                opt.noise_floor = noise_floor;
            } else if (auto p = in.header().stat_number("precision"); p && *p >= 0) {
                opt.noise_floor = *p;
            } else {
                opt.noise_floor = 0;
                if (regression)
                    ctx.log.info("no precision stat in the header: noise floor 0");
            }
            opt.inf_aware = !ignore_inf;
            opt.reference = literal;
            if (regression)
                ctx.log.info("{}: gamma {} noise floor {} ({})", method, opt.gamma, opt.noise_floor,
                             units);
            else
                ctx.log.info("{}: epsilon {} {}", method, opt.epsilon,
                             opt.method == ReduceMethod::Dtpss ? std::string("rad (TAC)") : units);
            if (target_points > 0) {
                reduce_to_target(ctx, in, opt, static_cast<std::size_t>(target_points), units);
                return;
            }
            auto prog = ctx.progress("reducing", ctx.input().size());
            const bool per_path = !ctx.common.report.empty();
            const auto s = run_tds_reduce(in, ctx.output(), opt, ctx.history, &ctx.log, per_path,
                                          [&](std::uint64_t b) {
                                              if (ctx.progress_enabled())
                                                  prog.draw(b);
                                          });
            if (in.empty_paths())
                ctx.log.warn("{} empty path(s) skipped", in.empty_paths());
            ctx.report["units"] = units;
            ctx.report["reduction"] = summary_json(s, opt);
        });
}

#ifndef SCANPATH_IN_CHAIN // (scanpath-paths compiles this file without its own main)
int main(int argc, char** argv) {
    return scanpath::cli::tds_reduce_main(argc, argv);
}
#endif
