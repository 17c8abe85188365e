// scan-plot: SVG pictures of path streams and meshes (top, profile and shaded views).
#include "scanpath/cli/tool_main.hpp"
#include "scanpath/core/errors.hpp"
#include "scanpath/core/frame.hpp"
#include "scanpath/io/format_number.hpp"
#include "scanpath/io/path_stream.hpp"
#include "scanpath/io/ply.hpp"
#include "scanpath/mesh/openmesh_io.hpp"
#include "scanpath/plot/views.hpp"

#include <memory>

namespace {

using namespace scanpath;
using namespace scanpath::plot;

bool parse_range(const std::string& s, long long& a, long long& b) {
    const auto sep = s.find_first_of(":-", 1);
    if (sep == std::string::npos)
        return io::parse_int(s, a) && (b = a, a >= 0);
    return io::parse_int(s.substr(0, sep), a) && io::parse_int(s.substr(sep + 1), b) && a >= 0 &&
           b >= a;
}

// A scanner-frame stream (header frame=...) in world coordinates: the points mapped back and
// the frame statistics dropped (SPEC §9). Nothing for a stream in x-y.
void to_world(StreamHeader& h, std::vector<Path>& paths) {
    const scanpath::Frame f = scanpath::Frame::read(h);
    if (f.identity())
        return;
    for (auto& p : paths)
        scanpath::to_world(f, p.points);
    scanpath::Frame{}.write(h);
}

void to_world(MeshData& m) {
    scanpath::to_world(scanpath::Frame::read(m.header), m.vertices);
    scanpath::Frame{}.write(m.header);
}

} // namespace

