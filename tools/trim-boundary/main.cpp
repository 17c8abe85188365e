// trim-boundary: remove the triangles outside the object and extract its boundary (SPEC §7).
#include "scanpath/cli/tool_main.hpp"
#include "scanpath/core/errors.hpp"
#include "scanpath/io/path_stream.hpp"
#include "scanpath/io/ply.hpp"
#include "scanpath/mesh/openmesh_io.hpp"
#include "scanpath/stages/trim_boundary.hpp"

int main(int argc, char** argv) {
    using namespace scanpath;
    TrimOptions opt;
    std::string format = "ply", boundary;
    bool no_inf = false, no_fill = false, no_half_way = false;
    cli::ToolInfo info;
    info.name = "trim-boundary";
    info.purpose = "Remove the triangles outside the object (at ∞-points and ∞-edges) and "
                   "extract the boundary";
    info.example = "scanpath-split scan.xyz --plate auto | tds-reduce | path-filter | "
                   "bend-detect | path-triangulate | feature-graph | trim-boundary "
                   "--boundary outline.txt -o part.ply";
    info.memory = cli::Memory::WholeInput;
    info.notes =
        "Method (SPEC §7, Alberts 2004 §7): every triangle with an ∞-point (a point off the\n"
        "object, z <= z_plate) or an ∞-edge is removed; the edges of the remaining mesh that\n"
        "bordered a removed triangle, plus the convex-hull edges that remain, are the boundary.\n"
        "Since ∞-paths are edges of the path-adaptive triangulation, kept triangles stay inside\n"
        "the object except across ∞-runs shortened to one ∞-edge (bridge peeling). Without "
        "∞-points nothing is removed unless --max-edge K asks for\n"
        "the heuristic Alberts compares against: remove triangles with an edge longer than\n"
        "K x phi (x-y length; phi, the mean point spacing, from the header). --no-inf applies\n"
        "that heuristic alone, to compare both on the same mesh.\n"
        "Notch filling (beyond Alberts, on by default, --no-fill): removing every triangle at an\n"
        "∞-point leaves a staircase where a path's last surface point was joined to the next\n"
        "path through that path's ∞-point. A boundary corner u-v-w turning away from the mesh\n"
        "is filled with the triangle u-w-v when u-w is at most --fill-factor (2) path spacings\n"
        "long and no vertex at all (surface or ∞) lies in it: no ∞ evidence, so the notch is\n"
        "taken as object. Repeated until nothing changes.\n"
        "Bridge peeling (beyond Alberts, with the ∞ rule, on by default): an ∞-path reaches the\n"
        "triangulation as one ∞-edge between its end points, so on noisy data surface points at\n"
        "both ends of an ∞-run (the walls of a hole) can form a sliver across the whole ∞ region\n"
        "that touches neither an ∞-point nor an ∞-edge. A kept face is removed when a free edge\n"
        "of it borders a removed face and is longer than 2 x its longest path edge\n"
        "+ --span-factor (4) path spacings; repeated until none is left. --span-factor 0 = off.\n"
        "Half-way boundary (beyond Alberts, with the ∞ rule, on by default, --no-half-way): the\n"
        "true outline lies between a surface point and its ∞ neighbours, so a removed face with\n"
        "both kinds of vertices (surface-∞ edges at most --half-way-factor (2) path spacings)\n"
        "is split at the midpoints of those edges and its surface side kept; the midpoints are\n"
        "new vertices (steiner flag, z halfway). Faces with a surface-∞ edge steeper than\n"
        "--half-way-slope (3) are not split: on a steep wall the halfway z is a guess off by up\n"
        "to half the wall. Without it the boundary runs through the last\n"
        "surface points, always inside the outline.\n"
        "Output: the kept triangles; vertices no kept triangle uses are dropped (the others\n"
        "keep their order); boundary edges are tagged 'boundary' (kind 4) in the PLY edge\n"
        "element unless they are feature edges. --format off|obj|stl writes geometry only:\n"
        "to a file -o FILE through OpenMesh (STL binary), to stdout as ASCII (STL too).\n"
        "--boundary FILE writes the boundary loops as a path stream: one closed path per loop\n"
        "(first point repeated, attribute closed=1), the object on the left (outer loops\n"
        "counter-clockwise, holes clockwise).";
    return cli::tool_main(
        argc, argv, info,
        [&](CLI::App& app, cli::CommonOptions&) {
            app.add_option("--format", format, "Output format: ply (mesh stream), off, obj, stl")
                ->check(CLI::IsMember({"ply", "off", "obj", "stl"}));
            app.add_option("--boundary", boundary,
                           "Write the boundary loops to FILE as a path stream");
            app.add_option("--max-edge", opt.max_edge,
                           "Also remove triangles with an edge longer than K x phi (K > 0)")
                ->check(CLI::PositiveNumber);
            app.add_option("--phi", opt.phi,
                           "Mean point spacing for --max-edge, input units (default: header "
                           "stat phi)")
                ->check(CLI::PositiveNumber);
            app.add_flag("--no-half-way", no_half_way,
                         "Keep boundary faces whole: the boundary runs through the last surface "
                         "points");
            app.add_option("--half-way-slope", opt.half_way_slope,
                           "Half-way split: only where the surface-∞ edges are at most this "
                           "steep (|dz| / x-y length; default 3; 0 = any slope)")
                ->check(CLI::NonNegativeNumber);
            app.add_option("--half-way-factor", opt.half_way_factor,
                           "Half-way split: longest surface-∞ edge in path spacings (default 2)")
                ->check(CLI::PositiveNumber);
            app.add_flag("--no-fill", no_fill,
                         "Do not fill boundary notches (Alberts' rule exactly)");
            app.add_option("--fill-factor", opt.fill_factor,
                           "Notch filling: longest new edge in path spacings (default 2)")
                ->check(CLI::PositiveNumber);
            app.add_option("--span-factor", opt.span_factor,
                           "Peel faces bridging an ∞ region: a free edge next to a removed face "
                           "longer than 2 x the face's longest path edge + F path spacings "
                           "(default 4; 0 = off)")
                ->check(CLI::NonNegativeNumber);
            app.add_flag("--no-inf", no_inf,
                         "Ignore ∞-points and ∞-edges (use with --max-edge to compare)");
        },
        [&](cli::Context& ctx) {
            opt.use_inf = !no_inf;
            opt.fill = !no_fill;
            opt.half_way = !no_half_way;
            if (no_inf && !(opt.max_edge > 0))
                throw UsageError("--no-inf without --max-edge would trim nothing");
            const MeshFormat f = parse_mesh_format(format);
            MeshData in = io::read_ply(ctx.input());
            TrimResult res = run_trim_boundary(in, opt, ctx.report["trim_boundary"], &ctx.log);
            // The boundary file name is I/O, not processing: keep it out of the history so the
            // same options give the same bytes whatever the file is called.
            std::string hist = ctx.history;
            if (auto k = hist.find(" --boundary="); k != std::string::npos) {
                const auto e = hist.find(' ', k + 1);
                hist.replace(k, (e == std::string::npos ? hist.size() : e) - k, " --boundary");
            }
            res.mesh.header.history.push_back(hist);
            if (!boundary.empty()) {
                io::Output bout(boundary);
                StreamHeader h = res.mesh.header;
                h.kind = "paths";
                h.columns = {"x", "y", "z"};
                io::PathWriter w(bout, h);
                for (const auto& p : res.boundary)
                    w.write(p);
                w.finish();
                bout.commit();
            }
            if (f != MeshFormat::Ply && ctx.common.output != "-" && !ctx.common.output.empty())
                mesh::write_mesh_as(res.mesh, ctx.common.output, format); // OpenMesh writers
            else
                write_mesh_format(ctx.output(), res.mesh, f);
        });
}
