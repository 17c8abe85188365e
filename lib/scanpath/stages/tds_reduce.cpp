#include "scanpath/stages/tds_reduce.hpp"

#include "scanpath/core/errors.hpp"
#include "scanpath/geom/reduce_2dtds.hpp"
#include "scanpath/geom/reduce_dtpss.hpp"
#include "scanpath/geom/reduce_mlreg.hpp"
#include "scanpath/geom/reduce_scanline.hpp"
#include "scanpath/io/format_number.hpp"
#include "scanpath/io/path_channel.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace scanpath {

std::string_view to_string(ReduceMethod m) {
    switch (m) {
    case ReduceMethod::Tds:
        return "tds";
    case ReduceMethod::Atdso:
        return "atdso";
    case ReduceMethod::Atdsz:
        return "atdsz";
    case ReduceMethod::Ulreg:
        return "ulreg";
    case ReduceMethod::Mlreg:
        return "mlreg";
    case ReduceMethod::Tds2d:
        return "2dtds";
    case ReduceMethod::Dtpss:
        return "dtpss";
    }
    return "?";
}

ReduceMethod parse_reduce_method(std::string_view n) {
    if (n == "tds")
        return ReduceMethod::Tds;
    if (n == "atdso")
        return ReduceMethod::Atdso;
    if (n == "atdsz")
        return ReduceMethod::Atdsz;
    if (n == "ulreg")
        return ReduceMethod::Ulreg;
    if (n == "mlreg")
        return ReduceMethod::Mlreg;
    if (n == "2dtds")
        return ReduceMethod::Tds2d;
    if (n == "dtpss")
        return ReduceMethod::Dtpss;
    throw UsageError("--method: unknown method '" + std::string(n) +
                     "' (tds, atdso, atdsz, ulreg, mlreg, 2dtds, dtpss)");
}

bool is_whole_set(ReduceMethod m) {
    return m == ReduceMethod::Tds2d || m == ReduceMethod::Dtpss;
}

bool is_streaming(ReduceMethod m) {
    return m != ReduceMethod::Mlreg && !is_whole_set(m);
}

bool vertical_metric(ReduceMethod m) {
    return m == ReduceMethod::Atdsz || m == ReduceMethod::Ulreg;
}

void PathAudit::add(const PathAudit& o) {
    in += o.in;
    out += o.out;
    removed += o.removed;
    removed_inf += o.removed_inf;
    inf_runs += o.inf_runs;
    max_dev = std::max(max_dev, o.max_dev);
    sum_dev += o.sum_dev;
    max_dev_3d = std::max(max_dev_3d, o.max_dev_3d);
    max_dev_vertical = std::max(max_dev_vertical, o.max_dev_vertical);
}

void reduce_run(const std::vector<PathPoint>& pts, std::size_t b, std::size_t e,
                const ReduceOptions& opt, std::vector<std::size_t>& keep) {
    switch (opt.method) {
    case ReduceMethod::Tds:
        geom::reduce_tds(pts, b, e, opt.epsilon, keep);
        return;
    case ReduceMethod::Atdso:
        if (opt.reference)
            geom::reduce_atdso_reference(pts, b, e, opt.epsilon, keep);
        else
            geom::reduce_atdso(pts, b, e, opt.epsilon, keep);
        return;
    case ReduceMethod::Atdsz:
        if (opt.reference)
            geom::reduce_atdsz_reference(pts, b, e, opt.epsilon, keep);
        else
            geom::reduce_atdsz(pts, b, e, opt.epsilon, keep);
        return;
    case ReduceMethod::Ulreg:
        geom::reduce_ulreg(pts, b, e, opt.gamma, opt.noise_floor, keep);
        return;
    case ReduceMethod::Mlreg:
    case ReduceMethod::Tds2d:
    case ReduceMethod::Dtpss:
        break;
    }
    SCANPATH_ASSERT(false, "reduce_run: " + std::string(to_string(opt.method)) +
                               " is not a per-path method");
}

