// segment-eval: mesh-segment on a generated two-part surface with ground truth, and how right
// it is (docs/mesh-segment.md, "Measured").
#include "scanpath/cli/tool_main.hpp"
#include "scanpath/core/errors.hpp"
#include "scanpath/io/format_number.hpp"
#include "scanpath/io/ply.hpp"
#include "scanpath/mesh/segment_eval.hpp"
#include "scanpath/stages/mesh_segment.hpp"
#include "scanpath/synth/jaws.hpp"

#include <string>

namespace {

using namespace scanpath;

// A generated surface, its truth and control points, in input units.
struct Case {
    MeshData mesh;
    std::vector<std::uint8_t> truth;
    std::vector<synth::P3> interface, control;
    bool closed = true;
};

// Shape options over the surface's spec (< 0: keep the spec's value).
struct ShapeTweaks {
    int lobes = -1;
    double amplitude = -1, depth = -1, width = -1, contact_level = -1, apex_ratio = -1;
};

Case make_case(const std::string& surface, std::size_t faces, std::uint64_t seed, int n_control,
               const ShapeTweaks& tw) {
    Case c;
    const bool teeth = surface == "teeth";
    auto spec = teeth ? synth::fused_teeth_spec(1, seed) : synth::interlocking_jaws_spec(1, seed);
    if (tw.lobes > 0)
        spec.lobes = tw.lobes;
    for (auto [given, field] : {std::pair{tw.amplitude, &spec.amplitude},
                                {tw.depth, &spec.depth},
                                {tw.width, &spec.width},
                                {tw.contact_level, &spec.contact_level},
                                {tw.apex_ratio, &spec.apex_ratio}})
        if (given >= 0)
            *field = given;
    spec = synth::jaws_spec_for_faces(faces, spec);
    auto j = synth::make_jaws(spec);
    c.mesh = std::move(j.mesh);
    c.truth = std::move(j.truth);
    c.interface = std::move(j.interface);
    // teeth: an open path over 4.6 rad from 0.9, past two of the three contacts (the third,
    // at 0.4–0.75 rad, is left to the graph cut)
    c.control = teeth ? synth::jaws_control_points(spec, n_control, 0.9, 4.6)
                      : synth::jaws_control_points(spec, n_control);
    c.closed = !teeth;
    return c;
}

void scale_case(Case& c, double s) {
    for (auto& v : c.mesh.vertices) {
        v.x *= s;
        v.y *= s;
        v.z *= s;
    }
    for (auto* line : {&c.interface, &c.control})
        for (auto& p : *line)
            for (auto& x : p)
                x *= s;
}

// PREFIX.ply (the mesh), PREFIX.points (control points), PREFIX.truth (one label per face),
// PREFIX.interface (x y z rows of the true interface).
void write_case(const Case& c, const std::string& prefix) {
    auto rows = [](const std::vector<synth::P3>& pts) {
        std::string s;
        for (const auto& p : pts) {
            for (int k = 0; k < 3; ++k) {
                io::append_number(s, p[static_cast<std::size_t>(k)]);
                s += k < 2 ? ' ' : '\n';
            }
        }
        return s;
    };
    io::Output m(prefix + ".ply");
    io::write_ply(m, c.mesh);
    m.commit();
    io::write_file_atomic(prefix + ".points", rows(c.control));
    io::write_file_atomic(prefix + ".interface", rows(c.interface));
    std::string t;
    for (auto l : c.truth)
        t += l == 1 ? "1\n" : "2\n";
    io::write_file_atomic(prefix + ".truth", t);
}

} // namespace