int main(int argc, char** argv) {
    std::string view, mesh_path, raw_path, paths_sel, frame_view = "scan";
    long long path_id = -1;
    ScanPlotOptions opt;
    cli::ToolInfo info;
    info.name = "scan-plot";
    info.purpose = "Draw a path stream or a mesh as SVG: top view (paths, ∞-parts, features, "
                   "mesh), profile of paths with valuations, shaded mesh";
    info.example = "bend-detect --all-valuations filtered.txt | scan-plot --view profile "
                   "--path 12 --raw split.txt -o profile.svg";
    info.memory = cli::Memory::WholeInput;
    info.notes =
        "Views:\n"
        "  top      (default for a path stream) x-y at equal scale: one colour per path,\n"
        "           ∞-parts grey, feature points red (upper) / blue (lower); --mesh FILE adds\n"
        "           the mesh (untagged edges light grey, path edges grey, feature edges\n"
        "           red/blue, boundary black). Axes in data units and a scale bar.\n"
        "  profile  z over projected arc length for --path N or --paths A:B (ids from path=,\n"
        "           else the order). --raw FILE draws a second stream (e.g. before filtering)\n"
        "           in grey. Columns av cv uv nv (bend-detect --all-valuations) add a panel\n"
        "           with the valuations and the --threshold line.\n"
        "  shaded   (default for a mesh) the mesh from above, --shading height|lambert|both.\n"
        "           Up to --max-triangles faces are polygons; bigger meshes are rasterised\n"
        "           into --cell px cells (the file size follows the picture, not the mesh).\n"
        "Input: a path stream, or a mesh (our PLY; OFF/OBJ/STL/binary PLY by file name).\n"
        "The SVG is deterministic (same input, same bytes) and valid XML.";
    return cli::tool_main(
        argc, argv, info,
        [&](CLI::App& app, cli::CommonOptions&) {
            app.add_option("--view", view,
                           "top | profile | shaded (default: top for paths, "
                           "shaded for a mesh)")
                ->check(CLI::IsMember({"top", "profile", "shaded"}));
            app.add_option("--mesh", mesh_path, "Top view: draw this mesh under the paths")
                ->type_name("FILE");
            app.add_option("--raw", raw_path,
                           "Profile view: a second path stream drawn in grey (raw data)")
                ->type_name("FILE");
            app.add_option("--path", path_id, "Profile view: the path with this id")
                ->check(CLI::NonNegativeNumber);
            app.add_option("--paths", paths_sel, "Profile view: ids A:B (inclusive), side by side")
                ->type_name("A:B");
            app.add_option("--threshold", opt.threshold,
                           "Profile view: nv selection threshold line (default 0.5)")
                ->check(CLI::Range(0.0, 1.0));
            app.add_option("--shading", opt.shading, "Shaded view: height | lambert | both")
                ->check(CLI::IsMember({"height", "lambert", "both"}));
            app.add_option("--cell", opt.cell, "Shaded view: raster cell size, px (default 2)")
                ->check(CLI::Range(0.5, 50.0));
            app.add_option("--max-triangles", opt.max_triangles,
                           "Shaded view: draw polygons up to this many faces (default 20000)");
            app.add_option("--width", opt.width, "Page width, px (default 900)")
                ->check(CLI::Range(200.0, 20000.0));
            app.add_option("--max-height", opt.max_height,
                           "Page height limit of the x-y views, px (default 900)")
                ->check(CLI::Range(200.0, 20000.0));
            app.add_option("--title", opt.title, "Title text");
            app.add_option("--frame", frame_view,
                           "Coordinates to draw a scanner-frame stream in (header frame=...): "
                           "scan (default: the footprint u v and height h the stages work in) "
                           "or world (x y z)")
                ->check(CLI::IsMember({"scan", "world"}));
        },
        [&](cli::Context& ctx) {
            const std::string& in_name = ctx.common.input;
            // Input kind: a mesh by file extension or a "ply" first line; else a path stream.
            bool is_mesh = in_name != "-" && !mesh::mesh_format_from_name(in_name).empty();
            io::LineReader* reader = nullptr;
            if (!is_mesh) {
                reader = &ctx.input();
                std::string_view first;
                if (reader->next(first)) {
                    is_mesh = first == "ply";
                    reader->unread();
                }
            }
            if (view.empty())
                view = is_mesh ? "shaded" : "top";
            std::optional<std::string> stream_units;
            std::vector<Path> paths;
            StreamHeader header;
            MeshData mesh;
            if (is_mesh) {
                mesh = reader ? io::read_ply(*reader) : mesh::read_mesh_any(in_name);
                stream_units = mesh.header.stat("units");
            } else {
                io::PathReader pr(*reader);
                header = pr.header();
                paths = pr.read_all();
                stream_units = header.stat("units");
            }
            opt.units = ctx.units(stream_units);
            if (frame_view == "world") {
                to_world(header, paths);
                to_world(mesh);
            } else if (!scanpath::Frame::read(is_mesh ? mesh.header : header).identity()) {
                opt.axis_names = {"u", "v", "h"}; // footprint and height in the scanner frame
            }
            std::string svg;
            if (view == "shaded") {
                if (!is_mesh)
                    throw UsageError("--view shaded needs a mesh as input");
                svg = plot_shaded(mesh, opt);
            } else if (view == "top") {
                std::unique_ptr<MeshData> overlay;
                if (!mesh_path.empty()) {
                    overlay = std::make_unique<MeshData>(mesh::read_mesh_any(mesh_path));
                    if (frame_view == "world")
                        to_world(*overlay);
                }
                if (is_mesh) { // a mesh alone: its edges
                    svg = plot_top({}, header, &mesh, opt);
                } else {
                    svg = plot_top(paths, header, overlay.get(), opt);
                }
            } else {
                if (is_mesh)
                    throw UsageError("--view profile needs a path stream as input");
                if (!paths_sel.empty()) {
                    if (!parse_range(paths_sel, opt.path_from, opt.path_to))
                        throw UsageError("--paths: expected A:B with 0 <= A <= B, got '" +
                                         paths_sel + "'");
                } else if (path_id >= 0) {
                    opt.path_from = opt.path_to = path_id;
                }
                std::vector<Path> raw;
                StreamHeader raw_header;
                if (!raw_path.empty()) {
                    io::LineReader rin(raw_path);
                    io::PathReader rr(rin);
                    raw_header = rr.header();
                    raw = rr.read_all();
                }
                svg = plot_profile(paths, header, raw_path.empty() ? nullptr : &raw,
                                   raw_path.empty() ? nullptr : &raw_header, opt);
            }
            ctx.report["view"] = view;
            ctx.report["bytes"] = static_cast<unsigned long long>(svg.size());
            ctx.output().write(svg);
        });
}
