// path_filter.hpp: noise filters for scan paths that keep sharp bends (SPEC §3, [A] §3).
//
// Input:   a path stream (columns x y z, optional inf and others, carried through unchanged);
//          header stats phi sigma phi_z sigma_z from scanpath-split (the raw data's
//          statistics). Without them (a plain GMT file) they are computed from the input's
//          within-path steps, with a warning, and written into the output header.
// Output:  the same stream with filtered x, y (adaptive limited gravitation filter,
//          geom/filter_gravitation.hpp) and/or z (adaptive low-pass/median combination,
//          geom/filter_lp_median.hpp), same paths, same points, same columns and attributes;
//          header stats and history carried, this tool's history line appended.
// Rules:   per path, each maximal run of non-∞ points is filtered on its own: ∞-points are
//          never moved and never enter a window, and the first and last point of every run
//          (the path's ends, the last surface points before/after an ∞-run) stay fixed. In
//          each iteration both filters are computed from that iteration's input (so x–y and z
//          filtering commute for one iteration).
// Memory:  per path (streaming); whole input when the statistics must be computed.
#pragma once

#include "scanpath/core/types.hpp"
#include "scanpath/geom/filter_gravitation.hpp"
#include "scanpath/geom/filter_lp_median.hpp"
#include "scanpath/geom/profile_stats.hpp"
#include "scanpath/io/json.hpp"
#include "scanpath/io/output.hpp"
#include "scanpath/io/path_stream.hpp"

#include <string>
#include <vector>

namespace spdlog {
class logger;
}

namespace scanpath {

struct PathFilterOptions {
    bool xy = true;               // run the x–y filter
    bool z = true;                // run the z filter
    int iterations = 1;           // passes (≥ 0)
    bool plain = false;           // plain Laplacian / plain low-pass for comparison
    double d_a_mm = 0.025;        // ϕ_dist: full adaption up to this step, mm
    double d_b_mm = 0.075;        // ϕ_dist: no adaption from this step on, mm
    double window_phi = 3.0;      // z window length in multiples of φ
    double zeta_low = 0.1;        // ϕ_Δz: pure low-pass up to zeta_low · φ_z
    double zeta_high = 1.0;       // ϕ_Δz: pure median from zeta_high · φ_z on
    double slope_window = 0.34;   // slope-adaptive z window (geom::LpMedianParams::min_fraction)
                                  // with r = sigma_xy / precision from the header, where the
                                  // noise is measurable (precision > 1% of phi), not with
                                  // plain; 1 = [A]
    double max_shift = 3.0;       // z moves by at most this x the header's precision, x-y by
                                  // at most this x sigma_xy (the split's noise estimates); 0
                                  // or no such stat: no limit
    bool recompute_stats = false; // ignore the header's φ, σ, φ_z, σ_z (whole-input memory)
    double mm_per_unit = 1.0;     // the data's unit in mm (--units)
    std::string units;            // written to the header's units stat when not empty
};

struct PathFilterParams {
    bool xy = true, z = true;
    int iterations = 1;
    geom::GravitationParams grav;
    geom::LpMedianParams lpm;
};

// The per-path parameters for the given raw-data statistics; `precision` is the header's
// noise estimate (0: unknown, no limit on the z shift).
PathFilterParams make_path_filter_params(const PathFilterOptions& opt,
                                         const geom::ProfileStats& stats, double precision = 0,
                                         double sigma_xy = 0);

struct PathFilterScratch {
    std::vector<PathPoint> buf;
    geom::LpMedianScratch lpm;
};

// filter_path: filter one path in place (pure; see the rules above).
void filter_path(Path& path, const PathFilterParams& params, PathFilterScratch& scratch);

struct PathFilterSummary {
    std::uint64_t paths = 0, points = 0, inf_points = 0;
    double max_xy_shift = 0, max_z_shift = 0, rms_z_shift = 0;
};

// run_path_filter: the whole tool on streams. `history` is appended to the header history.
PathFilterSummary run_path_filter(io::PathReader& in, io::Output& out, const PathFilterOptions& opt,
                                  const std::string& history, spdlog::logger& log,
                                  io::Json* report = nullptr);

} // namespace scanpath
