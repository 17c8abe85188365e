// mesh-segment: cut a mesh in two along a low-curvature path through a few picked points
// (SPEC §8, Le et al. [L]).
#include "scanpath/cli/tool_main.hpp"
#include "scanpath/core/errors.hpp"
#include "scanpath/io/format_number.hpp"
#include "scanpath/io/path_stream.hpp"
#include "scanpath/io/ply.hpp"
#include "scanpath/io/points_reader.hpp"
#include "scanpath/mesh/segment_io.hpp"
#include "scanpath/stages/mesh_segment.hpp"

#include <cmath>
#include <memory>

namespace {

scanpath::mesh::Vec3d parse_vec(const std::string& s, const char* opt) {
    scanpath::mesh::Vec3d v{};
    std::size_t pos = 0;
    for (int k = 0; k < 3; ++k) {
        const std::size_t c = s.find(',', pos);
        if ((k < 2) != (c != std::string::npos))
            throw scanpath::UsageError(std::string(opt) + ": expected X,Y,Z, got '" + s + "'");
        const std::string tok = s.substr(pos, k < 2 ? c - pos : std::string::npos);
        if (!scanpath::io::parse_double(tok, v[static_cast<std::size_t>(k)]) ||
            !std::isfinite(v[static_cast<std::size_t>(k)]))
            throw scanpath::UsageError(std::string(opt) + ": expected X,Y,Z, got '" + s + "'");
        pos = c + 1;
    }
    return v;
}

// --curvature-weight: "auto" (-1) or a number >= 0.
double parse_weight(const std::string& s) {
    if (s == "auto")
        return -1;
    double w = 0;
    if (!scanpath::io::parse_double(s, w) || !std::isfinite(w) || w < 0)
        throw scanpath::UsageError("--curvature-weight: expected auto or a number >= 0, got '" + s +
                                   "'");
    return w;
}

} // namespace

