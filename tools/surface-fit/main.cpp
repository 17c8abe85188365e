// surface-fit: a NURBS surface for CAD (IGES 5.3 entity 128 or STEP AP214) from a reduced scan
// (SPEC §10, [W]).
#include "scanpath/cli/tool_main.hpp"
#include "scanpath/core/errors.hpp"
#include "scanpath/fit/cad_common.hpp"
#include "scanpath/fit/iges.hpp"
#include "scanpath/fit/step.hpp"
#include "scanpath/io/format_number.hpp"
#include "scanpath/io/path_stream.hpp"
#include "scanpath/io/ply.hpp"
#include "scanpath/stages/surface_fit.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <thread>
#include <unistd.h>

namespace {

using namespace scanpath;

// "A,B" or "A" (both the same) into two integers.
void parse_pair(const std::string& option, const std::string& text, int& a, int& b) {
    const auto comma = text.find(',');
    long long x = 0, y = 0;
    const bool ok = comma == std::string::npos ? (io::parse_int(text, x) && (y = x, true))
                                               : io::parse_int(text.substr(0, comma), x) &&
                                                     io::parse_int(text.substr(comma + 1), y);
    if (!ok || x < 1 || y < 1 || x > 100000 || y > 100000)
        throw UsageError(option + ": expected two positive integers A,B, got '" + text + "'");
    a = static_cast<int>(x);
    b = static_cast<int>(y);
}

void check_net(const SurfaceFitOptions& o) {
    if (o.p < 1 || o.q < 1 || o.p > fit::kMaxDegree || o.q > fit::kMaxDegree)
        throw UsageError("--degree: each degree must be 1 to " + std::to_string(fit::kMaxDegree));
    if (o.n < o.p + 1 || o.m < o.q + 1)
        throw UsageError("--net " + std::to_string(o.n) + "," + std::to_string(o.m) + ": degree " +
                         std::to_string(o.p) + "," + std::to_string(o.q) + " needs at least " +
                         std::to_string(o.p + 1) + "," + std::to_string(o.q + 1) +
                         " control points");
    constexpr long long kMaxControls = 512LL * 512LL;
    if (static_cast<long long>(o.n) * o.m > kMaxControls)
        throw UsageError("--net " + std::to_string(o.n) + "," + std::to_string(o.m) + ": " +
                         std::to_string(static_cast<long long>(o.n) * o.m) +
                         " control points; at most " + std::to_string(kMaxControls) + " (512x512)");
}

std::vector<Path> read_paths(io::LineReader& in, StreamHeader* header) {
    io::PathReader pr(in);
    auto paths = pr.read_all();
    if (header)
        *header = pr.header();
    return paths;
}

std::string cad_format(const std::string& given, const std::string& output) {
    if (!given.empty())
        return given;
    const auto ends = [&](const char* suf) {
        const std::string s(suf);
        return output.size() >= s.size() &&
               output.compare(output.size() - s.size(), s.size(), s) == 0;
    };
    return (ends(".step") || ends(".stp") || ends(".STEP") || ends(".STP")) ? "step" : "iges";
}

void check_name(const std::string& name) {
    for (char c : name)
        if (!(c >= '0' && c <= '9') && !(c >= 'a' && c <= 'z') && !(c >= 'A' && c <= 'Z') &&
            c != '-' && c != '_' && c != '.')
            throw UsageError("--name: letters, digits, '-', '_', '.' only");
}

// ES progress lines on stderr on a terminal (or with --progress), not with -q.
void set_es_progress(cli::Context& ctx, SurfaceFitOptions& opt) {
    if (!(ctx.progress_enabled() || isatty(STDERR_FILENO)) || ctx.common.quiet)
        return;
    opt.es_progress = [](int g, double best) {
        fmt::print(stderr, "surface-fit: es generation {} best sum d^2 {}\n", g, best);
    };
}

// The fit, its data errors located in the input file.
FitOutcome fit_located(cli::Context& ctx, const FitPoints& points, const SurfaceFitOptions& opt) {
    try {
        return fit_surface(points, opt);
    } catch (const InputError& e) {
        throw InputError(ctx.input().name(), 0, e.what());
    }
}

// --check FILE: the held-out points' distances into the report.
void check_held_out(cli::Context& ctx, const std::string& file, const FitOutcome& f) {
    io::LineReader in(file);
    const FitPoints held = collect_points(read_paths(in, nullptr));
    DistanceStats cs;
    point_distances(f.surface, f.domain, held.pts, &cs);
    ctx.report["check"] = distance_json(cs);
    ctx.log.info("check: {} points, mean {} max {}", cs.count, cs.mean, cs.max);
}

void write_mesh(const std::string& file, StreamHeader header, const std::string& history,
                const FitOutcome& f, const FitPoints& points) {
    header.history.push_back(history);
    io::Output out(file);
    io::write_ply(out, surface_mesh(f.surface, f.domain, points, header));
    out.commit();
}

// The input paths with column `distance`: every point's signed 3D distance to the surface.
void write_deviations(const std::string& file, std::vector<Path> paths, StreamHeader header,
                      const FitOutcome& f, const std::string& history) {
    std::vector<fit::Vec3> all;
    for (const auto& p : paths)
        for (const auto& q : p.points)
            all.push_back({q.x, q.y, q.z});
    const auto d = point_distances(f.surface, f.domain, all, nullptr);
    const std::size_t n_extra = header.extra_columns().size();
    header.add_column("distance");
    header.history.push_back(history);
    io::Output out(file);
    io::PathWriter w(out, header);
    std::size_t k = 0;
    for (auto& p : paths) {
        std::vector<double> extra;
        extra.reserve(p.points.size() * (n_extra + 1));
        for (std::size_t i = 0; i < p.points.size(); ++i) {
            for (std::size_t e = 0; e < n_extra; ++e)
                extra.push_back(p.extra[i * n_extra + e]);
            extra.push_back(d[k++]);
        }
        p.extra = std::move(extra);
        w.write(p);
    }
    w.finish();
    out.commit();
}

} // namespace