int main(int argc, char** argv) {
    MeshSegmentOptions opt;
    std::string surface = "jaws", capacity = "cost", seeds = "path", prefix;
    std::size_t faces = 120000;
    std::uint64_t seed = 1;
    int n_control = 8;
    double scale = 1, near = 1;
    ShapeTweaks tweaks;
    cli::ToolInfo info;
    info.name = "segment-eval";
    info.purpose = "Run mesh-segment on a generated two-part surface and measure it against "
                   "the truth";
    info.example = "segment-eval --surface jaws --faces 120000 --seed 1 --write jaws && "
                   "mesh-segment jaws.ply --points jaws.points --closed -o labelled.ply";
    info.memory = cli::Memory::WholeInput;
    info.default_input = false;
    info.notes =
        "Surfaces (mm; lib/scanpath/synth/jaws.hpp): jaws: two bodies of a drum (R 20, H 16)\n"
        "meeting along an interface with 20 cusps of +-2 mm, an open crevice with three\n"
        "contact zones; the control points lie on the true interface, the path is closed.\n"
        "teeth: two arches of 16 teeth with roots (a drum of R 25, roots tapering to 35% of\n"
        "the radius at z = +-12) parted by a deep narrow gap, fused at three contacts; an open\n"
        "path of --control-points (use 10) over 4.6 rad past two contacts, the third left to\n"
        "the graph cut.\n"
        "Figures (stdout, one 'name value' per line; also in --report): area_right (area\n"
        "fraction of the faces labelled right), near_area_right (the same for the faces whose\n"
        "centroid lies within --near of the true interface), path_deviation (mean distance of\n"
        "the cut path to the true interface) and path_deviation_edges (in mean edge lengths),\n"
        "what mesh-segment chose (curvature weight, seeds, capacity), and the same area\n"
        "figures for the best plane cut across the up axis (plane_cut_*), a baseline.\n"
        "--scale multiplies all coordinates (and --near): the figures should not change.";
    return cli::tool_main(
        argc, argv, info,
        [&](CLI::App& app, cli::CommonOptions&) {
            app.add_option("--surface", surface, "jaws (default) | teeth")
                ->check(CLI::IsMember({"jaws", "teeth"}));
            app.add_option("--faces", faces, "Approximate triangle count (default 120000)")
                ->check(CLI::Range(std::size_t{500}, std::size_t{50000000}));
            app.add_option("--seed", seed, "Seed of the vertex jitter (default 1)");
            app.add_option("--control-points", n_control,
                           "Control points on the interface (default 8)")
                ->check(CLI::Range(3, 1000));
            app.add_option("--scale", scale, "Multiply all coordinates (default 1)")
                ->check(CLI::PositiveNumber);
            app.add_option("--near", near,
                           "Near the interface: centroid within this distance, mm before "
                           "--scale (default 1)")
                ->check(CLI::PositiveNumber);
            app.add_option("--curvature-weight", opt.curvature_weight,
                           "mesh-segment's --curvature-weight (default: auto)")
                ->check(CLI::NonNegativeNumber);
            app.add_option("--weight-scale", opt.weight_scale,
                           "auto curvature weight: B = this / K_ref (default 2)")
                ->check(CLI::PositiveNumber);
            app.add_option("--cut-capacity", capacity, "mesh-segment's --cut-capacity (cost)")
                ->check(CLI::IsMember({"length", "cost"}));
            app.add_option("--seeds", seeds, "mesh-segment's --seeds (path)")
                ->check(CLI::IsMember({"path", "height"}));
            app.add_option("--lobes", tweaks.lobes, "Cusps (waves) around (default 20 / 16)")
                ->check(CLI::Range(1, 1000));
            app.add_option("--amplitude", tweaks.amplitude, "Cusp height, mm (default 2 / 0.8)")
                ->check(CLI::NonNegativeNumber);
            app.add_option("--depth", tweaks.depth, "Crevice depth, mm (default 1 / 3)")
                ->check(CLI::NonNegativeNumber);
            app.add_option("--width", tweaks.width, "Crevice half-width, mm (default 0.6 / 0.35)")
                ->check(CLI::PositiveNumber);
            app.add_option("--contact-level", tweaks.contact_level,
                           "Crevice depth in the contact zones, fraction (default 0.15 / 0.1)")
                ->check(CLI::Range(0.0, 1.0));
            app.add_option("--apex-ratio", tweaks.apex_ratio,
                           "teeth: radius at the root ends, fraction (default 0.35)")
                ->check(CLI::Range(0.01, 1.0));
            app.add_option("--write", prefix,
                           "Write PREFIX.ply, PREFIX.points, PREFIX.truth, PREFIX.interface")
                ->type_name("PREFIX");
        },
        [&](cli::Context& ctx) {
            Case c = make_case(surface, faces, seed, n_control, tweaks);
            scale_case(c, scale);
            if (!prefix.empty())
                write_case(c, prefix);
            opt.closed = c.closed;
            opt.labels.capacity =
                capacity == "cost" ? mesh::CutCapacity::Cost : mesh::CutCapacity::Length;
            opt.labels.seeds =
                seeds == "height" ? mesh::SeedMode::Height : mesh::SeedMode::PathLevels;
            std::vector<mesh::Vec3d> control(c.control.begin(), c.control.end());
            const MeshSegmentResult res = segment_mesh(c.mesh, control, opt, &ctx.log);
            std::vector<synth::P3> path(res.path_points.begin(), res.path_points.end());
            const auto ev = mesh::evaluate_segmentation(
                c.mesh, res.part, c.truth, path, c.interface, near * scale, res.mean_edge_length);
            io::Json& R = ctx.report["evaluation"];
            std::string out = "surface " + surface + "\n";
            R["surface"] = surface;
            auto figure = [&](const char* name, double v) {
                R[name] = v;
                out += std::string(name) + " ";
                io::append_number(out, v);
                out += "\n";
            };
            figure("faces", static_cast<double>(c.mesh.faces.size()));
            figure("mean_edge_length", res.mean_edge_length);
            figure("curvature_weight", res.curvature_weight);
            figure("curvature_reference", res.curvature_reference);
            figure("area_right", ev.right_fraction());
            figure("near_faces", static_cast<double>(ev.near_faces));
            figure("near_area_right", ev.near_right_fraction());
            figure("path_deviation", ev.path_deviation);
            figure("path_deviation_edges", ev.path_deviation_edges);
            figure("regions_max_flow", static_cast<double>(res.labels.graph_cut));
            const auto plane = mesh::best_plane_cut(c.mesh, c.truth, opt.up, c.interface,
                                                    near * scale, res.mean_edge_length);
            figure("plane_cut_area_right", plane.ev.right_fraction());
            figure("plane_cut_near_area_right", plane.ev.near_right_fraction());
            ctx.report["segment"] = res.report;
            ctx.output().write(out);
        });
}
