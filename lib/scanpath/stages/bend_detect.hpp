// bend_detect.hpp: fuzzy detection of sharp bends along scan paths (SPEC §4, [A] §4).
//
// Input:   a path stream (columns x y z, optional inf, others carried through); header stats
//          phi sigma phi_z sigma_z of the raw data (computed from the input with a warning
//          when absent, as in path-filter).
// Output:  the same paths and points with columns `feature value` (kind −1/0/+1 and the final
//          valuation fv of each feature point, 0 elsewhere); with --all-valuations also the
//          extra columns av cv uv nv (signed: > 0 upper, < 0 lower; nv is the point's stronger
//          channel). Existing feature/value columns are overwritten, existing av cv uv nv
//          columns dropped unless recomputed. Header stats and history carried, history line
//          appended.
// Method:  geom/bend_valuation.hpp (valuations, reinforcement) and geom/bend_selection.hpp
//          (selection intervals, fv). All mm constants are scaled by --units.
// Memory:  per path (streaming); whole input when the statistics must be computed.
#pragma once

#include "scanpath/core/types.hpp"
#include "scanpath/geom/bend_selection.hpp"
#include "scanpath/geom/bend_valuation.hpp"
#include "scanpath/geom/profile_stats.hpp"
#include "scanpath/io/json.hpp"
#include "scanpath/io/output.hpp"
#include "scanpath/io/path_stream.hpp"

#include <optional>
#include <string>

namespace spdlog {
class logger;
}

namespace scanpath {

struct BendDetectOptions {
    geom::BendParams params;       // max_gap, max_dz and mm_per_unit filled by the stage
    std::optional<double> max_gap; // default φ + σ (input units)
    std::optional<double> max_dz;  // default φ_z + σ_z (input units)
    bool all_valuations = false;
    bool recompute_stats = false;
    bool filter_z = false; // detect on a z-filtered copy (path-filter's z filter,
                           // default options), write the unfiltered z
    double mm_per_unit = 1.0;
    std::string units;    // written to the header's units stat when not empty
    unsigned threads = 0; // 1: one thread; N: N - 1 workers beside the reader/writer; 0: 2
};

// The per-path parameters for the given raw-data statistics.
geom::BendParams make_bend_params(const BendDetectOptions& opt, const geom::ProfileStats& st);

struct BendDetectSummary {
    std::uint64_t paths = 0, points = 0, upper = 0, lower = 0;
};

BendDetectSummary run_bend_detect(io::PathReader& in, io::Output& out, const BendDetectOptions& opt,
                                  const std::string& history, spdlog::logger& log,
                                  io::Json* report = nullptr);

} // namespace scanpath
