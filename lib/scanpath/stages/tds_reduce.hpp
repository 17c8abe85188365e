// tds_reduce.hpp: data reduction of a path stream (SPEC §2, [A] §2.2, [W]).
//
// Input:   a path stream (columns x y z [inf] [feature value] [steiner] [extra...]).
// Output:  a path stream with the relevant points only. Every column of a kept point is copied
//          unchanged (inf, feature, value, steiner, extras), path attributes are copied, the
//          header's stats and history are carried through; stats epsilon= (tds, atdso, atdsz)
//          or gamma= and noise_floor= (ulreg, mlreg), and reduction_method= are set, and the
//          history line appended.
// Rules:   per path; first and last point kept; nothing merged across paths. With an `inf`
//          column (unless inf_aware is off) a path is cut into maximal runs of surface points
//          and of ∞-points; each ∞-run collapses to its first and last point, each surface run
//          is reduced on its own and keeps its first and last point — so the surface points
//          next to every ∞-run stay (TDS∞ for tds; the same rule for atdso/atdsz/ulreg).
//          mlreg pools the surface points of the whole stream and writes one-point paths (the
//          centres of gravity of its quadtree squares), then each ∞-run as a path of its first
//          and last point (kind=inf).
//          2dtds and dtpss select from the surface points of the whole stream at once (the
//          projected Delaunay graph / triangulation of all of them) but keep the path
//          structure: a point stays in its path when selected; the ends of every surface run
//          (path ends, the points next to ∞-runs) are pinned, ∞-runs collapse as above.
// Memory:  per path for tds, atdso, atdsz, ulreg (one path in memory); whole input for mlreg,
//          2dtds, dtpss.
#pragma once

#include "scanpath/core/types.hpp"
#include "scanpath/io/json.hpp"
#include "scanpath/io/output.hpp"
#include "scanpath/io/path_stream.hpp"

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace spdlog {
class logger;
}

