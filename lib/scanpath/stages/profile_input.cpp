#include "scanpath/stages/profile_input.hpp"

#include <spdlog/spdlog.h>

namespace scanpath {

ProfileInput open_profile_input(io::PathReader& in, bool recompute, const std::string& units,
                                spdlog::logger& log) {
    ProfileInput r;
    r.header = in.header();
    if (auto hs = geom::profile_stats_from_header(r.header); hs && !recompute) {
        r.stats = *hs;
    } else {
        r.batch = true;
        r.all = in.read_all();
        geom::ProfileStatsAccumulator acc;
        for (const auto& p : r.all)
            acc.add_path(p.points);
        r.stats = acc.result();
        const auto& st = r.stats;
        if (!recompute)
            log.warn("input has no phi/sigma/phi_z/sigma_z statistics (not from scanpath-split?): "
                     "computed them from its within-path steps (phi={} phi_z={}); memory is the "
                     "whole input",
                     st.phi, st.phi_z);
        else
            log.info("recomputed statistics: phi={} sigma={} phi_z={} sigma_z={}", st.phi, st.sigma,
                     st.phi_z, st.sigma_z);
        geom::set_profile_stats(r.header, st);
    }
    if (!units.empty())
        r.header.set_stat("units", units);
    return r;
}

} // namespace scanpath