namespace {

// Calls f(b, e, is_inf) for the maximal runs of equal inf flag (one run when !inf_aware).
template <class F> void for_each_run(const std::vector<PathPoint>& pts, bool inf_aware, F f) {
    const std::size_t n = pts.size();
    if (!inf_aware) {
        f(std::size_t{0}, n, false);
        return;
    }
    std::size_t b = 0;
    while (b < n) {
        std::size_t e = b + 1;
        while (e < n && pts[e].inf == pts[b].inf)
            ++e;
        f(b, e, pts[b].inf);
        b = e;
    }
}

void reduce_indices_into(const std::vector<PathPoint>& pts, const ReduceOptions& opt,
                         std::vector<std::size_t>& keep, std::size_t* inf_runs) {
    keep.clear();
    for_each_run(pts, opt.inf_aware, [&](std::size_t b, std::size_t e, bool inf) {
        if (inf) {
            keep.push_back(b);
            if (e - b > 1)
                keep.push_back(e - 1);
            if (inf_runs)
                ++*inf_runs;
        } else {
            reduce_run(pts, b, e, opt, keep);
        }
    });
}

} // namespace

std::vector<std::size_t> reduce_indices(const std::vector<PathPoint>& pts,
                                        const ReduceOptions& opt) {
    std::vector<std::size_t> keep;
    reduce_indices_into(pts, opt, keep, nullptr);
    return keep;
}

void audit_reduction(const std::vector<PathPoint>& pts, const std::vector<std::size_t>& keep,
                     bool primary_vertical, PathAudit& a) {
    a.in += pts.size();
    a.out += keep.size();
    for (std::size_t k = 0; k + 1 < keep.size(); ++k) {
        const PathPoint& p = pts[keep[k]];
        const PathPoint& q = pts[keep[k + 1]];
        for (std::size_t j = keep[k] + 1; j < keep[k + 1]; ++j) {
            if (pts[j].inf) {
                ++a.removed_inf;
                continue;
            }
            const double d3 = geom::segment_distance(pts[j], p, q);
            const double dv = geom::vertical_deviation(pts[j], p, q);
            const double d = primary_vertical ? dv : d3;
            ++a.removed;
            a.max_dev = std::max(a.max_dev, d);
            a.sum_dev += d;
            a.max_dev_3d = std::max(a.max_dev_3d, d3);
            a.max_dev_vertical = std::max(a.max_dev_vertical, dv);
        }
    }
}

namespace {

void copy_kept(const Path& in, const std::vector<std::size_t>& keep, Path& out) {
    out.attrs = in.attrs;
    out.line = in.line;
    out.points.resize(keep.size());
    const std::size_t n_extra = in.points.empty() ? 0 : in.extra.size() / in.points.size();
    out.extra.resize(keep.size() * n_extra);
    for (std::size_t k = 0; k < keep.size(); ++k) {
        out.points[k] = in.points[keep[k]];
        for (std::size_t e = 0; e < n_extra; ++e)
            out.extra[k * n_extra + e] = in.extra[keep[k] * n_extra + e];
    }
}

void reduce_path_impl(const Path& in, const ReduceOptions& opt, Path& out, PathAudit* audit,
                      std::vector<std::size_t>& keep) {
    std::size_t inf_runs = 0;
    reduce_indices_into(in.points, opt, keep, &inf_runs);
    if (audit) {
        *audit = PathAudit{};
        audit->inf_runs = inf_runs;
        audit_reduction(in.points, keep, vertical_metric(opt.method), *audit);
    }
    copy_kept(in, keep, out);
}

std::string path_label(const Path& p, std::size_t index) {
    if (auto v = get_attr(p.attrs, "path"); v && !v->empty())
        return *v;
    return std::to_string(index);
}

} // namespace

void reduce_path(const Path& in, const ReduceOptions& opt, Path& out, PathAudit* audit) {
    std::vector<std::size_t> keep;
    reduce_path_impl(in, opt, out, audit, keep);
}

