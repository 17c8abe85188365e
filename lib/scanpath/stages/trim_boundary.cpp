#include "scanpath/stages/trim_boundary.hpp"

#include "scanpath/core/errors.hpp"
#include "scanpath/core/frame.hpp"
#include "scanpath/features/editable_triangulation.hpp"
#include "scanpath/features/feature_graph.hpp"
#include "scanpath/geom/reduce_scanline.hpp"
#include "scanpath/io/format_number.hpp"
#include "scanpath/io/path_stream.hpp"
#include "scanpath/io/ply.hpp"
#include "scanpath/stages/mesh_compare.hpp"
#include "scanpath/trim/boundary.hpp"
#include "scanpath/trim/point_deviation.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <optional>

namespace scanpath {

namespace {

// The jump rule of a scan whose outline scanpath-split marked (header outline=scan): its
// precision and thresholds, or nullopt.
struct JumpRule {
    double precision = 0, sigmas = 0, slope = 0, local = 0;
};
std::optional<JumpRule> jump_rule(const StreamHeader& h, const TrimOptions& opt) {
    if (!opt.jumps || h.stat("outline").value_or("") != "scan")
        return std::nullopt;
    const auto p = h.stat_number("precision"), k = h.stat_number("jump_sigmas"),
               s = h.stat_number("jump_slope");
    if (!p || !k || !s || !(*p >= 0) || !(*k > 0) || !(*s > 0))
        return std::nullopt;
    return JumpRule{*p, *k, *s, h.stat_number("jump_local").value_or(0.0)};
}

// Drop the notch triangles that would span a depth jump.
void drop_jump_triangles(const MeshData& m, std::vector<std::array<std::uint32_t, 3>>& extra,
                         const JumpRule& j) {
    const trim::JumpTest jump(m, j.precision, j.sigmas, j.slope, j.local);
    extra.erase(std::remove_if(extra.begin(), extra.end(),
                               [&](const std::array<std::uint32_t, 3>& t) {
                                   return jump(t[0], t[1]) || jump(t[1], t[2]) || jump(t[2], t[0]);
                               }),
                extra.end());
}

// Frame coordinates back to the world (SPEC §9): the vertices and the boundary; the header's
// frame statistics give way to scanner_frame=<the frame>, the mesh being in world coordinates.
void to_world(TrimResult& res) {
    const Frame f = Frame::read(res.mesh.header);
    if (f.identity())
        return;
    scanpath::to_world(f, res.mesh.vertices);
    for (auto& p : res.boundary)
        scanpath::to_world(f, p.points);
    const std::string d = f.describe();
    Frame{}.write(res.mesh.header);
    res.mesh.header.set_stat("scanner_frame", d);
}

// What trim did, for the log and the report.
struct TrimFigures {
    std::uint64_t faces_in = 0, removed = 0, by_inf_point = 0, by_inf_edge = 0, by_length = 0,
                  by_span = 0, by_jump = 0, islands = 0, split = 0, filled = 0;
    bool has_inf = false, foot_used = false;
    double max_len = 0, S = 0, slope = 0, fill_len = 0, total = 0;
    std::size_t loops = 0;
};

// Whether the mesh has ∞-points or ∞-edges.
bool has_inf_marks(const MeshData& in) {
    bool has_inf = false;
    for (const auto& v : in.vertices)
        has_inf = has_inf || v.inf;
    for (const auto& e : in.edges)
        has_inf = has_inf || e.kind == EdgeKind::Inf;
    return has_inf;
}

// The longest edge kept (--max-edge in mean point spacings phi; 0 = no limit).
double trim_max_len(const MeshData& in, const TrimOptions& opt) {
    if (!(opt.max_edge > 0))
        return 0;
    double phi = opt.phi;
    if (!(phi > 0)) {
        auto p = in.header.stat_number("phi");
        if (!p || !(*p > 0))
            throw InputError("", 0,
                             "--max-edge needs the mean point spacing phi: the mesh header "
                             "has no stat phi (give --phi)");
        phi = *p;
    }
    return opt.max_edge * phi;
}

// The path spacing given (--path-spacing, else the header's path_spacing; 0 when neither).
double given_path_spacing(const MeshData& in, const TrimOptions& opt) {
    double S = opt.path_spacing;
    if (!(S > 0))
        if (auto h = in.header.stat_number("path_spacing"); h && *h > 0)
            S = *h;
    return S;
}

// Face classes (SPEC §8): ∞-points, ∞-edges, long edges, depth jumps, bridges; the counts.
std::vector<std::uint8_t> classify(const MeshData& in, const TrimOptions& opt,
                                   const std::optional<JumpRule>& jumps, TrimFigures& f) {
    auto cls = trim::classify_faces(in, opt.use_inf && f.has_inf, f.max_len);
    f.by_jump = jumps ? trim::remove_jump_faces(in, cls,
                                                trim::JumpTest(in, jumps->precision, jumps->sigmas,
                                                               jumps->slope, jumps->local))
                      : 0;
    if (opt.use_inf && f.has_inf && opt.span_factor > 0)
        trim::peel_bridges(in, cls, opt.span_factor * f.S);
    for (auto c : cls) {
        f.removed += c != trim::kKeep;
        f.by_inf_point += (c & trim::kInfPoint) != 0;
        f.by_inf_edge += (c & trim::kInfEdge) != 0;
        f.by_length += (c & trim::kLongEdge) != 0;
        f.by_span += (c & trim::kSpan) != 0;
    }
    return cls;
}

// Half-way boundary: a refined copy of the mesh whose faces at the boundary are split between
// their surface and ∞ vertices (into `refined`; false when not split).
bool half_way_step(const MeshData& in, const TrimOptions& opt, std::vector<std::uint8_t>& cls,
                   MeshData& refined, TrimFigures& f) {
    f.slope = opt.half_way_slope;
    if (!(opt.half_way && opt.use_inf && f.has_inf && f.removed))
        return false;
    // Foot split only where the noise is not measurable (noise-free scans: the ∞-points are
    // plate points; with noise the classification band hides the wall's lowest part and
    // half-way does better, measured in docs/trim-boundary.md).
    trim::FootSplit fs;
    const auto prec = in.header.stat_number("precision");
    const auto phi = in.header.stat_number("phi");
    const bool noise_free = prec && phi && *phi > 0 && *prec >= 0 && std::isfinite(*prec) &&
                            !noise_measurable(*prec, *phi);
    fs.enabled = opt.foot && noise_free;
    report_progress(opt.progress, "half-way split");
    f.slope = noise_free || !prec ? opt.half_way_slope : opt.half_way_slope_noisy;
    refined = trim::split_half_way(in, cls, opt.half_way_factor * f.S, &f.split, f.slope, fs);
    f.foot_used = fs.enabled;
    return true;
}

// Notch filling: the triangles added, without those across a depth jump.
std::vector<std::array<std::uint32_t, 3>> fill_step(const MeshData& base, const TrimOptions& opt,
                                                    const std::vector<std::uint8_t>& cls,
                                                    const std::optional<JumpRule>& jumps,
                                                    TrimFigures& f) {
    std::vector<std::array<std::uint32_t, 3>> extra;
    if (!(opt.fill && opt.use_inf && f.has_inf && f.removed))
        return extra;
    f.fill_len = opt.fill_factor * f.S;
    report_progress(opt.progress, "filling notches");
    extra = trim::fill_notches(base, cls, f.fill_len);
    if (jumps)
        drop_jump_triangles(base, extra, *jumps);
    f.filled = extra.size();
    return extra;
}

// The kept faces, then (with the jump rule) without small islands; the boundary loops.
MeshData keep_step(const MeshData& base, const std::vector<std::uint8_t>& cls,
                   const std::vector<std::array<std::uint32_t, 3>>& extra, bool jumps,
                   const TrimOptions& opt, std::vector<std::vector<std::uint32_t>>& loops,
                   TrimFigures& f) {
    report_progress(opt.progress, "boundary loops");
    MeshData mesh = trim::keep_faces(base, cls, extra, &loops);
    if (jumps && opt.min_component_faces > 0) {
        const auto drop = trim::small_components(mesh, opt.min_component_faces);
        for (auto d : drop)
            f.islands += d;
        if (f.islands)
            mesh = trim::keep_faces(mesh, drop, {}, &loops);
    }
    if (f.max_len > 0)
        mesh.header.set_stat("trim_max_edge", f.max_len);
    return mesh;
}

// The boundary loops as closed paths (first point repeated); their total x-y length.
double boundary_paths(const MeshData& mesh, const std::vector<std::vector<std::uint32_t>>& loops,
                      std::vector<Path>& boundary) {
    double total = 0;
    for (std::size_t k = 0; k < loops.size(); ++k) {
        Path p;
        p.attrs.emplace_back("path", std::to_string(k));
        p.attrs.emplace_back("closed", "1");
        double len = 0;
        for (std::size_t i = 0; i <= loops[k].size(); ++i) {
            const auto& v = mesh.vertices[loops[k][i % loops[k].size()]];
            PathPoint q;
            q.x = v.x;
            q.y = v.y;
            q.z = v.z;
            if (!p.points.empty())
                len += std::hypot(q.x - p.points.back().x, q.y - p.points.back().y);
            p.points.push_back(q);
        }
        total += len;
        boundary.push_back(std::move(p));
    }
    return total;
}

// trim's report (JSON, --report).
void trim_report(io::Json& R, const TrimFigures& f, const TrimResult& res, bool jumps,
                 const TrimOptions& opt) {
    using ull = unsigned long long;
    R["faces_in"] = static_cast<ull>(f.faces_in);
    R["faces_out"] = static_cast<ull>(res.mesh.faces.size());
    R["removed"]["total"] = f.removed;
    R["removed"]["inf_point"] = f.by_inf_point;
    R["removed"]["inf_edge"] = f.by_inf_edge;
    R["removed"]["long_edge"] = f.by_length;
    R["removed"]["span"] = f.by_span;
    if (jumps) {
        R["removed"]["jump"] = f.by_jump;
        R["removed"]["island"] = f.islands;
    }
    R["max_edge_length"] = f.max_len;
    R["half_way"]["faces_split"] = f.split;
    R["half_way"]["foot"] = f.foot_used;
    R["half_way"]["max_slope"] = f.slope;
    R["half_way"]["max_edge"] = f.split ? opt.half_way_factor * f.S : 0.0;
    R["filled"]["triangles"] = f.filled;
    R["filled"]["max_edge"] = f.fill_len;
    R["vertices_out"] = static_cast<ull>(res.mesh.vertices.size());
    R["boundary"]["loops"] = static_cast<ull>(f.loops);
    R["boundary"]["length"] = f.total;
}

// run_trim_boundary; `release` (null, or the input itself) is emptied once the half-way copy
// replaces the input, so that the later steps reuse its memory.
TrimResult trim_mesh(const MeshData& in, MeshData* release, const TrimOptions& opt,
                     io::Json& report, spdlog::logger* log) {
    TrimFigures f;
    f.faces_in = in.faces.size();
    f.has_inf = has_inf_marks(in);
    f.max_len = trim_max_len(in, opt);
    if (log && opt.use_inf && !f.has_inf && !(f.max_len > 0))
        log->warn("the mesh has no ∞-points or ∞-edges and no --max-edge was given: nothing "
                  "is trimmed (the convex hull stays)");
    f.S = given_path_spacing(in, opt);
    report_progress(opt.progress, "classifying faces");
    if (!(f.S > 0) && opt.use_inf && f.has_inf && (opt.fill || opt.span_factor > 0 || opt.half_way))
        f.S = features::estimate_path_spacing(features::EditableTriangulation(in));
    const auto jumps = jump_rule(in.header, opt);
    auto cls = classify(in, opt, jumps, f);
    MeshData refined;
    const bool split = half_way_step(in, opt, cls, refined, f);
    if (split && release)
        *release = MeshData{}; // `in` is not used below
    const MeshData& base = split ? refined : in;
    const auto extra = fill_step(base, opt, cls, jumps, f);
    TrimResult res;
    std::vector<std::vector<std::uint32_t>> loops;
    res.mesh = keep_step(base, cls, extra, jumps.has_value(), opt, loops, f);
    f.loops = loops.size();
    f.total = boundary_paths(res.mesh, loops, res.boundary);
    if (log)
        log->info("removed {} of {} triangles ({} at ∞-points, {} at ∞-edges, {} long edges, "
                  "{} bridges), split {} half-way, filled {} notch triangles; {} boundary loops",
                  f.removed, f.faces_in, f.by_inf_point, f.by_inf_edge, f.by_length, f.by_span,
                  f.split, f.filled, f.loops);
    trim_report(report, f, res, jumps.has_value(), opt);
    return res;
}

// The points of --points in both coordinate systems: a path stream with frame statistics is
// in the frame (scanpath-split's output), anything else in the world. A file without ∞ flags
// (raw x y z) gets the split's plate rule: h at or below the header's z_plate is ∞.
struct AuditPoints {
    std::vector<PathPoint> frame, world;
};
AuditPoints audit_points(const std::string& path, const MeshData& mesh) {
    MeshData in = read_geometry(path);
    const Frame f = Frame::read(mesh.header);
    const bool raw = in.header.kind == "points";
    AuditPoints a;
    if (!raw && !Frame::read(in.header).identity()) {
        a.frame = in.vertices;
        a.world = std::move(in.vertices);
        scanpath::to_world(f, a.world);
    } else {
        a.world = std::move(in.vertices);
        a.frame = a.world;
        scanpath::to_frame(f, a.frame);
    }
    const auto plate = mesh.header.stat_number("z_plate");
    if (raw && plate)
        for (std::size_t i = 0; i < a.frame.size(); ++i)
            a.frame[i].inf = a.world[i].inf = a.frame[i].z <= *plate;
    return a;
}

// The deviation a point may have by design: what the reduction allows — 2ε from the chord for
// TDS and TDS∞ (SPEC §2: within ε of the axis through a run's first two points, and so is the
// run's last point), ε for the other length tolerances — plus what path-filter may move it by
// default (3 × the split's noise estimates, in z and in x–y).
double deviation_bound(const StreamHeader& h) {
    constexpr double kFilterShift = 3; // path-filter's default --max-shift
    const auto stat = [&](const char* k) {
        const double v = h.stat_number(k).value_or(0.0);
        return std::isfinite(v) && v > 0 ? v : 0.0;
    };
    return geom::chord_tolerance(h.stat("reduction_method").value_or(""), stat("epsilon")) +
           kFilterShift * std::hypot(stat("precision"), stat("sigma_xy"));
}

// --points: the deviation of the scanned points from the trimmed mesh (still in its frame).
void deviation_step(const MeshData& mesh, const TrimOptions& opt, io::Json& report,
                    spdlog::logger* log) {
    report_progress(opt.progress, "point deviation");
    const AuditPoints pts = audit_points(opt.points, mesh);
    const Frame frame = Frame::read(mesh.header);
    std::vector<PathPoint> world; // the vertices in world coordinates, unless that is the frame
    if (!frame.identity()) {
        world = mesh.vertices;
        scanpath::to_world(frame, world);
    }
    const double eps = mesh.header.stat_number("epsilon").value_or(0.0);
    const double bound = deviation_bound(mesh.header);
    const auto d = trim::point_deviation(mesh, frame.identity() ? nullptr : &world, pts.frame,
                                         pts.world, bound, opt.progress);
    if (log)
        log->info("{}: {} surface points over the mesh ({} outside, {} ∞): distance mean {}, "
                  "rms {}, max {}; along h rms {}, max {}{}",
                  opt.points, d.measured, d.outside, d.inf, d.mean, d.rms, d.max, d.h_rms, d.h_max,
                  bound > 0 ? fmt::format("; {} beyond the bound {}", d.beyond, bound) : "");
    using ull = unsigned long long;
    auto& R = report["deviation"];
    R["points"] = static_cast<ull>(d.points);
    R["inf"] = static_cast<ull>(d.inf);
    R["outside"] = static_cast<ull>(d.outside);
    R["measured"] = static_cast<ull>(d.measured);
    R["mean"] = d.mean;
    R["rms"] = d.rms;
    R["p99"] = d.p99;
    R["max"] = d.max;
    for (double c : d.where)
        R["where"].push_back(c);
    R["h_rms"] = d.h_rms;
    R["h_max"] = d.h_max;
    R["epsilon"] = eps;
    R["bound"] = bound;
    R["beyond_bound"] = static_cast<ull>(d.beyond);
}

} // namespace

TrimResult run_trim_boundary(const MeshData& in, const TrimOptions& opt, io::Json& report,
                             spdlog::logger* log) {
    TrimResult res = trim_mesh(in, nullptr, opt, report, log);
    if (!opt.points.empty())
        deviation_step(res.mesh, opt, report, log);
    if (opt.world)
        to_world(res);
    return res;
}

TrimResult run_trim_boundary(MeshData&& in, const TrimOptions& opt, io::Json& report,
                             spdlog::logger* log) {
    TrimResult res = trim_mesh(in, &in, opt, report, log);
    if (!opt.points.empty())
        deviation_step(res.mesh, opt, report, log);
    if (opt.world)
        to_world(res);
    return res;
}

MeshFormat parse_mesh_format(const std::string& name) {
    if (name == "ply")
        return MeshFormat::Ply;
    if (name == "off")
        return MeshFormat::Off;
    if (name == "obj")
        return MeshFormat::Obj;
    if (name == "stl")
        return MeshFormat::Stl;
    throw UsageError("--format: expected ply, off, obj or stl, got '" + name + "'");
}

namespace {

void xyz(std::string& b, double x, double y, double z) {
    io::append_number(b, x);
    b += ' ';
    io::append_number(b, y);
    b += ' ';
    io::append_number(b, z);
}

} // namespace

void write_mesh_format(io::Output& out, const MeshData& m, MeshFormat f) {
    if (f == MeshFormat::Ply) {
        io::write_ply(out, m);
        return;
    }
    std::string& b = out.buf();
    if (f == MeshFormat::Off) {
        b += "OFF\n"; // no comments: not every OFF reader skips them
        b += std::to_string(m.vertices.size()) + " " + std::to_string(m.faces.size()) + " 0\n";
    } else if (f == MeshFormat::Obj) {
        b += io::header_lines(m.header, "# ");
    } else {
        b += "solid scanpath\n";
    }
    if (f != MeshFormat::Stl)
        for (const auto& v : m.vertices) {
            if (f == MeshFormat::Obj)
                b += "v ";
            xyz(b, v.x, v.y, v.z);
            b += '\n';
            out.maybe_flush();
        }
    for (const auto& t : m.faces) {
        if (f == MeshFormat::Off) {
            b += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " +
                 std::to_string(t[2]) + "\n";
        } else if (f == MeshFormat::Obj) {
            b += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " +
                 std::to_string(t[2] + 1) + "\n";
        } else {
            const auto &p = m.vertices[t[0]], &q = m.vertices[t[1]], &r = m.vertices[t[2]];
            const double ux = q.x - p.x, uy = q.y - p.y, uz = q.z - p.z;
            const double vx = r.x - p.x, vy = r.y - p.y, vz = r.z - p.z;
            double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
            const double l = std::sqrt(nx * nx + ny * ny + nz * nz);
            if (l > 0) {
                nx /= l;
                ny /= l;
                nz /= l;
            }
            b += "facet normal ";
            xyz(b, nx, ny, nz);
            b += "\n outer loop\n";
            for (const auto* w : {&p, &q, &r}) {
                b += "  vertex ";
                xyz(b, w->x, w->y, w->z);
                b += '\n';
            }
            b += " endloop\nendfacet\n";
        }
        out.maybe_flush();
    }
    if (f == MeshFormat::Stl)
        b += "endsolid scanpath\n";
    out.flush();
}

} // namespace scanpath
