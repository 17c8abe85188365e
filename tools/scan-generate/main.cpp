// scan-generate: synthetic digitizer scans with ground truth (lib/scanpath/synth,
// docs/generator.md).
#include "scanpath/cli/tool_main.hpp"
#include "scanpath/core/errors.hpp"
#include "scanpath/io/format_number.hpp"
#include "scanpath/synth/synth.hpp"
#include "scanpath/synth/tls.hpp"
#include "scanpath/synth/tls_io.hpp"
#include "scanpath/synth/truth_io.hpp"

#include <map>
#include <string>
#include <vector>

namespace {

// Scanner scenes (--scene): lengths arrive in --units, the TLS step in degrees.
struct SceneArgs {
    scanpath::synth::SceneSpec spec;
    std::string scene, order = "raster";
    std::vector<double> position, view;
    double step = 0, noise_range = -1;
};

void add_scene_options(CLI::App& app, SceneArgs& a) {
    const char* g = "Scanner scenes (docs/scan-scenes.md)";
    app.add_option("--scene", a.scene,
                   "Cast a scanner's beams at a scene instead of scanning an object: "
                   "tls-sphere | tls-plane-box | range-blob")
        ->check(CLI::IsMember({"tls-sphere", "tls-plane-box", "range-blob"}))
        ->group(g);
    app.add_option("--order", a.order, "raster (every sweep restarts) | serpentine")
        ->check(CLI::IsMember({"raster", "serpentine"}))
        ->group(g);
    app.add_option("--step", a.step,
                   "Angular step (deg, tls) or grid step (input units, range); 0 = from --points")
        ->check(CLI::NonNegativeNumber)
        ->group(g);
    app.add_option("--distance", a.spec.distance,
                   "tls: scanner to the sphere centre / the wall (input units, default 7 m)")
        ->check(CLI::PositiveNumber)
        ->group(g);
    app.add_option("--position", a.position, "tls: scanner position X,Y,Z (default 0,0,0)")
        ->delimiter(',')
        ->expected(3)
        ->group(g);
    app.add_option("--yaw", a.spec.yaw_deg, "tls: azimuth of the forward axis (deg, default 0)")
        ->group(g);
    app.add_option("--pitch", a.spec.pitch_deg, "tls: elevation of the forward axis (deg)")
        ->group(g);
    app.add_option("--view", a.view, "range: view direction AX,AY,AZ (default 0.3,0.2,-1)")
        ->delimiter(',')
        ->expected(3)
        ->group(g);
    app.add_option("--noise-range", a.noise_range,
                   "Gaussian sigma along the beam (input units; default 0.5 mm tls, 0.05 mm range)")
        ->check(CLI::NonNegativeNumber)
        ->group(g);
    app.add_option("--beam-width", a.spec.beam_width, "Beam diameter in steps (default 0.5)")
        ->check(CLI::PositiveNumber)
        ->group(g);
    app.add_option("--mixed", a.spec.mixed,
                   "Probability of a mixed pixel where a beam straddles a depth jump (default 1)")
        ->check(CLI::Range(0.0, 1.0))
        ->group(g);
    app.add_option("--dropout", a.spec.dropout,
                   "Probability that a beam returns nothing (default 0.005)")
        ->check(CLI::Range(0.0, 1.0))
        ->group(g);
}

void write_text(const std::string& file, const std::string& text) {
    scanpath::io::Output o(file);
    o.write(text);
    o.commit();
}

void write_curves_file(const std::string& file, const std::vector<scanpath::synth::Curve>& curves,
                       double mm_per_unit) {
    scanpath::io::Output o(file);
    scanpath::synth::write_curves(o, curves, mm_per_unit);
    o.commit();
}

void run_scene(scanpath::cli::Context& ctx, SceneArgs a, std::size_t points, bool points_given,
               std::uint64_t seed, const std::string& truth) {
    using namespace scanpath;
    const double mpu = cli::mm_per_unit(ctx.common.units);
    synth::SceneSpec& sp = a.spec;
    sp.scene = synth::parse_scene(a.scene);
    sp.order = synth::parse_sweep_order(a.order);
    const bool tls = synth::is_spherical(sp.scene);
    sp.target_points = points_given ? points : 5000;
    sp.seed = seed;
    sp.distance *= mpu;
    sp.step = tls ? a.step * 3.14159265358979323846 / 180 : a.step * mpu;
    sp.noise_range = a.noise_range >= 0 ? a.noise_range * mpu : (tls ? 0.5 : 0.05);
    if (a.position.size() == 3) {
        sp.position = {a.position[0] * mpu, a.position[1] * mpu, a.position[2] * mpu};
    }
    if (a.view.size() == 3) {
        sp.view = {a.view[0], a.view[1], a.view[2]};
    }
    const synth::SceneScan s = synth::generate_scene_scan(sp);
    ctx.log.info("{} / {}: {} points, {} paths, {} segments, spacing {} mm", a.scene, a.order,
                 s.points.size(), s.path_count(), s.segment_count(), io::format_number(s.spacing));
    if (!truth.empty()) {
        write_text(truth + ".truth", synth::scene_truth_text(s, ctx.common.units, mpu));
        write_text(truth + ".returns", synth::scene_returns_text(s));
        write_text(truth + ".scene", synth::scene_text(s, ctx.common.units, mpu));
        write_curves_file(truth + ".creases", s.creases, mpu);
        write_curves_file(truth + ".silhouette", s.silhouette, mpu);
    }
    ctx.output().write(synth::scene_points_text(s, mpu));
    ctx.report["object"] = a.scene;
    ctx.report["strategy"] = a.order;
    ctx.report["points"] = s.points.size();
    ctx.report["paths"] = s.path_count();
    ctx.report["segments"] = s.segment_count();
    ctx.report["spacing"] = s.spacing / mpu;
    ctx.report["seed"] = static_cast<unsigned long long>(seed);
}

} // namespace

