// profile_input.hpp: the input side shared by the profile stages (path-filter, bend-detect):
// the raw-data statistics φ, σ, φ_z, σ_z from the stream header, or — for a stream without
// them (a plain GMT file) or with recompute requested — computed from the within-path steps of
// the whole input, which is then held in memory.
//
// Input:   in         the path reader, header already read
//          recompute  ignore the header's statistics
//          units      written to the header's units stat when not empty
// Output:  the statistics, the header to write (stats set when computed), and, when the input
//          had to be read, all its paths (batch = true); otherwise stream with in.next().
#pragma once

#include "scanpath/core/types.hpp"
#include "scanpath/geom/profile_stats.hpp"
#include "scanpath/io/path_stream.hpp"

#include <string>
#include <vector>

namespace spdlog {
class logger;
}

namespace scanpath {

struct ProfileInput {
    StreamHeader header;
    geom::ProfileStats stats;
    bool batch = false;
    std::vector<Path> all;
};

ProfileInput open_profile_input(io::PathReader& in, bool recompute, const std::string& units,
                                spdlog::logger& log);

} // namespace scanpath
