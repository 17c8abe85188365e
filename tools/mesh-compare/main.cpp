// mesh-compare: distances between two meshes (or a mesh and a point set) for regression tests.
#include "scanpath/cli/phase_progress.hpp"
#include "scanpath/cli/tool_main.hpp"
#include "scanpath/core/errors.hpp"
#include "scanpath/io/format_number.hpp"
#include "scanpath/stages/mesh_compare.hpp"

#include <stdexcept>

int main(int argc, char** argv) {
    using namespace scanpath;
    std::string a_path, b_path, metric = "hausdorff";
    double tolerance = -1;
    bool json = false;
    MeshCompareOptions opt;
    cli::ToolInfo info;
    info.name = "mesh-compare";
    info.purpose = "Distances between two meshes, or a mesh and a point set: RMS, max, one-sided "
                   "and symmetric Hausdorff, vertical error";
    info.example = "mesh-compare result.ply reference.off --tolerance 0.01 --metric hausdorff";
    info.memory = cli::Memory::WholeInput;
    info.default_input = false;
    info.notes =
        "A and B: PLY (ours or binary), OFF, OBJ, STL (by extension), a path stream or an x y z\n"
        "point file (its points). '-' reads a PLY mesh stream from stdin.\n"
        "Samples of a mesh are the vertices used by its faces (plus --face-samples K points per\n"
        "face); of a point set, its points. A to B: exact distance from each sample of A to\n"
        "B's triangles (AABB tree), or to B's nearest point when B has no faces. B to A is\n"
        "computed when A is a mesh (or both are point sets); Hausdorff is then symmetric.\n"
        "Vertical: z_A - z_B(x, y) where (x, y) lies in B's projection (B a height field).\n"
        "--tolerance T: exit status 1 (after printing) when --metric exceeds T.\n"
        "OpenMesh reads OFF/OBJ/STL coordinates as float32 (about 7 significant digits).";
    return cli::tool_main(
        argc, argv, info,
        [&](CLI::App& app, cli::CommonOptions&) {
            app.add_option("a", a_path, "Mesh or point set A (the one tested)")
                ->required()
                ->type_name("A");
            app.add_option("b", b_path, "Mesh or point set B (the reference)")
                ->required()
                ->type_name("B");
            app.add_option("--tolerance", tolerance,
                           "Exit 1 when the --metric value exceeds T (input units)")
                ->check(CLI::NonNegativeNumber);
            app.add_option("--metric", metric,
                           "Value tested against --tolerance: hausdorff (default; symmetric "
                           "when possible), a-to-b, b-to-a, rms, mean, vertical-max, "
                           "vertical-rms")
                ->check(CLI::IsMember({"hausdorff", "a-to-b", "b-to-a", "rms", "mean",
                                       "vertical-max", "vertical-rms"}));
            app.add_option("--face-samples", opt.face_samples,
                           "Extra sample points per face of a mesh (default 0: vertices only)")
                ->check(CLI::Range(0, 1000));
            app.add_option("--beyond", opt.beyond,
                           "Also the area of A farther than D from B, and of B farther than D "
                           "from A (input units; sampled at --area-samples points per face)")
                ->check(CLI::PositiveNumber);
            app.add_option("--area-samples", opt.area_samples,
                           "Points per face for --beyond (default 16)")
                ->check(CLI::Range(1, 1000));
            app.add_flag("--json", json, "Print the figures as JSON instead of text");
        },
        [&](cli::Context& ctx) {
            if (a_path == "-" && b_path == "-")
                throw UsageError("A and B cannot both be stdin");
            const MeshData a = read_geometry(a_path);
            const MeshData b = read_geometry(b_path);
            ctx.log.info("A: {} vertices, {} faces; B: {} vertices, {} faces", a.vertices.size(),
                         a.faces.size(), b.vertices.size(), b.faces.size());
            if (a.vertices.empty())
                throw InputError(a_path, 0, "no points");
            if (b.vertices.empty())
                throw InputError(b_path, 0, "no points");
            cli::PhaseProgress progress(ctx.progress_enabled(), "mesh-compare");
            MeshCompareOptions run_opt = opt; // with the display, which lives here only
            run_opt.progress = progress.callback();
            const auto r = compare_meshes(a, b, run_opt);
            const double value = compare_metric(r, metric);
            io::Json j = mesh_compare_json(r);
            std::string text = mesh_compare_text(r);
            const bool exceeded = tolerance >= 0 && value > tolerance;
            if (tolerance >= 0) {
                j["tolerance"] = tolerance;
                j["metric"] = metric;
                j["value"] = value;
                j["pass"] = !exceeded;
                text += "tolerance: " + metric + " " + io::format_number(value) +
                        (exceeded ? " > " : " <= ") + io::format_number(tolerance) +
                        (exceeded ? " FAIL\n" : " ok\n");
            }
            ctx.report["compare"] = j;
            ctx.output().write(json ? j.dump() + "\n" : text);
            if (exceeded) {
                ctx.output().commit();
                throw std::runtime_error(metric + " " + io::format_number(value) +
                                         " exceeds --tolerance " + io::format_number(tolerance));
            }
        });
}