std::vector<std::vector<std::size_t>>
select_whole_set(const std::vector<Path>& paths, const ReduceOptions& opt, ReduceSummary* summary) {
    SCANPATH_ASSERT(is_whole_set(opt.method), "select_whole_set: not a whole-set method");
    // surface points of all paths, their origin, and the pinned run ends
    std::vector<PathPoint> pts;
    std::vector<std::uint8_t> pinned;
    std::vector<std::size_t> first(paths.size() + 1, 0);
    for (std::size_t p = 0; p < paths.size(); ++p) {
        first[p] = pts.size();
        for_each_run(paths[p].points, opt.inf_aware, [&](std::size_t b, std::size_t e, bool inf) {
            if (inf)
                return;
            for (std::size_t i = b; i < e; ++i) {
                pts.push_back(paths[p].points[i]);
                pinned.push_back(i == b || i + 1 == e);
            }
        });
    }
    first[paths.size()] = pts.size();
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<std::uint8_t> sel;
    if (opt.method == ReduceMethod::Tds2d) {
        geom::Tds2Stats st;
        sel = geom::select_2dtds(pts, pinned, opt.epsilon, &st);
        if (summary) {
            summary->slabs = st.slabs;
            summary->singular = st.singular;
            summary->pinned = st.pinned;
            summary->max_plane_distance = st.max_plane_distance;
            summary->mean_plane_distance =
                st.removed ? st.sum_plane_distance / static_cast<double>(st.removed) : 0.0;
        }
    } else {
        geom::DtpssStats st;
        sel = geom::select_dtpss(pts, pinned, opt.epsilon, &st);
        if (summary) {
            summary->dtpss_candidates = st.candidates;
            summary->pinned = pts.size() - st.candidates;
            summary->tac_evaluations = st.tac_evaluations;
            summary->fallback_ears = st.fallback_ears;
            summary->max_removed_tac = st.max_removed_tac;
            summary->max_hole_deviation = st.max_dev;
            summary->mean_hole_deviation =
                st.removed ? st.sum_dev / static_cast<double>(st.removed) : 0.0;
        }
    }
    if (summary)
        summary->seconds_select =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::vector<std::vector<std::size_t>> keep(paths.size());
    for (std::size_t p = 0; p < paths.size(); ++p) {
        std::size_t k = first[p];
        for_each_run(paths[p].points, opt.inf_aware, [&](std::size_t b, std::size_t e, bool inf) {
            if (inf) {
                keep[p].push_back(b);
                if (e - b > 1)
                    keep[p].push_back(e - 1);
                return;
            }
            for (std::size_t i = b; i < e; ++i, ++k)
                if (sel[k])
                    keep[p].push_back(i);
        });
        SCANPATH_ASSERT(k == first[p + 1], "select_whole_set: point count mismatch");
    }
    return keep;
}

StreamHeader reduced_header(const StreamHeader& in, const ReduceOptions& opt,
                            const std::string& history) {
    StreamHeader h = in;
    const bool regression = opt.method == ReduceMethod::Ulreg || opt.method == ReduceMethod::Mlreg;
    std::string method(to_string(opt.method));
    if (opt.method == ReduceMethod::Tds && opt.inf_aware && in.has_column("inf"))
        method = "tds-inf";
    if (regression) {
        h.set_stat("gamma", opt.gamma);
        h.set_stat("noise_floor", opt.noise_floor);
    } else if (opt.method == ReduceMethod::Dtpss) {
        h.set_stat("tac_epsilon", opt.epsilon); // radians, not a length
    } else {
        h.set_stat("epsilon", opt.epsilon);
    }
    h.set_stat("reduction_method", method);
    h.history.push_back(history);
    return h;
}

