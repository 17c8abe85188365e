// eval-mesh: compare a reconstructed mesh with a synthetic scan's ground truth — the
// acceptance figures of issue 6 (crease coverage, boundary error, vertical RMS).
#include "scanpath/cli/tool_main.hpp"
#include "scanpath/core/errors.hpp"
#include "scanpath/features/editable_triangulation.hpp"
#include "scanpath/features/mesh_accuracy.hpp"
#include "scanpath/io/format_number.hpp"
#include "scanpath/io/ply.hpp"
#include "scanpath/synth/synth.hpp"
#include "scanpath/synth/truth_io.hpp"
#include "scanpath/trim/boundary.hpp"

#include <cmath>

namespace {

// One "key value" line of the figures, also put into the --report JSON under "eval".
void put_figure(std::string& out, scanpath::io::Json& report, const char* k, double v) {
    out += k;
    out += ' ';
    scanpath::io::append_number(out, v);
    out += '\n';
    report["eval"][k] = v;
}

// The mesh's size and its crease cover, the first figures of both modes.
void put_crease_figures(std::string& out, scanpath::io::Json& report, const scanpath::MeshData& m,
                        const scanpath::features::CreaseCoverage& cc) {
    put_figure(out, report, "vertices", static_cast<double>(m.vertices.size()));
    put_figure(out, report, "faces", static_cast<double>(m.faces.size()));
    put_figure(out, report, "crease_coverage", cc.fraction);
    put_figure(out, report, "crease_length", cc.length);
    put_figure(out, report, "crease_covered", cc.covered);
    put_figure(out, report, "sharp_edges", static_cast<double>(cc.sharp_edges));
}

// A scanner-scene truth (scan-generate --scene; header key scanner=) has no height field and
// no plate: only the aligned cover of its visible creases (--creases) is measured.
void scene_crease_cover(scanpath::cli::Context& ctx, const scanpath::synth::Truth& truth,
                        const std::string& creases_file, double radius) {
    using namespace scanpath;
    if (creases_file.empty()) {
        throw UsageError("a scanner-scene truth needs --creases FILE (scan-generate --scene "
                         "--truth PREFIX writes PREFIX.creases)");
    }
    double spacing = 0;
    const auto ls = truth.header.find("line_spacing");
    if (ls == truth.header.end() || !io::parse_double(ls->second, spacing) || !(spacing > 0)) {
        throw InputError("truth", 1, "truth header lacks a positive line_spacing");
    }
    std::vector<features::TruthCurve> creases;
    for (const auto& c : synth::read_curves(creases_file)) {
        creases.push_back({c.kind, c.closed, c.pts, c.label});
    }
    const MeshData m = io::read_ply(ctx.input());
    features::CreaseCoverageOptions copt;
    copt.radius = radius > 0 ? radius : spacing / 2;
    const auto cc = features::crease_coverage(m, creases, copt);
    const auto obj = truth.header.find("object");
    std::string out = "# eval-mesh: scene " +
                      (obj == truth.header.end() ? std::string("?") : obj->second) +
                      ", path spacing ";
    io::append_number(out, spacing);
    out += '\n';
    put_crease_figures(out, ctx.report, m, cc);
    ctx.output().write(out);
}

} // namespace