namespace scanpath {

enum class ReduceMethod { Tds, Atdso, Atdsz, Ulreg, Mlreg, Tds2d, Dtpss };

std::string_view to_string(ReduceMethod m);
// "tds", "atdso", "atdsz", "ulreg", "mlreg", "2dtds", "dtpss"; throws UsageError otherwise.
ReduceMethod parse_reduce_method(std::string_view name);
bool is_streaming(ReduceMethod m);

struct ReduceOptions {
    ReduceMethod method = ReduceMethod::Tds;
    double epsilon = 0.01;  // tolerance ε, >= 0: input units (tds, atdso, atdsz, 2dtds),
                            // radians of TAC (dtpss)
    double gamma = 0.001;   // correlation tolerance γ, >= 0 (ulreg, mlreg)
    double noise_floor = 0; // s_z at or below it counts as r = 1 (ulreg, mlreg), input units
    bool inf_aware = true;  // cut paths at ∞ transitions (TDS∞); off: ∞ flags ignored
    bool reference = false; // atdso/atdsz: the literal O(k^2) algorithm (same output)
};

// Audit of one path: counts, and the deviation of each removed surface point from the chord
// between its kept neighbours. `max_dev`/`sum_dev` use the method's metric (3D segment
// distance for tds and atdso, vertical for atdsz and ulreg); both metrics are also kept.
struct PathAudit {
    std::size_t in = 0, out = 0;
    std::size_t removed = 0;     // removed surface points (the deviation statistics' count)
    std::size_t removed_inf = 0; // removed ∞-points (not in the deviation statistics)
    std::size_t inf_runs = 0;
    double max_dev = 0, sum_dev = 0;
    double max_dev_3d = 0, max_dev_vertical = 0;
    void add(const PathAudit& o);
};

bool is_whole_set(ReduceMethod m); // 2dtds, dtpss: selection over all paths, paths kept

// Indices (ascending) of the points of `pts` the method keeps. Only the per-path methods.
std::vector<std::size_t> reduce_indices(const std::vector<PathPoint>& pts,
                                        const ReduceOptions& opt);
// Append to keep: the kept indices of the run [b, e) of pts for a per-path method.
void reduce_run(const std::vector<PathPoint>& pts, std::size_t b, std::size_t e,
                const ReduceOptions& opt, std::vector<std::size_t>& keep);

// Reduce one path (not mlreg): out gets in's attributes, the kept points and their extras.
// audit (optional) is filled for this path.
void reduce_path(const Path& in, const ReduceOptions& opt, Path& out, PathAudit* audit = nullptr);

// Deviations of the removed points of pts given the kept indices (ascending, first and last
// included), added to audit (counts in/out included). primary_vertical selects the metric of
// max_dev/sum_dev.
void audit_reduction(const std::vector<PathPoint>& pts, const std::vector<std::size_t>& keep,
                     bool primary_vertical, PathAudit& audit);
bool vertical_metric(ReduceMethod m);

struct ReduceSummary {
    PathAudit total;
    std::size_t paths_in = 0, paths_out = 0;
    std::vector<std::pair<std::string, PathAudit>> per_path; // when requested
    // mlreg
    std::size_t squares = 0, cells = 0;
    int max_depth = 0;
    double max_residual = 0, mean_residual = 0;
    unsigned long long atds_direct = 0, atds_reference = 0;
    // 2dtds
    std::size_t slabs = 0, singular = 0;
    double max_plane_distance = 0, mean_plane_distance = 0;
    // dtpss
    std::size_t dtpss_candidates = 0, tac_evaluations = 0, fallback_ears = 0;
    double max_removed_tac = 0, max_hole_deviation = 0, mean_hole_deviation = 0;
    // 2dtds, dtpss
    std::size_t pinned = 0;
    double seconds_select = 0;
};

// The whole-set selection (2dtds, dtpss) over paths: per path the kept indices (ascending;
// ∞-runs collapsed to their ends, surface-run ends pinned). summary (optional) gets the
// method's statistics (not the audit).
std::vector<std::vector<std::size_t>> select_whole_set(const std::vector<Path>& paths,
                                                       const ReduceOptions& opt,
                                                       ReduceSummary* summary = nullptr);

// The output header: input header + stats + history line.
StreamHeader reduced_header(const StreamHeader& in, const ReduceOptions& opt,
                            const std::string& history);

// The stage. per_path: fill summary.per_path (one entry per input path). progress (optional)
// is called with the input bytes read after each path.
ReduceSummary run_tds_reduce(io::PathReader& in, io::Output& out, const ReduceOptions& opt,
                             const std::string& history, spdlog::logger* log, bool per_path,
                             const std::function<void(std::uint64_t)>& progress = {});

// The stage on paths already in memory (for --target-points, which reads its input once and
// reduces it several times): the same output as run_tds_reduce on their text.
ReduceSummary reduce_paths(const std::vector<Path>& paths, const StreamHeader& header,
                           io::Output& out, const ReduceOptions& opt, const std::string& history,
                           spdlog::logger* log, bool per_path);

// --target-points: the method's tolerance (epsilon; gamma for ulreg and mlreg) at which it
// keeps `target` points ± rel × target. The count falls as the tolerance grows; the search
// brackets the target by factors of 4 from the options' tolerance, then bisects on a log
// scale (at most 80 trial reductions). `reached` is false when no tolerance gives the target
// (more points asked than tolerance 0 keeps, or fewer than the path ends and ∞-run ends that
// every tolerance keeps); `tolerance` is then the nearest one found.
struct ToleranceSearch {
    double tolerance = 0;
    std::size_t points = 0;
    int trials = 0;
    bool reached = false;
};
ToleranceSearch search_tolerance(const std::vector<Path>& paths, const StreamHeader& header,
                                 ReduceOptions opt, std::size_t target, double rel = 0.01);
bool tolerance_is_gamma(ReduceMethod m); // ulreg, mlreg

// The --report "reduction" object.
io::Json summary_json(const ReduceSummary& s, const ReduceOptions& opt);

} // namespace scanpath