namespace {

using Progress = std::function<void(std::uint64_t)>;

// Usage errors: tolerances that are not finite numbers >= 0.
void check_tolerances(const ReduceOptions& opt) {
    if (!(opt.epsilon >= 0) || !std::isfinite(opt.epsilon))
        throw UsageError("--epsilon must be a finite number >= 0");
    if (!(opt.gamma >= 0) || !std::isfinite(opt.gamma))
        throw UsageError("--gamma must be a finite number >= 0");
    if (!(opt.noise_floor >= 0) || !std::isfinite(opt.noise_floor))
        throw UsageError("--noise-floor must be a finite number >= 0");
}

// Streaming methods (tds, atdso, atdsz, ulreg): one path at a time, in and out.
void reduce_streaming(io::PathReader& in, io::PathWriter& w, const ReduceOptions& opt,
                      bool per_path, const Progress& progress, ReduceSummary& s) {
    Path path, reduced;
    std::vector<std::size_t> keep;
    PathAudit a;
    while (in.next(path)) {
        reduce_path_impl(path, opt, reduced, &a, keep);
        w.write(reduced);
        s.total.add(a);
        if (per_path)
            s.per_path.emplace_back(path_label(path, s.paths_in), a);
        ++s.paths_in;
        ++s.paths_out;
        if (progress)
            progress(in.line_reader().bytes_read());
    }
}

// 2dtds, dtpss: select over all surface points at once, keep the path structure.
void reduce_whole_set(io::PathReader& in, io::PathWriter& w, const ReduceOptions& opt,
                      bool per_path, const Progress& progress, ReduceSummary& s) {
    Path path, reduced;
    std::vector<Path> paths;
    while (in.next(path)) {
        paths.push_back(std::move(path));
        path = Path{};
        if (progress)
            progress(in.line_reader().bytes_read());
    }
    const auto kept = select_whole_set(paths, opt, &s);
    for (std::size_t p = 0; p < paths.size(); ++p) {
        PathAudit a;
        std::size_t inf_runs = 0;
        for_each_run(paths[p].points, opt.inf_aware,
                     [&](std::size_t, std::size_t, bool inf) { inf_runs += inf; });
        a.inf_runs = inf_runs;
        audit_reduction(paths[p].points, kept[p], false, a);
        copy_kept(paths[p], kept[p], reduced);
        w.write(reduced);
        s.total.add(a);
        if (per_path)
            s.per_path.emplace_back(path_label(paths[p], p), a);
        paths[p] = Path{};
    }
    s.paths_in = s.paths_out = paths.size();
}

// mlreg's input: the surface points of all paths (with their extra columns) pooled, the
// ∞-runs kept as ∞-paths of their end points.
struct MlregPool {
    std::vector<PathPoint> surf;
    std::vector<double> surf_extra;
    std::vector<Path> inf_paths;
    std::size_t n_extra = 0;
};

// Pools one path into `pool`; its audit (points in, ∞-runs, ∞-points removed) into a.
void pool_path(const Path& path, const ReduceOptions& opt, MlregPool& pool, PathAudit& a) {
    a.in = path.points.size();
    for_each_run(path.points, opt.inf_aware, [&](std::size_t b, std::size_t e, bool inf) {
        if (inf) {
            ++a.inf_runs;
            std::vector<std::size_t> k{b};
            if (e - b > 1)
                k.push_back(e - 1);
            a.removed_inf += e - b - k.size();
            Path ip;
            copy_kept(path, k, ip);
            ip.attrs.clear();
            pool.inf_paths.push_back(std::move(ip));
            return;
        }
        for (std::size_t i = b; i < e; ++i) {
            pool.surf.push_back(path.points[i]);
            for (std::size_t x = 0; x < pool.n_extra; ++x)
                pool.surf_extra.push_back(path.extra[i * pool.n_extra + x]);
        }
    });
}

// mlreg's output: one single-point path per cell (its centroid), then the ∞-paths; the
// summary's cell and residual figures.
void write_mlreg_cells(const std::vector<geom::MlregCell>& cells, MlregPool& pool,
                       io::PathWriter& w, ReduceSummary& s) {
    Path reduced;
    double sum_res = 0;
    std::size_t id = 0;
    for (const auto& c : cells) {
        reduced.attrs.clear();
        reduced.attrs.emplace_back("path", std::to_string(id++));
        reduced.points.assign(1, c.centroid);
        reduced.extra = c.extra;
        w.write(reduced);
        s.max_residual = std::max(s.max_residual, c.max_residual);
        sum_res += c.sum_residual;
    }
    for (auto& ip : pool.inf_paths) {
        ip.attrs.emplace_back("path", std::to_string(id++));
        ip.attrs.emplace_back("kind", "inf");
        w.write(ip);
        s.total.out += ip.points.size();
    }
    s.total.out += cells.size();
    s.total.removed = pool.surf.size();
    s.total.max_dev = s.total.max_dev_vertical = s.max_residual;
    s.total.sum_dev = sum_res;
    s.mean_residual = pool.surf.empty() ? 0 : sum_res / static_cast<double>(pool.surf.size());
    s.paths_out = id;
}

// mlreg: pool the surface points, reduce them to cells of the multilevel regression.
void reduce_pooled_mlreg(io::PathReader& in, io::PathWriter& w, const ReduceOptions& opt,
                         bool per_path, const Progress& progress, ReduceSummary& s) {
    MlregPool pool;
    pool.n_extra = in.header().extra_columns().size();
    Path path;
    while (in.next(path)) {
        PathAudit a;
        pool_path(path, opt, pool, a);
        s.total.add(a);
        if (per_path)
            s.per_path.emplace_back(path_label(path, s.paths_in), a);
        ++s.paths_in;
        if (progress)
            progress(in.line_reader().bytes_read());
    }
    geom::MlregStats ms;
    const auto cells = geom::reduce_mlreg(pool.surf, pool.surf_extra, pool.n_extra, opt.gamma,
                                          opt.noise_floor, &ms);
    s.squares = ms.squares;
    s.max_depth = ms.max_depth;
    s.cells = cells.size();
    write_mlreg_cells(cells, pool, w, s);
}

// The summary in the log: points in and out, the largest deviation, the kinetic bounds.
void log_reduction(spdlog::logger& log, const ReduceOptions& opt, const ReduceSummary& s) {
    log.info("{}: {} paths, {} -> {} points ({:.4g}%), max deviation {:.6g}", to_string(opt.method),
             s.paths_in, s.total.in, s.total.out,
             s.total.in ? 100.0 * static_cast<double>(s.total.out) / static_cast<double>(s.total.in)
                        : 0.0,
             s.total.max_dev);
    if (s.atds_reference)
        log.debug("kinetic bounds: {} distance tests instead of {}", s.atds_direct,
                  s.atds_reference);
}

} // namespace