int main(int argc, char** argv) {
    using namespace scanpath;
    std::string truth_file, creases_file, outline_file, write_mesh;
    bool delaunay = false, trim_inf = false, include_foot = false, per_curve = false;
    double trim_max_edge = 0, phi = 0, spacing = 0, radius = 0;
    cli::ToolInfo info;
    info.name = "eval-mesh";
    info.purpose = "Measure a mesh against a synthetic scan's ground truth: crease coverage, "
                   "boundary error, vertical RMS";
    info.example = "scan-generate --object roof --strategy oblique --points 50000 -o s.xyz "
                   "--truth s && scan2mesh s.xyz -o m.ply && eval-mesh m.ply --truth s.truth";
    info.memory = cli::Memory::WholeInput;
    info.notes =
        "Figures (stdout, one 'name value' per line; also in --report):\n"
        "  crease_coverage   fraction of the true crease length within --radius (default half\n"
        "                    the path spacing) of a mesh edge that runs along the crease (20°)\n"
        "                    and is sharp (dihedral > 20°). Creases on the plate level (wall\n"
        "                    feet: they are the outline) are left out unless --include-foot.\n"
        "  boundary_*        mesh boundary against the true outline (x-y): mean and max\n"
        "                    distance; outside_*: mesh area off the footprint, the part farther\n"
        "                    than one path spacing, and the largest distance of such area.\n"
        "  vertical_rms      RMS of z(face centroid) - height(centroid) over faces whose\n"
        "                    centroid is on the footprint (vertical_rms_all: all faces).\n"
        "The truth file (scan-generate --truth PREFIX writes PREFIX.truth) names the object; its\n"
        "geometry, creases and outline are regenerated (or read from --creases/--outline).\n"
        "A scanner-scene truth (scan-generate --scene, header key scanner=) needs --creases\n"
        "and gives the crease figures only (scripts/eval-tls measures the rest).\n"
        "Baselines on the same points: --delaunay re-flips the mesh to the plain Delaunay\n"
        "triangulation of its vertices (give it path-triangulate's output), --trim-max-edge K\n"
        "then removes triangles with an edge longer than K x phi (the naive trim), --trim-inf\n"
        "removes triangles at ∞-points/∞-edges; --write-mesh FILE writes what was measured.";
    return cli::tool_main(
        argc, argv, info,
        [&](CLI::App& app, cli::CommonOptions&) {
            app.add_option("--truth", truth_file, "The scan's .truth file (scan-generate --truth)")
                ->required();
            app.add_option("--creases", creases_file, "Crease curves file (default: regenerate)");
            app.add_option("--outline", outline_file, "Outline curves file (default: regenerate)");
            app.add_option("--path-spacing", spacing,
                           "Path spacing, input units (default: the truth's line_spacing)")
                ->check(CLI::PositiveNumber);
            app.add_option("--radius", radius,
                           "Crease coverage radius, input units (default: half the path spacing)")
                ->check(CLI::PositiveNumber);
            app.add_flag("--include-foot", include_foot, "Count creases on the plate level too");
            app.add_flag("--per-curve", per_curve, "Also print the coverage of each crease curve");
            app.add_flag("--delaunay", delaunay,
                         "Measure the plain Delaunay triangulation of the mesh's vertices");
            app.add_flag("--trim-inf", trim_inf, "Remove triangles at ∞-points/∞-edges first");
            app.add_option("--trim-max-edge", trim_max_edge,
                           "Remove triangles with an edge longer than K x phi first")
                ->check(CLI::PositiveNumber);
            app.add_option("--phi", phi, "phi for --trim-max-edge (default: header stat phi)")
                ->check(CLI::PositiveNumber);
            app.add_option("--write-mesh", write_mesh, "Write the measured mesh (PLY) to FILE");
        },
        [&](cli::Context& ctx) {
            const synth::Truth truth = synth::read_truth(truth_file);
            if (truth.header.count("scanner") > 0) {
                scene_crease_cover(ctx, truth, creases_file, radius);
                return;
            }
            auto hv = [&](const char* k) -> std::string {
                auto it = truth.header.find(k);
                if (it == truth.header.end())
                    throw InputError(truth_file, 1, std::string("truth header lacks ") + k);
                return it->second;
            };
            const std::string units = truth.header.count("units") ? hv("units") : "mm";
            const double mpu = cli::mm_per_unit(units);
            double line_spacing = 0;
            io::parse_double(hv("line_spacing"), line_spacing);
            synth::ScanSpec spec;
            spec.object = synth::parse_object(hv("object"));
            spec.target_points = 2000; // geometry only: the object does not depend on it
            const synth::Scan geo = synth::generate_scan(spec);
            // Regenerated curves are in mm; curve files in the scan's units already.
            auto to_curves = [&](const std::vector<synth::Curve>& cs, bool creases, double scale) {
                std::vector<features::TruthCurve> out;
                for (const auto& c : cs) {
                    features::TruthCurve t;
                    t.kind = c.kind;
                    t.closed = c.closed;
                    t.label = c.label;
                    double zmax = -1e300;
                    for (const auto& p : c.pts) {
                        t.pts.push_back({p[0] / scale, p[1] / scale, p[2] / scale});
                        zmax = std::max(zmax, p[2] / scale);
                    }
                    if (creases && !include_foot && zmax <= geo.z_plate / mpu + 1e-9)
                        continue;
                    out.push_back(std::move(t));
                }
                return out;
            };
            const auto creases = creases_file.empty()
                                     ? to_curves(geo.creases, true, mpu)
                                     : to_curves(synth::read_curves(creases_file), true, 1.0);
            const auto outline = outline_file.empty()
                                     ? to_curves(geo.outline, false, mpu)
                                     : to_curves(synth::read_curves(outline_file), false, 1.0);
            auto height = [&](double x, double y) { return geo.height(x * mpu, y * mpu) / mpu; };
            auto on_object = [&](double x, double y) { return geo.on_object(x * mpu, y * mpu); };
            const double S = spacing > 0 ? spacing : line_spacing;
            if (!(S > 0))
                throw UsageError("no path spacing: the truth has no line_spacing; give "
                                 "--path-spacing");

            MeshData m = io::read_ply(ctx.input());
            if (delaunay) {
                features::EditableTriangulation t(m);
                t.make_delaunay(true);
                MeshData d = t.to_mesh();
                d.edges.clear();
                // keep the ∞-edges of the input that are still edges (for --trim-inf)
                features::EditableTriangulation chk(d);
                for (const auto& e : m.edges)
                    if (e.kind == EdgeKind::Inf && chk.has_edge(e.a, e.b))
                        d.edges.push_back(e);
                m = std::move(d);
            }
            if (trim_inf || trim_max_edge > 0) {
                double p = phi;
                if (trim_max_edge > 0 && !(p > 0)) {
                    auto s = m.header.stat_number("phi");
                    if (!s)
                        throw InputError(ctx.input().name(), 0,
                                         "--trim-max-edge needs phi: give --phi");
                    p = *s;
                }
                m = trim::keep_faces(
                    m,
                    trim::classify_faces(m, trim_inf, trim_max_edge > 0 ? trim_max_edge * p : 0));
            }
            if (!write_mesh.empty()) {
                io::Output o(write_mesh);
                io::write_ply(o, m);
                o.commit();
            }
            features::CreaseCoverageOptions copt;
            copt.radius = radius > 0 ? radius : S / 2;
            const auto cc = features::crease_coverage(m, creases, copt);
            const auto be = features::boundary_error(m, outline, on_object, S, S / 20);
            const auto ve = features::vertical_error(m, height, on_object);
            const auto va = features::vertical_error(m, height);

            std::string out;
            auto put = [&](const char* k, double v) { put_figure(out, ctx.report, k, v); };
            out += "# eval-mesh: object " + hv("object") + ", path spacing ";
            io::append_number(out, S);
            out += " " + units + "\n";
            put_crease_figures(out, ctx.report, m, cc);
            put("crease_missed_along_not_sharp", cc.along_not_sharp);
            put("crease_missed_sharp_not_along", cc.sharp_not_along);
            put("crease_missed_neither", cc.neither);
            put("boundary_loops", static_cast<double>(be.loops));
            put("boundary_mean_distance", be.mean_distance);
            put("boundary_max_distance", be.max_distance);
            put("mesh_area", be.area);
            put("outside_area", be.outside_area);
            put("outside_area_beyond_spacing", be.outside_beyond);
            put("outside_max_distance", be.outside_max);
            put("vertical_rms", ve.rms);
            put("vertical_rms_area", ve.rms_area);
            put("vertical_max", ve.max_abs);
            put("vertical_rms_all", va.rms);
            if (per_curve)
                for (std::size_t k = 0; k < creases.size(); ++k) {
                    out += "curve " +
                           (creases[k].label.empty() ? std::to_string(k) : creases[k].label) +
                           (creases[k].kind > 0 ? " upper " : " lower ");
                    io::append_number(
                        out, cc.curve_length[k] > 0 ? cc.curve_covered[k] / cc.curve_length[k] : 0);
                    out += " of ";
                    io::append_number(out, cc.curve_length[k]);
                    out += "\n";
                }
            ctx.output().write(out);
        });
}
