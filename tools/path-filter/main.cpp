// path-filter: smooth scan paths without flattening sharp bends (SPEC §3, [A] §3).
#include "scanpath/cli/path_tools.hpp"
#include "scanpath/cli/tool_main.hpp"
#include "scanpath/core/errors.hpp"
#include "scanpath/io/path_stream.hpp"
#include "scanpath/stages/path_filter.hpp"

int scanpath::cli::path_filter_main(int argc, char** argv) {
    using namespace scanpath;
    PathFilterOptions opt;
    bool only_xy = false, only_z = false;
    cli::ToolInfo info;
    info.name = "path-filter";
    info.purpose = "Smooth scan paths (x-y and z) without flattening sharp bends";
    info.example = "scanpath-split scan.xyz | path-filter | bend-detect -o bends.txt";
    info.memory = cli::Memory::PerPath;
    info.notes =
        "Method (SPEC §3, Alberts 2004 §3), per path, path ends fixed:\n"
        "  x-y: adaptive limited gravitation filter\n"
        "       p' = t (m + nu (p - m)) + (1 - t) p,  m = mean of the two neighbours,\n"
        "       t = phi_dist(shorter incident step; 1 up to --d-a, 0 from --d-b),\n"
        "       nu = min(1, phi / (sum of the incident steps)).\n"
        "  z:   zeta lp + (1 - zeta) med over a window of --window x phi (arc length), lp the\n"
        "       weighted mean, med the weighted median of the profile as a rectangular signal;\n"
        "       zeta = 1 for |lp - med| <= --zeta-low x phi_z, 0 from --zeta-high x phi_z.\n"
        "       Beyond Alberts: the window is --slope-window (0.34) x as long where the profile\n"
        "       is flat and grows with the slope s as sqrt(1 + s^2 r^2), r = sigma_xy /\n"
        "       precision from the header (x-y noise turns into z noise on slopes), full from\n"
        "       s ~ 2.8 on; only when the header's precision exceeds 1% of phi. A point moves\n"
        "       in z by at most --max-shift (3) x precision, in x-y by at most --max-shift x\n"
        "       sigma_xy (the split's noise estimates).\n"
        "--plain replaces them by the plain Laplacian (midpoint of the neighbours) and the\n"
        "plain low-pass, to see what the adaptive filters keep. Each run of surface points\n"
        "between inf-points is filtered on its own; inf-points never move and its end points\n"
        "stay fixed. phi, sigma, phi_z, sigma_z come from the header (scanpath-split's raw-data\n"
        "statistics); a stream without them (plain GMT) gets them computed from its within-path\n"
        "steps, with a warning, and then the whole input is held in memory. The mm constants\n"
        "are scaled by --units (default: the stream's units).";
    return cli::tool_main(
        argc, argv, info,
        [&](CLI::App& app, cli::CommonOptions&) {
            app.add_flag("--xy", only_xy, "Filter x-y (default: both x-y and z)");
            app.add_flag("--z", only_z, "Filter z (default: both x-y and z)");
            app.add_option("--iterations", opt.iterations, "Filter passes (default 1)")
                ->check(CLI::Range(0, 1000));
            app.add_flag("--plain", opt.plain,
                         "Plain Laplacian (x-y) and plain low-pass (z) for comparison");
            app.add_option("--d-a", opt.d_a_mm,
                           "x-y: full adaption for steps up to this, mm (default 0.025)")
                ->check(CLI::NonNegativeNumber);
            app.add_option("--d-b", opt.d_b_mm,
                           "x-y: no adaption for steps from this on, mm (default 0.075)")
                ->check(CLI::NonNegativeNumber);
            app.add_option("--window", opt.window_phi,
                           "z: window length in multiples of phi (default 3)")
                ->check(CLI::NonNegativeNumber);
            app.add_option("--zeta-low", opt.zeta_low,
                           "z: pure low-pass while |lp - med| <= this x phi_z (default 0.1)")
                ->check(CLI::NonNegativeNumber);
            app.add_option("--zeta-high", opt.zeta_high,
                           "z: pure median once |lp - med| >= this x phi_z (default 1)")
                ->check(CLI::NonNegativeNumber);
            app.add_option("--slope-window", opt.slope_window,
                           "z: the window shrinks to this fraction of --window where the "
                           "profile is flat, growing with the x-y noise the slope turns into z "
                           "noise (header sigma_xy / precision; default 0.34; 1 = fixed, as "
                           "[A])")
                ->check(CLI::Range(0.0, 1.0));
            app.add_option("--max-shift", opt.max_shift,
                           "move a point by at most this x the header's precision in z and "
                           "x sigma_xy in x-y (the split's noise estimates; default 3; 0 = "
                           "no limit, as [A])")
                ->check(CLI::NonNegativeNumber);
            app.add_flag("--recompute-stats", opt.recompute_stats,
                         "Compute phi, sigma, phi_z, sigma_z from this input's within-path "
                         "steps instead of the header's (whole input in memory)");
        },
        [&](cli::Context& ctx) {
            if (only_xy || only_z) {
                opt.xy = only_xy;
                opt.z = only_z;
            }
            if (opt.d_b_mm < opt.d_a_mm)
                throw UsageError("--d-b must not be below --d-a");
            if (opt.zeta_high < opt.zeta_low)
                throw UsageError("--zeta-high must not be below --zeta-low");
            io::PathReader in(ctx.input());
            opt.units = ctx.units(in.header().stat("units"));
            opt.mm_per_unit = cli::mm_per_unit(opt.units);
            if (!in.header().stat("units") && !ctx.common.units_given)
                opt.units.clear(); // do not invent a units stat for a plain file
            run_path_filter(in, ctx.output(), opt, ctx.history, ctx.log, &ctx.report);
        });
}

#ifndef SCANPATH_IN_CHAIN // (scanpath-paths compiles this file without its own main)
int main(int argc, char** argv) {
    return scanpath::cli::path_filter_main(argc, argv);
}
#endif
