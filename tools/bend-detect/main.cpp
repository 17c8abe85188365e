// bend-detect: fuzzy detection of sharp bends (feature points) along scan paths (SPEC §4).
#include "scanpath/cli/path_tools.hpp"
#include "scanpath/cli/tool_main.hpp"
#include "scanpath/io/path_stream.hpp"
#include "scanpath/stages/bend_detect.hpp"

int scanpath::cli::bend_detect_main(int argc, char** argv) {
    using namespace scanpath;
    BendDetectOptions opt;
    auto& P = opt.params;
    double max_gap = -1, max_dz = -1;
    std::string curvature = "angle", nbhd_distance = "arc";
    cli::ToolInfo info;
    info.name = "bend-detect";
    info.purpose = "Mark sharp bends (upper/lower feature points) along scan paths";
    info.example = "scanpath-split scan.xyz | path-filter | bend-detect --all-valuations -o b.txt";
    info.memory = cli::Memory::PerPath;
    info.notes =
        "What a mark means: a bend of one path's profile, a crease candidate. On smooth noisy\n"
        "ground some points bend by chance beyond the thresholds (a generated plane: 1.3% of\n"
        "the points at 0.01 mm noise, 22% at 0.025 mm); feature-graph's crease fit, which\n"
        "sees the surface across the neighbouring paths, drops those and keeps the creases\n"
        "(the mesh's feature edges, kind 3). Raise --threshold or use --filter-z for fewer\n"
        "marks here (docs/filter-and-bends.md).\n"
        "Method (SPEC §4, Alberts 2004 §4) on each path's profile (w = projected arc length, z):\n"
        "  av  angle valuation: min(0.9, F(turning angle)), or a share of the angle between\n"
        "      p[i-1]p[i] and p[i+1]p[i+2] when |p[i]p[i+1]| <= --second-max-step;\n"
        "  cv  compensation valuation: min(0.8, F(angle between two regression lines)) before\n"
        "      and after the point (steps <= --max-gap, accumulated |dz| <= --max-dz, at most\n"
        "      --max-points; total-least-squares fits);\n"
        "  uv  curvature valuation: min(0.8, Fc(c)), c = turning angle between the lines\n"
        "      (radians) over their extent, 1/mm; --curvature slope: [A]'s slope difference\n"
        "      over the extent, which saturates on steep walls with x-y noise;\n"
        "  v = av (+) cv (+) uv with the algebraic or r + s - rs; nv = v reinforced by the\n"
        "  same-kind neighbours' v x 0.63 exp(-0.231 ds^2), ds their distance along the\n"
        "  profile in mm (--nbhd-distance projected: [A]'s w); a run of points of one\n"
        "  kind with nv >= --threshold is a selection interval; its point of largest\n"
        "  fv = xi nv + (1 - xi) exp(-0.693 (z - z_u)^2) becomes the feature point; an\n"
        "  interval holding several strong bends (own v >= --split-level, separated by\n"
        "  --split-gap weak points) gives one feature point per bend (beyond [A]).\n"
        "F(a) = 0 up to --angle-low, 1 from --angle-high (degrees); Fc likewise --curv-low,\n"
        "--curv-high. Upper = the profile turns clockwise (ridge), lower = valley. Points with\n"
        "mixed signs keep an upper and a lower channel; the stronger one is the point's kind.\n"
        "Output columns: feature (-1 lower, 0, 1 upper) and value (fv); --all-valuations adds\n"
        "av cv uv nv (signed: + upper, - lower). inf-points are never marked. Statistics phi,\n"
        "sigma, phi_z, sigma_z come from the header (see path-filter --help). The mm\n"
        "constants are scaled by --units (default: the stream's units).";
    return cli::tool_main(
        argc, argv, info,
        [&](CLI::App& app, cli::CommonOptions&) {
            app.add_flag("--filter-z", opt.filter_z,
                         "Detect on a z-filtered copy of each path (path-filter's adaptive "
                         "low-pass/median, default options) and write the input's z unchanged");
            app.add_flag("--all-valuations", opt.all_valuations,
                         "Add the columns av cv uv nv (signed) for plots and tuning");
            app.add_option("--angle-low", P.angle_low_deg,
                           "F(angle) = 0 up to this, degrees (default 10)")
                ->check(CLI::Range(0.0, 180.0));
            app.add_option("--angle-high", P.angle_high_deg,
                           "F(angle) = 1 from this on, degrees (default 65)")
                ->check(CLI::Range(0.0, 180.0));
            app.add_option("--angle-limit", P.angle_limit, "Cap of av (default 0.9)")
                ->check(CLI::Range(0.0, 1.0));
            app.add_option("--second-max-step", P.second_max_step_mm,
                           "Between-samples angle only for steps up to this, mm (default 0.1)")
                ->check(CLI::NonNegativeNumber);
            app.add_option("--max-gap", max_gap,
                           "Regression lines: largest step, input units (default phi + sigma)")
                ->check(CLI::NonNegativeNumber);
            app.add_option("--max-dz", max_dz,
                           "Regression lines: largest accumulated |dz|, input units (default "
                           "phi_z + sigma_z)")
                ->check(CLI::NonNegativeNumber);
            app.add_option("--max-points", P.max_points,
                           "Regression lines: points per side, the point included (default 5)")
                ->check(CLI::Range(2, 1000));
            app.add_option("--comp-limit", P.comp_limit, "Cap of cv (default 0.8)")
                ->check(CLI::Range(0.0, 1.0));
            app.add_option("--curv-low", P.curv_low, "Fc(c) = 0 up to this, 1/mm (default 0.1)")
                ->check(CLI::NonNegativeNumber);
            app.add_option("--curv-high", P.curv_high, "Fc(c) = 1 from this on, 1/mm (default 1)")
                ->check(CLI::NonNegativeNumber);
            app.add_option("--curv-limit", P.curv_limit, "Cap of uv (default 0.8)")
                ->check(CLI::Range(0.0, 1.0));
            app.add_option("--curvature", curvature,
                           "uv's curvature: 'angle' (turning angle between the regression "
                           "lines over their length; default) or 'slope' ([A]'s slope "
                           "difference, unstable on steep walls)")
                ->check(CLI::IsMember({"angle", "slope"}));
            app.add_option("--nbhd-gain", P.nbhd_gain,
                           "Reinforcement: weight of a neighbour at distance 0 (default 0.63)")
                ->check(CLI::Range(0.0, 1.0));
            app.add_option("--nbhd-rate", P.nbhd_rate,
                           "Reinforcement: Gaussian rate, 1/mm^2 (default 0.231)")
                ->check(CLI::NonNegativeNumber);
            app.add_option("--nbhd-cutoff", P.nbhd_cutoff,
                           "Reinforcement: ignore neighbours weighted below this (default 0.01)")
                ->check(CLI::Range(0.0, 1.0));
            app.add_option("--nbhd-distance", nbhd_distance,
                           "Reinforcement distance: 'arc' (the profile's arc length; default) "
                           "or 'projected' ([A]'s w, which collapses on steep walls)")
                ->check(CLI::IsMember({"arc", "projected"}));
            app.add_option("--threshold", P.threshold,
                           "Selection: nv at least this opens an interval (default 0.5)")
                ->check(CLI::Range(0.0, 1.0));
            app.add_option("--split-gap", P.split_gap,
                           "Split a selection interval at this many consecutive points whose "
                           "own valuation is below --split-level, one feature per strong "
                           "piece (default 2; 0 = [A]: one feature per interval)")
                ->check(CLI::Range(0, 1000000));
            app.add_option("--split-level", P.split_level,
                           "Own valuation v of a strong point for --split-gap (default 0.25)")
                ->check(CLI::Range(0.0, 1.0));
            app.add_option("--xi", P.xi, "Selection: weight of nv in fv (default 0.9)")
                ->check(CLI::Range(0.0, 1.0));
            app.add_option("--z-rate", P.z_rate,
                           "Selection: rate of the height term, 1/mm^2 (default 0.693)")
                ->check(CLI::NonNegativeNumber);
            app.add_flag("--recompute-stats", opt.recompute_stats,
                         "Compute phi, sigma, phi_z, sigma_z from this input's within-path "
                         "steps instead of the header's (whole input in memory)");
            app.add_option("--threads", opt.threads,
                           "Threads: 1 = all work on one; N = N - 1 working on paths beside "
                           "the one that reads and writes (default 0 = one beside it on a "
                           "machine with two or more cores; the output is the same for any "
                           "number)")
                ->check(CLI::Range(0, 64));
        },
        [&](cli::Context& ctx) {
            P.curvature =
                curvature == "slope" ? geom::CurvatureMode::Slope : geom::CurvatureMode::Angle;
            P.nbhd_distance = nbhd_distance == "projected" ? geom::NbhdDistance::Projected
                                                           : geom::NbhdDistance::Arc;
            if (max_gap >= 0)
                opt.max_gap = max_gap;
            if (max_dz >= 0)
                opt.max_dz = max_dz;
            io::PathReader in(ctx.input());
            opt.units = ctx.units(in.header().stat("units"));
            opt.mm_per_unit = cli::mm_per_unit(opt.units);
            if (!in.header().stat("units") && !ctx.common.units_given)
                opt.units.clear();
            run_bend_detect(in, ctx.output(), opt, ctx.history, ctx.log, &ctx.report);
        });
}

#ifndef SCANPATH_IN_CHAIN // (scanpath-paths compiles this file without its own main)
int main(int argc, char** argv) {
    return scanpath::cli::bend_detect_main(argc, argv);
}
#endif