int main(int argc, char** argv) {
    using namespace scanpath;
    MeshSegmentOptions opt;
    std::string points_file, up = "0,0,1", cut_path_file, capacity = "cost", weight = "auto",
                             seeds = "path";
    std::vector<std::string> split;
    double top_above = std::nan(""), bottom_below = std::nan("");
    bool no_partition = false, read_only = false;
    cli::ToolInfo info;
    info.name = "mesh-segment";
    info.purpose = "Cut a mesh in two along a low-curvature path through a few picked points";
    info.example = "mesh-segment jaws.ply --points picks.xyz --closed -o labelled.ply "
                   "--cut-path cut.txt --report seg.json";
    info.memory = cli::Memory::WholeInput;
    info.notes =
        "Method (SPEC §8, Le et al. 2009): directional curvature K per vertex (K<0 concave,\n"
        "K>0 convex, seen along --up); control points snap to the nearest vertex; consecutive\n"
        "points are joined by the cheapest path on the even edge partition (each edge cut into\n"
        "floor(L/d_min) equal intervals, at least one; two interval ends are joined when they\n"
        "share a triangle) with arc cost |pq| (c(K_p) + c(K_q)), c(K) = exp(B K), B =\n"
        "--curvature-weight (auto: from the mesh's curvature distribution). Triangles the path\n"
        "crosses and edges it follows block the dual graph; what stays connected between the\n"
        "top seeds (the highest --top-fraction of the height range along --up, or above the\n"
        "path's height range, --seeds) and the bottom seeds is cut by max-flow/min-cut\n"
        "(Boykov-Kolmogorov) with capacity = edge length x mean c(K) (--cut-capacity). A\n"
        "crossed triangle goes to the side with more of its area. -v and --report say which\n"
        "weight, seeds and capacity were used (docs/mesh-segment.md: the defaults measured on\n"
        "generated jaws and teeth, segment-eval). Output: the mesh as our ASCII PLY with a\n"
        "face property 'part' (1 upper, 2 lower), or with --split the two parts; --cut-path\n"
        "writes the path as a path stream. Input: our PLY (also from stdin) or, through\n"
        "OpenMesh, binary PLY, OFF, OBJ, STL. Holes, several components and non-manifold edges\n"
        "are fine; control points on different components are an error.";
    return cli::tool_main(
        argc, argv, info,
        [&](CLI::App& app, cli::CommonOptions&) {
            app.add_option("--points", points_file,
                           "Control points, one 'x y z' row each, in path order (required)")
                ->required()
                ->type_name("FILE");
            app.add_flag("--closed", opt.closed,
                         "The path returns from the last point to the first");
            app.add_option("--up", up, "Up vector X,Y,Z (default 0,0,1)")->type_name("X,Y,Z");
            app.add_option("--min-interval", opt.min_interval,
                           "Even edge partition: shortest interval d_min, input units "
                           "(default: mean edge length / 3)")
                ->check(CLI::PositiveNumber);
            app.add_flag("--no-edge-partition", no_partition,
                         "Plain vertex-to-vertex Dijkstra (no interval points)");
            app.add_option("--curvature-weight", weight,
                           "B in the cost map c(K) = exp(B K), per radian, or auto (default): "
                           "2 / K_ref, K_ref the 0.9 quantile of |K| by vertex area (the same "
                           "cut when the mesh is remeshed or scaled)");
            app.add_option("--top-fraction", opt.labels.top_fraction,
                           "Top seeds: faces in the highest fraction of the height range "
                           "(default 0.1)")
                ->check(CLI::Range(0.0, 1.0));
            app.add_option("--bottom-fraction", opt.labels.bottom_fraction,
                           "Bottom seeds: faces in the lowest fraction (default 0.1)")
                ->check(CLI::Range(0.0, 1.0));
            app.add_option("--top-above", top_above,
                           "Top seeds: faces whose centroid height along the unit up vector is "
                           ">= H (input units; overrides --top-fraction)");
            app.add_option("--bottom-below", bottom_below,
                           "Bottom seeds: centroid height <= H (overrides --bottom-fraction)");
            app.add_option("--cut-capacity", capacity,
                           "Graph cut capacity of a mesh edge: cost (length x mean c(K), "
                           "default: the cut follows crevices) or length (SPEC)")
                ->check(CLI::IsMember({"length", "cost"}));
            app.add_option("--seeds", seeds,
                           "Graph cut seed levels: path (default: the fractions' levels pulled "
                           "in to the cut path's height range + 2 mean edge lengths) or height "
                           "(the fractions only, SPEC)")
                ->check(CLI::IsMember({"path", "height"}));
            app.add_option("--split", split,
                           "Write the upper part to A and the lower part to B (our PLY)")
                ->expected(2)
                ->type_name("A B");
            app.add_option("--cut-path", cut_path_file, "Write the cut path as a path stream")
                ->type_name("FILE");
            app.add_flag("--read-only", read_only,
                         "Only read the mesh and the points, write nothing (benchmark baseline)");
        },
        [&](cli::Context& ctx) {
            opt.up = parse_vec(up, "--up");
            opt.edge_partition = !no_partition;
            if (!std::isnan(top_above))
                opt.labels.top_above = top_above;
            if (!std::isnan(bottom_below))
                opt.labels.bottom_below = bottom_below;
            opt.labels.capacity =
                capacity == "cost" ? mesh::CutCapacity::Cost : mesh::CutCapacity::Length;
            opt.labels.seeds =
                seeds == "height" ? mesh::SeedMode::Height : mesh::SeedMode::PathLevels;
            opt.curvature_weight = parse_weight(weight);
            std::vector<mesh::Vec3d> control;
            {
                io::LineReader pin(points_file);
                for (const auto& p : io::read_points(pin, io::PointsReadOptions{}).points)
                    control.push_back({p[0], p[1], p[2]});
            }
            // too few points in the file is bad data (exit 1), not a usage error
            if (control.size() < (opt.closed ? 3u : 2u))
                throw InputError(points_file, 0,
                                 "need at least " + std::string(opt.closed ? "3" : "2") +
                                     " control points, found " + std::to_string(control.size()));
            auto read = mesh::read_segment_mesh(ctx.common.input);
            MeshData& m = read.mesh;
            ctx.report["input"]["reader"] = read.reader;
            ctx.report["input"]["vertices"] = static_cast<unsigned long long>(m.vertices.size());
            ctx.report["input"]["faces"] = static_cast<unsigned long long>(m.faces.size());
            if (read.merged_vertices)
                ctx.log.info("{} vertex copies made by OpenMesh at non-manifold spots merged back",
                             read.merged_vertices);
            if (read_only)
                return;
            MeshSegmentResult res;
            try {
                res = segment_mesh(m, control, opt, &ctx.log);
            } catch (const mesh::NoPathError& e) {
                throw InputError(points_file, 0, e.what());
            }
            ctx.report["segment"] = res.report;
            // History without file names (same options → same bytes, whatever the names).
            std::string hist;
            {
                std::size_t pos = 0;
                const std::string& H = ctx.history;
                while (pos <= H.size()) {
                    std::size_t e = H.find(' ', pos);
                    if (e == std::string::npos)
                        e = H.size();
                    const std::string tok = H.substr(pos, e - pos);
                    if (tok.rfind("--points=", 0) != 0 && tok.rfind("--split=", 0) != 0 &&
                        tok.rfind("--cut-path=", 0) != 0 && !tok.empty())
                        hist += (hist.empty() ? "" : " ") + tok;
                    pos = e + 1;
                }
            }
            m.header.history.push_back(hist);
            const bool explicit_out = ctx.common.output != "-" && !ctx.common.output.empty();
            std::unique_ptr<io::Output> oa, ob, oc;
            if (!split.empty()) {
                oa = std::make_unique<io::Output>(split[0]);
                ob = std::make_unique<io::Output>(split[1]);
                io::write_ply(*oa, mesh::extract_part(m, res.part, mesh::kUpper));
                io::write_ply(*ob, mesh::extract_part(m, res.part, mesh::kLower));
            }
            if (split.empty() || explicit_out)
                mesh::write_labelled_ply(ctx.output(), m, res.part);
            if (!cut_path_file.empty()) {
                oc = std::make_unique<io::Output>(cut_path_file);
                StreamHeader h;
                h.kind = "paths";
                h.set_stat("units", ctx.units(m.header.stat("units")));
                h.history = m.header.history;
                io::PathWriter w(*oc, h);
                Path p;
                p.attrs = {{"path", "0"}, {"kind", "cut"}, {"closed", opt.closed ? "1" : "0"}};
                for (const auto& q : res.path_points) {
                    PathPoint pp;
                    pp.x = q[0];
                    pp.y = q[1];
                    pp.z = q[2];
                    p.points.push_back(pp);
                }
                if (!p.points.empty())
                    w.write(p);
                w.finish();
            }
            if (oa) {
                oa->commit();
                ob->commit();
            }
            if (oc)
                oc->commit();
        });
}
