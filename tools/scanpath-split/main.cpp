// scanpath-split: cut an unmarked digitizer point sequence into scan paths (SPEC §1).
#include "scanpath/cli/path_tools.hpp"
#include "scanpath/cli/tool_main.hpp"
#include "scanpath/core/errors.hpp"
#include "scanpath/core/frame.hpp"
#include "scanpath/geom/scan_frame.hpp"
#include "scanpath/io/format_number.hpp"
#include "scanpath/io/path_stream.hpp"
#include "scanpath/io/points_reader.hpp"
#include "scanpath/stages/scanpath_split.hpp"

int scanpath::cli::scanpath_split_main(int argc, char** argv) {
    using namespace scanpath;
    SplitOptions opt;
    std::string plate, columns = "x,y,z", frame = "xy", outline = "auto";
    double jump_angle = 80;
    double precision = -1, tds_eps = -1, sigma_xy = -1;
    bool no_crossing = false, no_turn = false, literal = false;
    cli::ToolInfo info;
    info.name = "scanpath-split";
    info.purpose = "Cut an unmarked digitizer point sequence (x y z in acquisition order) into "
                   "scan paths";
    info.example = "scanpath-split scan.xyz --plate auto | tds-reduce --epsilon 0.01 | "
                   "path-filter | bend-detect | path-triangulate -o mesh.ply";
    info.memory = cli::Memory::WholeInput;
    info.notes =
        "Method (SPEC §1, Alberts 2004 §2): p_i, p_i+1 stay on one path when the projected step\n"
        "l <= phi (mean step), or l > phi and the step continues the path forward and nearly\n"
        "collinearly (rules 2a/2b: 5 deg tolerance shrinking with l, lambda = 4 mm). Beyond the\n"
        "paper: the reference direction is a chord over up to 5 points long against the x-y\n"
        "noise (sigma_xy, estimated robustly) — back, else ahead unless the next step is the\n"
        "next break; with neither, only the distance decides — the tolerance is widened by the\n"
        "direction's uncertainty (one point thrown back by the noise does not break a path),\n"
        "and a turn of more than --turn-angle between well-resolved steps starts a new path\n"
        "even when l <= phi (zig-zag reversals, serpentine corners).\n"
        "The crossing check then removes edges longer than phi whose z at a crossing differs\n"
        "from the reciprocal-length mean by more than tau = 5 x precision (4 x --tds-epsilon),\n"
        "except where a path crosses itself inside its own noise (a steep wall).\n"
        "--plate auto: the lowest z level holding >= 5% of the points (histogram mode, bin\n"
        "4 x precision), with >= 1% of points clearly above it; z_plate = mode + max(4 x\n"
        "precision, 1.5 bins). Input: one point per line, separators space/tab/,/; with #\n"
        "comments; columns beyond --columns are ignored; a first all-text line is a title.";
    return cli::tool_main(
        argc, argv, info,
        [&](CLI::App& app, cli::CommonOptions&) {
            app.add_option("--columns", columns,
                           "Input column names, comma separated; x, y, z required, others "
                           "ignored (e.g. id,x,y,z)");
            app.add_option("--plate", plate,
                           "Plate level Z (input units): z <= Z is off the object (an ∞-point); "
                           "'auto' estimates it");
            app.add_option("--precision", precision,
                           "Scanner precision in z (input units); default: estimated from the "
                           "data (median deviation from the neighbours' chord)")
                ->check(CLI::PositiveNumber);
            app.add_option("--tds-epsilon", tds_eps,
                           "The data were reduced with TDS tolerance E: crossing threshold 4E")
                ->check(CLI::PositiveNumber);
            app.add_option("--sigma-xy", sigma_xy,
                           "x-y noise (input units); default: estimated from the data")
                ->check(CLI::NonNegativeNumber);
            app.add_option("--lambda", opt.lambda_mm, "Decay length of rule 2b, mm (default 4)")
                ->check(CLI::PositiveNumber);
            app.add_option("--tolerance", opt.tolerance_deg,
                           "Base collinearity tolerance, degrees (default 5)")
                ->check(CLI::Range(0.0, 90.0));
            app.add_option("--turn-angle", opt.turn_angle_deg,
                           "A turn above this (degrees, default 60) between well-resolved steps "
                           "starts a new path even for short steps")
                ->check(CLI::Range(0.0, 180.0));
            app.add_flag("--no-break-on-reversal", no_turn,
                         "Short steps (l <= phi) never break, whatever their direction");
            app.add_option("--reference-points", opt.reference_points,
                           "Points back for the reference direction (default 5)")
                ->check(CLI::Range(1, 100));
            app.add_flag("--literal", literal,
                         "The paper's rules only: last-segment reference, no noise widening, "
                         "no turn rule");
            app.add_flag("--no-crossing-check", no_crossing, "Skip the crossing check");
            app.add_option("--frame", frame,
                           "Scanner frame in which the scan is a height field: xy (default), "
                           "view:AX,AY,AZ (along a view axis towards the scanner), auto "
                           "(estimated; see the report), spherical[:X,Y,Z] (TLS, centre default "
                           "0,0,0), cylindrical:X,Y,Z,AX,AY,AZ (turntable axis)")
                ->check([](const std::string& v) {
                    try {
                        parse_frame_request(v);
                    } catch (const std::exception& e) {
                        const std::string m = e.what(); // CLI11 names the option itself
                        return m.rfind("--frame: ", 0) == 0 ? m.substr(9) : m;
                    }
                    return std::string();
                });
            app.add_option("--outline", outline,
                           "Mark the outline and occlusions without a plate (depth jumps, gaps, "
                           "path ends as ∞): auto (default: when --plate auto finds no plate or "
                           "the frame is not xy), on, off")
                ->check(CLI::IsMember({"auto", "on", "off"}));
            app.add_option("--jump-sigmas", opt.outline_opt.jump_sigmas,
                           "A depth jump exceeds this many x precision (default 8) ...")
                ->check(CLI::PositiveNumber);
            app.add_option("--jump-angle", jump_angle,
                           "... and is steeper than this, degrees (default 80)")
                ->check(CLI::Range(1.0, 89.9));
            app.add_option("--jump-local", opt.outline_opt.jump_local,
                           "... and exceeds this x the surface's own rise around it (median "
                           "|dz| of the three steps before or after; default 3)")
                ->check(CLI::NonNegativeNumber);
            app.add_option("--gap-factor", opt.outline_opt.gap_factor,
                           "A footprint step above this x spacing is a gap (default 4)")
                ->check(CLI::PositiveNumber);
        },
        [&](cli::Context& ctx) {
            opt.mm_per_unit = cli::mm_per_unit(ctx.common.units);
            if (!plate.empty()) {
                if (plate == "auto") {
                    opt.plate_auto = true;
                } else {
                    double z = 0;
                    if (!io::parse_double(plate, z) || !std::isfinite(z))
                        throw UsageError("--plate: expected a number or 'auto', got '" + plate +
                                         "'");
                    opt.z_plate = z;
                }
            }
            if (precision > 0)
                opt.precision = precision;
            if (tds_eps > 0)
                opt.tds_epsilon = tds_eps;
            if (sigma_xy >= 0)
                opt.sigma_xy = sigma_xy;
            opt.crossing_check = !no_crossing;
            opt.break_on_turn = !no_turn;
            if (literal) {
                opt.noise_aware = false;
                opt.break_on_turn = false;
                opt.reference_points = 1;
            }
            io::PointsReadOptions ropt;
            ropt.columns.clear();
            std::string cur;
            for (char c : columns + ",") {
                if (c == ',') {
                    ropt.columns.push_back(cur);
                    cur.clear();
                } else {
                    cur += c;
                }
            }
            auto read = io::read_points_parallel(ctx.input(), ropt);
            if (read.title_lines)
                ctx.log.info("skipped a title line");
            if (read.extra_column_rows)
                ctx.log.info("{} rows had extra columns (ignored)", read.extra_column_rows);
            if (read.segment_lines)
                ctx.log.warn("{} '>' segment lines ignored (input is taken as unmarked points)",
                             read.segment_lines);
            const FrameRequest freq = parse_frame_request(frame);
            io::Json frame_report;
            const Frame fr = geom::resolve_frame(read.points, freq, &frame_report);
            to_frame(fr, read.points);
            if (!fr.identity())
                ctx.log.info("frame {}", fr.describe());
            opt.scanner_frame = !fr.identity();
            opt.outline = outline == "on"    ? SplitOptions::Outline::On
                          : outline == "off" ? SplitOptions::Outline::Off
                                             : SplitOptions::Outline::Auto;
            opt.outline_opt.jump_slope = std::tan(jump_angle * M_PI / 180.0);
            auto res = split_paths(read.points, opt, &ctx.log);
            StreamHeader h = res.header;
            h.stats.insert(h.stats.begin(), {"units", ctx.units(std::nullopt)});
            fr.write(h);
            h.history.push_back(ctx.history);
            io::PathWriter w(ctx.output(), h);
            Path path;
            const auto& P = read.points;
            const auto& V = res.outline.points;
            std::size_t vk = 0; // next virtual point
            const std::size_t np = res.path_start.size();
            auto prog = ctx.progress("writing", np);
            for (std::size_t p = 0; p < np; ++p) {
                const std::size_t b = res.path_start[p];
                const std::size_t e = p + 1 < np ? res.path_start[p + 1] : P.size();
                path.attrs.clear();
                path.attrs.emplace_back("path", std::to_string(p));
                path.points.clear();
                bool all_inf = true;
                auto add_virtual = [&](std::size_t i, bool before) {
                    for (; vk < V.size() && V[vk].at == i && V[vk].before == before; ++vk) {
                        PathPoint q;
                        q.x = V[vk].p[0];
                        q.y = V[vk].p[1];
                        q.z = V[vk].p[2];
                        q.inf = q.steiner = true;
                        path.points.push_back(q);
                    }
                };
                for (std::size_t i = b; i < e; ++i) {
                    add_virtual(i, true);
                    PathPoint q;
                    q.x = P[i][0];
                    q.y = P[i][1];
                    q.z = P[i][2];
                    q.inf = res.inf[i] != 0;
                    all_inf = all_inf && q.inf;
                    path.points.push_back(q);
                    add_virtual(i, false);
                }
                if (all_inf && h.has_column("inf"))
                    path.attrs.emplace_back("kind", "inf");
                w.write(path);
                prog.update(p);
            }
            w.finish();
            auto& R = ctx.report;
            R["input"]["lines"] = static_cast<unsigned long long>(read.lines);
            R["input"]["comment_lines"] = static_cast<unsigned long long>(read.comment_lines);
            R["input"]["blank_lines"] = static_cast<unsigned long long>(read.blank_lines);
            R["input"]["title_lines"] = static_cast<unsigned long long>(read.title_lines);
            R["input"]["extra_column_rows"] =
                static_cast<unsigned long long>(read.extra_column_rows);
            R["split"] = res.report;
            if (freq.kind != FrameRequest::Kind::Xy)
                R["frame"] = frame_report;
        });
}

#ifndef SCANPATH_IN_CHAIN // (scanpath-paths compiles this file without its own main)
int main(int argc, char** argv) {
    return scanpath::cli::scanpath_split_main(argc, argv);
}
#endif
