// tls_io.hpp: text formats of a scanner-scene scan and its ground truth (docs/scan-scenes.md,
// "Scanner scenes"). Lengths are divided by `mm_per_unit` (1 = mm); angles in radians.
//
//   points    "x y z" per return, acquisition order, no header (as write_points_xyz)
//   .truth    the header line of truth_io.hpp ("# scanpath-truth v1 object=<scene>
//             scanner=tls|range ..."), "# columns: path_id inf", one row per point; inf = 1
//             marks a mixed pixel (on no true surface). read_truth reads it.
//   .returns  "# scanpath-returns v1 object=<scene> points=N segments=M",
//             "# columns: segment surface", one row per point: the segment id (path breaks
//             plus interruptions, tls.hpp) and the face id hit (0 = mixed pixel)
//   .scene    "# scanpath-scene v1 object=<scene> units=U", then one record per line:
//               scanner tls OX OY OZ FX FY FZ LX LY LZ UX UY UZ STEP   (position, forward,
//                       left, up; STEP in rad)
//               scanner range OX OY OZ VX VY VZ UX UY UZ WX WY WZ STEP (grid origin, view,
//                       row axis u, row step axis w; STEP in units)
//               sphere ID LABEL CX CY CZ R
//               rect ID LABEL PX PY PZ AX AY AZ BX BY BZ NX NY NZ      (p + u a + v b,
//                       u, v in [0, 1]; outward normal n)
//               adjacent ID ID
//   .creases, .silhouette  curves as write_curves (truth_io.hpp)
// Numbers: io::append_number (shortest round trip).
#pragma once

#include "scanpath/synth/tls.hpp"

#include <string>

namespace scanpath::synth {

// scene_points_text / scene_truth_text / scene_returns_text / scene_text: the formats above
// as text, one line per point or record.
// Input:   s the scan; units the name written in the headers; mm_per_unit its size in mm
// Output:  the file's text (the tool writes it through io::Output: temporary, then rename)
// Cost:    O(points) time and memory (about 40 bytes a point)
// Determinism: shortest round-trip numbers; the bytes depend only on s and the arguments
std::string scene_points_text(const SceneScan& s, double mm_per_unit = 1.0);
std::string scene_truth_text(const SceneScan& s, const std::string& units = "mm",
                             double mm_per_unit = 1.0);
std::string scene_returns_text(const SceneScan& s);
std::string scene_text(const SceneScan& s, const std::string& units = "mm",
                       double mm_per_unit = 1.0);

} // namespace scanpath::synth