int main(int argc, char** argv) {
    SurfaceFitOptions opt;
    opt.parameter_corrections =
        10; // the tool default (docs/surface-fit.md: 8x8 held-out mean
            // 0.259 mm against 0.31 for plain least squares and 0.331 for FreeCAD)
    std::string degree = "3,3", net = "8,8", knots = "adaptive", optimize = "none", format;
    std::string mesh_file, deviations_file, check_file, name = "surface";
    cli::ToolInfo info;
    info.name = "surface-fit";
    info.purpose = "Fit a NURBS surface z = S(x, y) to a (reduced) scan and write it for CAD "
                   "(IGES 5.3 entity 128 or STEP AP214)";
    info.example = "scanpath-split piston.xyz --plate auto | tds-reduce --method mlreg "
                   "--target-points 3000 | surface-fit --net 8,8 -o piston.igs --mesh "
                   "piston-fit.ply --report fit.json";
    info.memory = cli::Memory::WholeInput;
    info.notes =
        "Input: a path stream or plain x y z points. inf-points are not on the surface: they\n"
        "are left out of the fit (report: fit.inf_points_left_out) and bound the --mesh.\n"
        "Model (SPEC §10): u, v affine in x, y over the object points' bounding box; clamped\n"
        "knots (--knots uniform, or adaptive: inner knots at the weighted quantiles of the\n"
        "points' x resp. y, points with a bend-detect feature value fv weigh 1 + fv); control\n"
        "points at the Greville abscissae with heights from least squares plus --smooth x a\n"
        "thin-plate + membrane energy of the control net (relative to the data term, so knot\n"
        "spans without points stay determined; 0 turns it off). --correct N reweights each\n"
        "point by n_z^2 (surface normal) N times, so the fit approaches the 3D distances.\n"
        "--parameter-correction N (Hoschek): N times, project every point onto the surface and\n"
        "refit x, y (offsets from the Greville grid) and z of the control points at the feet;\n"
        "lowers the 3D distances most on steep data (docs/surface-fit.md), ~N x the time.\n"
        "Distances are 3D point-surface distances (Newton projection), not vertical ones.\n"
        "--optimize es: the (mu+lambda) evolution strategy of [W] ((50+200) by default) on\n"
        "the weights (log-normal, > 0) and inner knots; every candidate's heights re-solved by\n"
        "least squares, fitness = sum of squared 3D distances. Self-adaptive step sizes,\n"
        "seeded (--seed): the same result on any thread count, unless --time-limit stops it\n"
        "first (the report says which). Progress lines on stderr on a terminal.\n"
        "Output: IGES (default, or -o *.igs/*.iges) or STEP (-o *.step/*.stp, or --format);\n"
        "units from --units or the stream (IGES units flag; STEP length unit). Files carry no\n"
        "date or version (fixed 1970-01-01 stamps), so the same input gives the same bytes.\n"
        "--mesh FILE: PLY of the surface on a grid, trimmed to the points' footprint.\n"
        "--deviations FILE: the input points with column distance (signed, + above).\n"
        "--check FILE: held-out points; their distance statistics go to the report.\n"
        "Errors: fewer than 3 object points, points on a line in x-y, a singular system with\n"
        "--smooth 0 (exit 1); a net smaller than degree + 1 or above 512x512 (exit 2).";
    return cli::tool_main(
        argc, argv, info,
        [&](CLI::App& app, cli::CommonOptions&) {
            app.add_option("--degree", degree,
                           "Degrees P,Q in u (x) and v (y), 1 to 7 (default 3,3)");
            app.add_option("--net", net, "Control points N,M in u and v (default 8,8)");
            app.add_option("--knots", knots, "adaptive (default) | uniform")
                ->check(CLI::IsMember({"uniform", "adaptive"}));
            app.add_option("--smooth", opt.smooth, "Relative smoothing weight, >= 0 (default 1e-5)")
                ->check(CLI::NonNegativeNumber);
            app.add_option("--correct", opt.corrections,
                           "Rounds of orthogonal reweighting after the fit (default 0)")
                ->check(CLI::Range(0, 20));
            app.add_option("--parameter-correction", opt.parameter_corrections,
                           "Rounds of Hoschek's parameter correction: x, y, z of the control "
                           "points refitted at the points' feet (default 10; 0 = plain least "
                           "squares)")
                ->check(CLI::Range(0, 50));
            app.add_option("--optimize", optimize, "none (default) | es")
                ->check(CLI::IsMember({"none", "es"}));
            app.add_option("--generations", opt.generations, "ES generations (default 100)")
                ->check(CLI::Range(0, 1000000));
            app.add_option("--time-limit", opt.time_limit, "ES time limit, s (default 30)")
                ->check(CLI::PositiveNumber);
            app.add_option("--seed", opt.seed, "ES random seed (default 1)");
            app.add_option("--mu", opt.mu, "ES parents (default 50, as [W])")
                ->check(CLI::Range(1, 100000));
            app.add_option("--lambda", opt.lambda, "ES offspring per generation (default 200)")
                ->check(CLI::Range(1, 1000000));
            app.add_option("--format", format, "iges | step (default: from -o, else iges)")
                ->check(CLI::IsMember({"iges", "step"}));
            app.add_option("--name", name, "Product name in the file (default surface)");
            app.add_option("--mesh", mesh_file, "Also write the surface as a PLY mesh")
                ->type_name("FILE");
            app.add_option("--deviations", deviations_file,
                           "Also write the points with their signed distance (path stream)")
                ->type_name("FILE");
            app.add_option("--check", check_file, "Held-out points to measure the fit on")
                ->type_name("FILE");
        },
        [&](cli::Context& ctx) {
            parse_pair("--degree", degree, opt.p, opt.q);
            parse_pair("--net", net, opt.n, opt.m);
            check_net(opt);
            check_name(name);
            opt.adaptive_knots = knots == "adaptive";
            opt.evolution = optimize == "es";
            opt.threads = std::max(1u, std::min(8u, std::thread::hardware_concurrency()));
            set_es_progress(ctx, opt);
            StreamHeader header;
            auto paths = read_paths(ctx.input(), &header);
            const std::string units = ctx.units(header.stat("units"));
            const fit::CadUnit unit = fit::cad_unit(units);
            const FitPoints points = collect_points(paths);
            if (points.inf_points)
                ctx.log.info("{} inf-points left out of the fit", points.inf_points);
            const FitOutcome f = fit_located(ctx, points, opt);
            if (points.pts.size() <
                static_cast<std::size_t>(opt.n) * static_cast<std::size_t>(opt.m))
                ctx.log.warn("{} object points for {} control points: the smoothing term "
                             "decides where points are missing",
                             points.pts.size(), opt.n * opt.m);
            const auto& d = f.fit_points;
            ctx.log.info("{}x{} degree {},{}: rms {} mean {} max {} ({})", opt.n, opt.m, opt.p,
                         opt.q, d.rms, d.mean, d.max, units);
            const std::string fmt = cad_format(format, ctx.common.output);
            ctx.output().write(fmt == "step" ? fit::write_step(f.surface, unit, name)
                                             : fit::write_iges(f.surface, unit, name));
            ctx.report["units"] = units;
            ctx.report["format"] = fmt;
            ctx.report["fit"] = fit_json(f, opt, points);
            if (!check_file.empty())
                check_held_out(ctx, check_file, f);
            if (!mesh_file.empty())
                write_mesh(mesh_file, header, ctx.history, f, points);
            if (!deviations_file.empty())
                write_deviations(deviations_file, std::move(paths), header, f, ctx.history);
        });
}
