// scan_frame.hpp: choosing the scanner frame of a scan from --frame and the data (SPEC §9).
//
// Input:   pts     the raw points in world coordinates, acquisition order
//          req     what --frame asked for (core/frame.hpp)
// Output:  the frame, with every part the request left open estimated:
//          view         as given (the rotation completed from the axis)
//          spherical    centre as given (default the world origin, where a scanner's own frame
//                       has it), vertical = world z, azimuth zero at the points' circular mean
//                       azimuth (so the scan does not straddle ±π), r0 = median range
//          cylindrical  axis as given, azimuth zero and r0 as for spherical (radial distance)
//          auto         the candidates xy, view along the least-variance direction of the points,
//                       view along the dominant surface normal (the principal axis of local
//                       normals of up to 4096 sample points), and spherical about the world
//                       origin when the origin lies outside the data; each is scored by the
//                       fraction of steep steps along the scan lines (consecutive points whose
//                       footprint step is below a quarter of their 3-D step: the frame in which
//                       the scan is not a height field shows its scan lines folding onto
//                       themselves) plus the fraction of step pairs that fold back.
//                       Spherical is chosen when at least 70% of the steps are TLS sweep
//                       steps (along one angle by the scan's regular angular step); else the
//                       planar candidate with the lowest score among xy and the view axes more
//                       than 10° from z — xy when its score is within max(0.005, 10%) of it
//                       (walls probed from above are steep in every frame, LiDAR canopy too).
//          report  (optional) the candidates' scores and the choice
// Pre:     finite coordinates.
// Cost:    O(n) for xy and view; O(n) plus O(m k) for the normals (m ≤ 4096 samples, k
//          neighbours from a hash grid of at most 200k points) for auto.
// Determinism: fixed-stride samples, sorted neighbour candidates: the same frame on every
//          machine.
#pragma once

#include "scanpath/core/frame.hpp"
#include "scanpath/io/json.hpp"

#include <array>
#include <vector>

namespace scanpath::geom {

Frame resolve_frame(const std::vector<std::array<double, 3>>& pts, const FrameRequest& req,
                    io::Json* report = nullptr);

// The fraction of consecutive steps that are steep in frame f (footprint step < ¼ of the 3-D
// step), over steps no longer than 3 × the median 3-D step (a sample of at most 1M steps).
double steep_step_fraction(const std::vector<std::array<double, 3>>& pts, const Frame& f);

// The fraction of consecutive step pairs (both no longer than 3 × the median 3-D step) whose
// footprint directions turn back (> 90°): scan lines fold in a frame that is not the
// scanner's (a range image's depth jumps, seen along another axis).
double fold_fraction(const std::vector<std::array<double, 3>>& pts, const Frame& f);

} // namespace scanpath::geom