ReduceSummary run_tds_reduce(io::PathReader& in, io::Output& out, const ReduceOptions& opt,
                             const std::string& history, spdlog::logger* log, bool per_path,
                             const std::function<void(std::uint64_t)>& progress) {
    check_tolerances(opt);
    ReduceSummary s;
    io::PathWriter w(out, reduced_header(in.header(), opt, history));
    const auto& C0 = geom::atds_counters();
    const unsigned long long direct0 = C0.direct, ref0 = C0.reference;
    if (is_streaming(opt.method))
        reduce_streaming(in, w, opt, per_path, progress, s);
    else if (is_whole_set(opt.method))
        reduce_whole_set(in, w, opt, per_path, progress, s);
    else
        reduce_pooled_mlreg(in, w, opt, per_path, progress, s);
    w.finish();
    s.atds_direct = geom::atds_counters().direct - direct0;
    s.atds_reference = geom::atds_counters().reference - ref0;
    if (log)
        log_reduction(*log, opt, s);
    return s;
}

ReduceSummary reduce_paths(const std::vector<Path>& paths, const StreamHeader& header,
                           io::Output& out, const ReduceOptions& opt, const std::string& history,
                           spdlog::logger* log, bool per_path) {
    // the paths through an in-process channel, as scanpath-paths hands them on
    io::PathChannel ch(paths.size() + 1);
    StreamHeader h = header;
    h.kind = "paths";
    ch.put_header(io::header_lines(h, "# "));
    for (const auto& p : paths) {
        Path copy = p;
        ch.push(std::move(copy));
    }
    ch.close();
    io::LineReader lr(ch, "<memory>");
    io::PathReader in(lr);
    return run_tds_reduce(in, out, opt, history, log, per_path);
}

bool tolerance_is_gamma(ReduceMethod m) {
    return m == ReduceMethod::Ulreg || m == ReduceMethod::Mlreg;
}

namespace {

std::size_t count_kept(const std::vector<Path>& paths, const StreamHeader& header,
                       ReduceOptions& opt, double tolerance) {
    (tolerance_is_gamma(opt.method) ? opt.gamma : opt.epsilon) = tolerance;
    io::PathChannel sink(std::numeric_limits<std::size_t>::max());
    io::Output out(sink, "<count>");
    return reduce_paths(paths, header, out, opt, "", nullptr, false).total.out;
}

} // namespace

ToleranceSearch search_tolerance(const std::vector<Path>& paths, const StreamHeader& header,
                                 ReduceOptions opt, std::size_t target, double rel) {
    constexpr int kMaxTrials = 80;
    const double want = static_cast<double>(target), slack = rel * want;
    ToleranceSearch best;
    double best_miss = std::numeric_limits<double>::infinity();
    const auto trial = [&](double t) {
        const std::size_t n = count_kept(paths, header, opt, t);
        ++best.trials;
        const double miss = std::abs(static_cast<double>(n) - want);
        if (miss < best_miss) {
            best_miss = miss;
            best.tolerance = t;
            best.points = n;
            best.reached = miss <= slack;
        }
        return static_cast<double>(n);
    };
    double t0 = tolerance_is_gamma(opt.method) ? opt.gamma : opt.epsilon;
    if (!(t0 > 0))
        t0 = 1e-3;
    double lo = t0, hi = t0; // count(lo) >= want >= count(hi)
    double n_lo = trial(lo), n_hi = n_lo;
    while (!best.reached && n_hi > want && best.trials < kMaxTrials / 2 && hi < 1e300)
        n_hi = trial(hi *= 4);
    while (!best.reached && n_lo < want && best.trials < kMaxTrials / 2 && lo > 1e-300)
        n_lo = trial(lo /= 4);
    if (!best.reached && n_lo < want) {
        if (trial(0.0) < want)
            return best; // even tolerance 0 keeps fewer
        lo = 0;
    }
    while (!best.reached && best.trials < kMaxTrials && n_hi <= want) {
        const double mid = lo > 0 ? std::sqrt(lo * hi) : hi / 16;
        if (!(mid > lo && mid < hi))
            break;
        if (trial(mid) > want)
            lo = mid;
        else
            hi = mid;
    }
    return best;
}

