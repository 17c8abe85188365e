// scan-generate: synthetic digitizer scans with ground truth (lib/scanpath/synth,
// docs/generator.md).
#include "scanpath/cli/tool_main.hpp"
#include "scanpath/core/errors.hpp"
#include "scanpath/io/format_number.hpp"
#include "scanpath/synth/synth.hpp"
#include "scanpath/synth/truth_io.hpp"

#include <map>
#include <string>

int main(int argc, char** argv) {
    using namespace scanpath;
    synth::ScanSpec opt;
    std::string object = "cylinders", strategy = "raster", sampling = "arc", preset, truth;
    std::size_t points = opt.target_points;
    std::map<std::string, CLI::Option*> opts; // for --preset: which options were given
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
        "cylinders), torus-cut (half torus R 30 r 10 with a vertical cut face), roof (L-shaped\n"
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
        "Files appear only when complete (written to a temporary, then renamed).";
    return cli::tool_main(
        argc, argv, info,
        [&](CLI::App& app, cli::CommonOptions&) {
            opts["object"] =
                app.add_option("--object", object,
                               "cylinders|torus-cut|roof|piston|steps|plane (default cylinders)")
                    ->check(CLI::IsMember(
                        {"cylinders", "torus-cut", "roof", "piston", "steps", "plane"}));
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
            for (auto& [name, o] : opts) { // a repeated option: the last one wins
                o->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
            }
        },
        [&](cli::Context& ctx) {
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
                io::Output c(truth + ".creases");
                synth::write_curves(c, scan.creases, mpu);
                c.commit();
                io::Output o(truth + ".outline");
                synth::write_curves(o, scan.outline, mpu);
                o.commit();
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