int main(int argc, char** argv) {
    using namespace scanpath;
    synth::ScanSpec opt;
    std::string object = "cylinders", strategy = "raster", sampling = "arc", preset, truth;
    std::size_t points = opt.target_points;
    std::map<std::string, CLI::Option*> opts; // for --preset: which options were given
    SceneArgs scene;
    cli::ToolInfo info;
    info.name = "scan-generate";
    info.purpose = "Generate a synthetic digitizer scan (x y z in acquisition order, no path "
                   "markers) of a test object, with its ground truth";
    info.example = "scan-generate --object cylinders --strategy raster --points 50000 "
                   "--noise-xy 0.025 --noise-z 0.025 --seed 1 -o scan.xyz --truth scan && "
                   "scanpath-split scan.xyz --plate 0.1";
    info.memory = cli::Memory::WholeInput;
    info.default_input = false;
    info.notes =
        "Objects (mm, on a plate at z = 0; docs/generator.md): cylinders (three upright\n"
        "cylinders), torus-cut (half torus R 30 r 10 with a vertical cut face), c-torus (the\n"
        "whole ring cut open by a 60 deg gap: hole and gap are plate), roof (L-shaped\n"
        "hip roof rotated 25 deg, with a valley), piston (79.9 mm piston top: chamfer, bowl,\n"
        "valve pockets), steps (risers and a slope), plane (tilted plane, no plate points).\n"
        "Walls are steep (84 deg), not vertical, so scan lines climb them.\n"
        "Strategies: raster (+x lines stepped in +y), zigzag (alternating +x/-x), oblique\n"
        "(raster at --angle), meander (zigzag with the connecting step sampled; the connector\n"
        "opens the next path), cross-raster (raster at --angle, then at --angle + 90).\n"
        "Lines cover the footprint's bounding box plus 5 mm of plate.\n"
        "Sampling: arc = equal 3D arc length along the surface (touch probe), projected =\n"
        "equal x-y steps (laser). --spacing 0 derives the spacing from --points;\n"
        "--line-spacing 0 uses 2.5 x spacing. Noise is Gaussian, seeded (std::mt19937_64 with\n"
        "our own mapping: the same seed gives the same bytes everywhere).\n"
        "Lengths (--spacing, --line-spacing, --noise-*) are in --units (default mm); the\n"
        "output coordinates too.\n"
        "--truth PREFIX writes PREFIX.truth ('# scanpath-truth v1' header, then 'path_id inf'\n"
        "per point), PREFIX.creases and PREFIX.outline (GMT multisegment, '# scanpath-paths\n"
        "v1', '> kind=upper|lower|boundary closed=0|1 label=NAME', 'x y z' rows).\n"
        "Files appear only when complete (written to a temporary, then renamed).\n"
        "--scene tls-sphere|tls-plane-box|range-blob casts a scanner's beams at a scene\n"
        "instead (no plate; docs/scan-scenes.md): tls sweeps vertically about\n"
        "--position (e.g. scan-generate --scene tls-sphere --truth s -o s.xyz), range casts\n"
        "parallel beams along --view. --truth PREFIX then writes PREFIX.truth (inf = mixed\n"
        "pixel), .returns (segment, face), .scene (the analytic surface), .creases and\n"
        ".silhouette; scripts/eval-tls measures a mesh against them.";
    return cli::tool_main(
        argc, argv, info,
        [&](CLI::App& app, cli::CommonOptions&) {
            opts["object"] =
                app.add_option(
                       "--object", object,
                       "cylinders|torus-cut|c-torus|roof|piston|steps|plane (default cylinders)")
                    ->check(CLI::IsMember(
                        {"cylinders", "torus-cut", "c-torus", "roof", "piston", "steps", "plane"}));
            opts["strategy"] =
                app.add_option("--strategy", strategy,
                               "raster|zigzag|oblique|meander|cross-raster (default raster)")
                    ->check(
                        CLI::IsMember({"raster", "zigzag", "oblique", "meander", "cross-raster"}));
            opts["points"] =
                app.add_option("--points", points,
                               "Approximate number of points (default 50000); sets the spacing "
                               "unless --spacing is given")
                    ->check(CLI::Range(std::size_t{100}, std::size_t{250000000}));
            opts["spacing"] =
                app.add_option("--spacing", opt.spacing,
                               "Along-line sample spacing (input units); 0 = derive from --points")
                    ->check(CLI::NonNegativeNumber);
            opts["line-spacing"] =
                app.add_option("--line-spacing", opt.line_spacing,
                               "Distance between scan lines (input units); 0 = 2.5 x spacing")
                    ->check(CLI::NonNegativeNumber);
            opts["angle"] =
                app.add_option("--angle", opt.angle_deg,
                               "Line direction for oblique and cross-raster, degrees from the x "
                               "axis (default 30)");
            opts["noise-xy"] =
                app.add_option("--noise-xy", opt.noise_xy,
                               "Gaussian sigma added to x and to y (input units, default 0)")
                    ->check(CLI::NonNegativeNumber);
            opts["noise-z"] = app.add_option("--noise-z", opt.noise_z,
                                             "Gaussian sigma added to z (input units, default 0)")
                                  ->check(CLI::NonNegativeNumber);
            opts["nonuniform"] =
                app.add_flag("--nonuniform", opt.nonuniform,
                             "Vary the along-line spacing by about +-40% (smooth and random)");
            opts["clip-radius"] =
                app.add_option("--clip-radius", opt.clip_radius,
                               "Scan only inside the disc of this radius about the centre of "
                               "the object's scan region (input units; 0 = the whole region)")
                    ->check(CLI::NonNegativeNumber);
            opts["sampling"] =
                app.add_option("--sampling", sampling,
                               "arc (equal 3D arc length, default) | projected (equal x-y steps)")
                    ->check(CLI::IsMember({"arc", "projected"}));
            opts["seed"] = app.add_option("--seed", opt.seed, "Random seed (default 1)");
            app.add_option("--preset", preset,
                           "piston-wfig2: [W]'s piston-top scan: raster over the crown (disc of "
                           "diameter 79.9 mm), about 11,314 points, 5 um z noise, exact x-y "
                           "(other options given override it)")
                ->check(CLI::IsMember({"piston-wfig2"}));
            app.add_option("--truth", truth,
                           "Write ground truth to PREFIX.truth, PREFIX.creases, PREFIX.outline")
                ->type_name("PREFIX");
            add_scene_options(app, scene);
            for (auto& [name, o] : opts) { // a repeated option: the last one wins
                o->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
            }
        },
        [&](cli::Context& ctx) {
            if (!scene.scene.empty()) {
                run_scene(ctx, scene, points, opts["points"]->count() > 0, opt.seed, truth);
                return;
            }
            const double mpu = cli::mm_per_unit(ctx.common.units);
            synth::ScanSpec spec = opt;
            // Lengths on the command line are in --units; the generator works in mm.
            spec.spacing *= mpu;
            spec.line_spacing *= mpu;
            spec.noise_xy *= mpu;
            spec.noise_z *= mpu;
            spec.clip_radius *= mpu;
            spec.object = synth::parse_object(object);
            spec.strategy = synth::parse_strategy(strategy);
            spec.sampling = synth::parse_sampling(sampling);
            spec.target_points = points;
            if (!preset.empty()) {
                // Start from the preset; options given explicitly override it.
                synth::ScanSpec p = synth::piston_wfig2();
                const auto given = [&](const char* name) {
                    const auto it = opts.find(name);
                    return it != opts.end() && it->second->count() > 0;
                };
                if (given("object")) {
                    p.object = spec.object;
                }
                if (given("strategy")) {
                    p.strategy = spec.strategy;
                }
                if (given("sampling")) {
                    p.sampling = spec.sampling;
                }
                if (given("points")) {
                    p.target_points = spec.target_points;
                }
                if (given("spacing")) {
                    p.spacing = spec.spacing;
                }
                if (given("line-spacing")) {
                    p.line_spacing = spec.line_spacing;
                }
                if (given("angle")) {
                    p.angle_deg = spec.angle_deg;
                }
                if (given("noise-xy")) {
                    p.noise_xy = spec.noise_xy;
                }
                if (given("noise-z")) {
                    p.noise_z = spec.noise_z;
                }
                if (given("nonuniform")) {
                    p.nonuniform = spec.nonuniform;
                }
                if (given("clip-radius")) {
                    p.clip_radius = spec.clip_radius;
                }
                if (given("seed")) {
                    p.seed = spec.seed;
                }
                spec = p;
            }

            const synth::Scan scan = synth::generate_scan(spec);
            std::size_t n_inf = 0;
            for (const auto f : scan.inf) {
                n_inf += f;
            }
            const double inf_frac =
                scan.points.empty() ? 0.0 : static_cast<double>(n_inf) / scan.points.size();
            ctx.log.info("{} / {}: {} points, {} paths, spacing {} mm, line spacing {} mm, "
                         "{:.1f}% off the object",
                         synth::to_string(spec.object), synth::to_string(spec.strategy),
                         scan.points.size(), scan.path_count(), io::format_number(scan.spacing),
                         io::format_number(scan.line_spacing), 100 * inf_frac);

            if (!truth.empty()) {
                io::Output t(truth + ".truth");
                synth::write_truth(t, scan, ctx.common.units, mpu);
                t.commit();
                write_curves_file(truth + ".creases", scan.creases, mpu);
                write_curves_file(truth + ".outline", scan.outline, mpu);
                ctx.log.info("truth: {}.truth, {}.creases ({} curves), {}.outline ({} curves)",
                             truth, truth, scan.creases.size(), truth, scan.outline.size());
            }
            synth::write_points_xyz(ctx.output(), scan, mpu);

            ctx.report["object"] = std::string(synth::to_string(spec.object));
            ctx.report["strategy"] = std::string(synth::to_string(spec.strategy));
            ctx.report["points"] = scan.points.size();
            ctx.report["paths"] = scan.path_count();
            ctx.report["spacing"] = scan.spacing / mpu;
            ctx.report["line_spacing"] = scan.line_spacing / mpu;
            ctx.report["inf_points"] = n_inf;
            ctx.report["creases"] = scan.creases.size();
            ctx.report["seed"] = static_cast<unsigned long long>(spec.seed);
        });
}
