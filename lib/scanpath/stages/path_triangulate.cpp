#include "scanpath/stages/path_triangulate.hpp"

#include "scanpath/io/ply.hpp"

#include <spdlog/spdlog.h>

#include <chrono>

namespace scanpath {

namespace {

double now_s() {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}

const char* criterion_name(tri::Criterion c) {
    switch (c) {
    case tri::Criterion::Abn:
        return "abn";
    case tri::Criterion::Tac:
        return "tac";
    default:
        return "delaunay";
    }
}

// What the criterion step did: flips, the evolutionary optimiser's result, the energies
// after it (and of the Delaunay triangulation before, with --energies); -1: not computed.
struct CriterionRun {
    std::uint64_t flips = 0;
    tri::EaResult ea;
    double tac = -1, abn = -1, tac_delaunay = -1, abn_delaunay = -1;
};

// The ABN/TAC flips and the EA on the triangulation's work copy, the mesh re-extracted.
CriterionRun apply_criteria(tri::TriangulationWork& work, tri::TriangulationResult& res,
                            const PathTriangulateOptions& opt) {
    CriterionRun c;
    const bool other = opt.criterion != tri::Criterion::Delaunay || opt.optimize_ea;
    report_progress(opt.progress, "criterion flips");
    if (opt.energies && other) {
        c.tac_delaunay = tri::tac_energy(work);
        c.abn_delaunay = tri::abn_energy(work);
    }
    if (opt.criterion == tri::Criterion::Abn)
        c.flips += tri::improve_abn(work);
    if (opt.criterion == tri::Criterion::Tac || opt.optimize_ea)
        c.flips += tri::improve_tac(work);
    if (opt.optimize_ea) {
        c.ea = tri::optimize_tac_ea(work, opt.ea);
        c.flips += c.ea.flips;
    }
    if (other)
        tri::extract_mesh(work.t, work.out_id, res.faces, res.edges);
    return c;
}

void log_triangulation(spdlog::logger& log, const tri::TriangulationResult& res) {
    if (res.merged)
        log.info("merged {} points with identical x-y into earlier ones", res.merged);
    if (res.degenerate)
        log.warn("all points are collinear: no triangles");
    log.info("{} vertices, {} triangles, {} Steiner points, {} forcing + {} restoring flips",
             res.vertices.size(), res.faces.size(), res.steiner, res.counters.force_flips,
             res.counters.restore_flips);
    log.info("times: insertion {:.3f} s, forcing {:.3f} s for {} path edges ({:.1f} ns per "
             "edge)",
             res.seconds_insert, res.seconds_force, res.path_edges,
             res.path_edges ? 1e9 * res.seconds_force / static_cast<double>(res.path_edges) : 0.0);
}

// The mesh header's statistics: triangles, Steiner points, flips, the criterion.
void set_mesh_stats(StreamHeader& header, const tri::TriangulationResult& res,
                    const PathTriangulateOptions& opt, const CriterionRun& c) {
    const std::uint64_t flips = res.counters.force_flips + res.counters.restore_flips;
    header.kind = "mesh";
    header.set_stat("triangles", std::to_string(res.faces.size()));
    header.set_stat("steiner", std::to_string(res.steiner));
    header.set_stat("flips", std::to_string(flips));
    if (opt.criterion != tri::Criterion::Delaunay || opt.optimize_ea) {
        header.set_stat("criterion", opt.optimize_ea ? std::string("tac-ea")
                                                     : std::string(criterion_name(opt.criterion)));
        header.set_stat("criterion_flips", std::to_string(c.flips));
    }
}

struct Times {
    double start, read, tri, crit;
};

void triangulate_report(io::Json& R, const tri::TriangulationResult& res,
                        const PathTriangulateOptions& opt, const CriterionRun& c, const Times& t) {
    using ull = unsigned long long;
    R["input"]["points"] = static_cast<ull>(res.input_points);
    R["input"]["dropped_inf_points"] = static_cast<ull>(res.dropped_inf);
    R["input"]["merged_points"] = static_cast<ull>(res.merged);
    R["input"]["path_edges"] = static_cast<ull>(res.path_edges);
    R["mesh"]["vertices"] = static_cast<ull>(res.vertices.size());
    R["mesh"]["triangles"] = static_cast<ull>(res.faces.size());
    R["mesh"]["tagged_edges"] = static_cast<ull>(res.edges.size());
    R["mesh"]["steiner_points"] = static_cast<ull>(res.steiner);
    R["mesh"]["degenerate"] = res.degenerate;
    R["flips"]["insertion"] = static_cast<ull>(res.counters.insert_flips);
    R["flips"]["forcing"] = static_cast<ull>(res.counters.force_flips);
    R["flips"]["restoring"] = static_cast<ull>(res.counters.restore_flips);
    R["flips"]["criterion"] = static_cast<ull>(c.flips);
    R["forcing"]["forced_edges"] = static_cast<ull>(res.counters.forced_edges);
    R["forcing"]["walk_steps"] = static_cast<ull>(res.counters.walk_steps);
    R["forcing"]["vertex_splits"] = static_cast<ull>(res.counters.vertex_splits);
    R["criterion"] = opt.optimize_ea ? "tac-ea" : criterion_name(opt.criterion);
    if (c.tac >= 0) {
        R["energy"]["tac"] = c.tac;
        R["energy"]["abn"] = c.abn;
    }
    if (c.tac_delaunay >= 0) {
        R["energy"]["tac_delaunay"] = c.tac_delaunay;
        R["energy"]["abn_delaunay"] = c.abn_delaunay;
    }
    if (opt.optimize_ea) {
        R["ea"]["seed"] = static_cast<ull>(opt.ea.seed);
        R["ea"]["generations"] = c.ea.generations;
        R["ea"]["tac_start"] = c.ea.tac_start;
        R["ea"]["tac_best"] = c.ea.tac_best;
    }
    R["seconds"]["read"] = t.read - t.start;
    R["seconds"]["triangulate"] = t.tri - t.read;
    R["seconds"]["insertion"] = res.seconds_insert;
    R["seconds"]["forcing"] = res.seconds_force;
    R["seconds"]["criterion"] = t.crit - t.tri;
}

// Shared tail: criteria, energies, MeshData and report from a filled builder.
MeshData finish_mesh(tri::PathTriangulator& b, StreamHeader header,
                     const PathTriangulateOptions& opt, io::Json* report, spdlog::logger* log,
                     double t_start, double t_read) {
    const bool need_work =
        opt.criterion != tri::Criterion::Delaunay || opt.optimize_ea || opt.energies;
    tri::TriangulationWork work;
    report_progress(opt.progress, "triangulating");
    auto res = b.finish(need_work ? &work : nullptr);
    Times t{t_start, t_read, now_s(), 0};
    CriterionRun c;
    if (need_work && !res.degenerate)
        c = apply_criteria(work, res, opt);
    t.crit = now_s();
    if (need_work && !res.degenerate) {
        c.tac = tri::tac_energy(work);
        c.abn = tri::abn_energy(work);
    }
    work = tri::TriangulationWork{};
    if (log)
        log_triangulation(*log, res);
    set_mesh_stats(header, res, opt, c);
    if (report)
        triangulate_report(*report, res, opt, c, t);
    MeshData m;
    m.header = std::move(header);
    m.vertices = std::move(res.vertices);
    m.faces = std::move(res.faces);
    m.edges = std::move(res.edges);
    return m;
}

} // namespace

io::Json run_path_triangulate(io::PathReader& in, io::Output& out,
                              const PathTriangulateOptions& opt, const std::string& history,
                              spdlog::logger* log) {
    io::Json report = io::Json::object();
    MeshData m = read_and_triangulate(in, opt, history, log, report);
    write_mesh_timed(out, m, report);
    return report;
}

void write_mesh_timed(io::Output& out, const MeshData& m, io::Json& report) {
    const double t2 = now_s();
    io::write_ply(out, m);
    report["seconds"]["write"] = now_s() - t2;
}

namespace {

// The triangulation options for a stream: a scan whose outline scanpath-split marked without a
// plate (header outline=scan, no z_plate) has its isolated returns left out.
tri::PathTriangulationOptions tri_options(const PathTriangulateOptions& opt,
                                          const StreamHeader& h) {
    tri::PathTriangulationOptions t = opt.tri;
    t.skip_measured_inf = h.stat("outline").value_or("") == "scan" && !h.stat("z_plate");
    return t;
}

} // namespace

MeshData read_and_triangulate(io::PathReader& in, const PathTriangulateOptions& opt,
                              const std::string& history, spdlog::logger* log, io::Json& report) {
    const double t0 = now_s();
    tri::PathTriangulator b(tri_options(opt, in.header()));
    if (in.line_reader().size())
        b.reserve(static_cast<std::size_t>(in.line_reader().size() / 16));
    Path p;
    while (in.next(p))
        b.add_path(p);
    p = Path{};
    StreamHeader h = in.header();
    h.history.push_back(history);
    const double t1 = now_s();
    return finish_mesh(b, std::move(h), opt, &report, log, t0, t1);
}

MeshData path_triangulate_mesh(const std::vector<Path>& paths, StreamHeader header,
                               const PathTriangulateOptions& opt, io::Json* report) {
    const double t0 = now_s();
    tri::PathTriangulator b(tri_options(opt, header));
    for (const auto& p : paths)
        b.add_path(p);
    return finish_mesh(b, std::move(header), opt, report, nullptr, t0, now_s());
}

} // namespace scanpath