namespace {

void audit_json(io::Json& j, const PathAudit& a, bool with_counts_only, bool with_3d = true) {
    j["points_in"] = static_cast<unsigned long long>(a.in);
    if (with_counts_only) { // mlreg per path: its output points belong to no input path
        if (a.inf_runs)
            j["inf_runs"] = static_cast<unsigned long long>(a.inf_runs);
        return;
    }
    j["points_out"] = static_cast<unsigned long long>(a.out);
    j["ratio"] = a.in ? static_cast<double>(a.out) / static_cast<double>(a.in) : 1.0;
    j["removed"] = static_cast<unsigned long long>(a.removed);
    j["max_deviation"] = a.max_dev;
    j["mean_deviation"] = a.removed ? a.sum_dev / static_cast<double>(a.removed) : 0.0;
    if (with_3d)
        j["max_deviation_3d"] = a.max_dev_3d;
    j["max_deviation_vertical"] = a.max_dev_vertical;
    if (a.inf_runs || a.removed_inf) {
        j["inf_runs"] = static_cast<unsigned long long>(a.inf_runs);
        j["removed_inf"] = static_cast<unsigned long long>(a.removed_inf);
    }
}

} // namespace

io::Json summary_json(const ReduceSummary& s, const ReduceOptions& opt) {
    io::Json j = io::Json::object();
    const bool ml = opt.method == ReduceMethod::Mlreg;
    j["method"] = std::string(to_string(opt.method));
    if (opt.method == ReduceMethod::Ulreg || ml) {
        j["gamma"] = opt.gamma;
        j["noise_floor"] = opt.noise_floor;
    } else {
        j["epsilon"] = opt.epsilon;
    }
    j["inf_aware"] = opt.inf_aware;
    j["deviation_metric"] = ml ? "vertical residual from the square's plane"
                               : (vertical_metric(opt.method) ? "vertical" : "3d");
    j["paths_in"] = static_cast<unsigned long long>(s.paths_in);
    j["paths_out"] = static_cast<unsigned long long>(s.paths_out);
    io::Json t = io::Json::object();
    audit_json(t, s.total, false, !ml);
    t["reduction_factor"] =
        s.total.out ? static_cast<double>(s.total.in) / static_cast<double>(s.total.out) : 0.0;
    j["total"] = std::move(t);
    if (ml) {
        j["squares_fitted"] = static_cast<unsigned long long>(s.squares);
        j["selected_points"] = static_cast<unsigned long long>(s.cells);
        j["max_depth"] = s.max_depth;
    }
    if (opt.method == ReduceMethod::Tds2d) {
        j["slabs"] = static_cast<unsigned long long>(s.slabs);
        j["singular"] = static_cast<unsigned long long>(s.singular);
        j["pinned"] = static_cast<unsigned long long>(s.pinned);
        j["max_plane_distance"] = s.max_plane_distance;
        j["mean_plane_distance"] = s.mean_plane_distance;
        j["seconds_select"] = s.seconds_select;
    }
    if (opt.method == ReduceMethod::Dtpss) {
        j["epsilon_units"] = "rad";
        j["candidates"] = static_cast<unsigned long long>(s.dtpss_candidates);
        j["pinned"] = static_cast<unsigned long long>(s.pinned);
        j["tac_evaluations"] = static_cast<unsigned long long>(s.tac_evaluations);
        j["max_removed_tac"] = s.max_removed_tac;
        j["max_hole_deviation"] = s.max_hole_deviation;
        j["mean_hole_deviation"] = s.mean_hole_deviation;
        if (s.fallback_ears)
            j["fallback_ears"] = static_cast<unsigned long long>(s.fallback_ears);
        j["seconds_select"] = s.seconds_select;
    }
    if (s.atds_reference) {
        j["distance_tests"] = s.atds_direct;
        j["distance_tests_literal"] = s.atds_reference;
    }
    if (!s.per_path.empty()) {
        io::Json arr = io::Json::array();
        for (const auto& [label, a] : s.per_path) {
            io::Json p = io::Json::object();
            p["path"] = label;
            audit_json(p, a, ml);
            arr.push_back(std::move(p));
        }
        j["paths"] = std::move(arr);
    }
    return j;
}

} // namespace scanpath
