#include "scanpath/stages/path_filter.hpp"

#include "scanpath/core/errors.hpp"
#include "scanpath/stages/profile_input.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

namespace scanpath {

PathFilterParams make_path_filter_params(const PathFilterOptions& opt, const geom::ProfileStats& st,
                                         double precision, double sigma_xy) {
    if (opt.iterations < 0)
        throw UsageError("--iterations must be >= 0");
    if (!(opt.mm_per_unit > 0))
        throw UsageError("bad unit scale");
    if (!(opt.max_shift >= 0))
        throw UsageError("--max-shift must be >= 0");
    PathFilterParams p;
    p.xy = opt.xy;
    p.z = opt.z;
    p.iterations = opt.iterations;
    p.grav.d_a = opt.d_a_mm / opt.mm_per_unit;
    p.grav.d_b = opt.d_b_mm / opt.mm_per_unit;
    p.grav.phi = st.phi;
    p.grav.plain = opt.plain;
    p.lpm.half_window = 0.5 * opt.window_phi * st.phi;
    p.lpm.phi_z = st.phi_z;
    p.lpm.zeta_low = opt.zeta_low;
    p.lpm.zeta_high = opt.zeta_high;
    p.lpm.plain = opt.plain;
    if (precision > 0 && std::isfinite(precision))
        p.lpm.max_shift = opt.max_shift * precision;
    if (sigma_xy > 0 && std::isfinite(sigma_xy) && !opt.plain)
        p.grav.max_shift = opt.max_shift * sigma_xy;
    if (!(opt.slope_window > 0) || opt.slope_window > 1)
        throw UsageError("--slope-window must be in (0, 1]");
    // Slope-adaptive window only where the noise is measurable (noise-free scans keep [A]'s
    // window, which the shift limit then keeps from moving anything).
    if (opt.slope_window < 1 && !opt.plain && noise_measurable(precision, st.phi) && sigma_xy > 0 &&
        std::isfinite(sigma_xy)) {
        p.lpm.min_fraction = opt.slope_window;
        p.lpm.xy_over_z = sigma_xy / precision;
    }
    return p;
}

void filter_path(Path& path, const PathFilterParams& prm, PathFilterScratch& s) {
    auto& pts = path.points;
    const std::size_t n = pts.size();
    if (n < 3 || (!prm.xy && !prm.z))
        return;
    for (int it = 0; it < prm.iterations; ++it) {
        s.buf = pts; // Jacobi: out starts as a copy, runs write their interior
        std::size_t b = 0;
        bool changed = false;
        while (b < n) {
            if (pts[b].inf) {
                ++b;
                continue;
            }
            std::size_t e = b + 1;
            while (e < n && !pts[e].inf)
                ++e;
            if (e - b >= 3) {
                if (prm.xy)
                    geom::filter_gravitation_xy(pts, b, e, prm.grav, s.buf);
                if (prm.z)
                    geom::filter_lp_median_z(pts, b, e, prm.lpm, s.buf, s.lpm);
                changed = true;
            }
            b = e;
        }
        if (!changed)
            return;
        pts.swap(s.buf);
    }
}

PathFilterSummary run_path_filter(io::PathReader& in, io::Output& out, const PathFilterOptions& opt,
                                  const std::string& history, spdlog::logger& log,
                                  io::Json* report) {
    ProfileInput pin = open_profile_input(in, opt.recompute_stats, opt.units, log);
    StreamHeader& h = pin.header;
    const geom::ProfileStats& st = pin.stats;
    const bool batch = pin.batch;
    std::vector<Path>& all = pin.all;
    const double precision = h.stat_number("precision").value_or(0.0);
    const double sigma_xy = h.stat_number("sigma_xy").value_or(0.0);
    const PathFilterParams prm = make_path_filter_params(opt, st, precision, sigma_xy);
    if (prm.z && opt.max_shift > 0 && !(prm.lpm.max_shift > 0))
        log.info("no precision stat in the header: the z shift is not limited");
    if (prm.xy && !(st.phi > 0))
        log.warn("phi is 0: the x-y filter's attraction is off (nu = 0)");
    log.info("x-y filter: {}, d_a={} d_b={} phi={}; z filter: {}, window={} (flat: x {}, "
             "sigma_xy/precision {}) phi_z={} max shift={}; {} iteration(s)",
             prm.xy ? (opt.plain ? "plain Laplacian" : "limited gravitation") : "off", prm.grav.d_a,
             prm.grav.d_b, st.phi,
             prm.z ? (opt.plain ? "plain low-pass" : "low-pass/median") : "off",
             2 * prm.lpm.half_window, prm.lpm.min_fraction, prm.lpm.xy_over_z, st.phi_z,
             prm.lpm.max_shift, prm.iterations);
    h.history.push_back(history);
    io::PathWriter writer(out, h);

    PathFilterSummary sum;
    PathFilterScratch scratch;
    double sq_z = 0;
    std::vector<PathPoint> before;
    auto process = [&](Path& p) {
        before = p.points;
        filter_path(p, prm, scratch);
        ++sum.paths;
        sum.points += p.points.size();
        for (std::size_t i = 0; i < p.points.size(); ++i) {
            const auto &a = before[i], &b = p.points[i];
            if (b.inf)
                ++sum.inf_points;
            sum.max_xy_shift = std::max(sum.max_xy_shift, std::hypot(b.x - a.x, b.y - a.y));
            const double dz = std::fabs(b.z - a.z);
            sum.max_z_shift = std::max(sum.max_z_shift, dz);
            sq_z += dz * dz;
        }
        writer.write(p);
    };
    if (batch) {
        for (auto& p : all)
            process(p);
    } else {
        Path p;
        while (in.next(p))
            process(p);
    }
    writer.finish();
    sum.rms_z_shift = sum.points ? std::sqrt(sq_z / static_cast<double>(sum.points)) : 0;
    log.info("{} paths, {} points; max x-y shift {}, max z shift {}, rms z shift {}", sum.paths,
             sum.points, sum.max_xy_shift, sum.max_z_shift, sum.rms_z_shift);
    if (report) {
        auto& R = (*report)["filter"];
        R["paths"] = static_cast<unsigned long long>(sum.paths);
        R["points"] = static_cast<unsigned long long>(sum.points);
        R["inf_points"] = static_cast<unsigned long long>(sum.inf_points);
        R["phi"] = st.phi;
        R["phi_z"] = st.phi_z;
        R["max_shift"] = prm.lpm.max_shift;
        R["stats_from_header"] = !batch;
        R["max_xy_shift"] = sum.max_xy_shift;
        R["max_z_shift"] = sum.max_z_shift;
        R["rms_z_shift"] = sum.rms_z_shift;
    }
    return sum;
}

} // namespace scanpath
