// truth_io.hpp: text formats of a synthetic scan and its ground truth (docs/generator.md).
//
//   points   "x y z" per line, acquisition order, no header (what a digitizer writes)
//   .truth   "# scanpath-truth v1 key=value ..." header line, "# columns: path_id inf", then
//            one "path_id inf" row per point, in point order
//   curves   GMT multisegment: "# scanpath-paths v1", "# columns: x y z", then per curve
//            "> kind=upper|lower|boundary closed=0|1 label=NAME" and its "x y z" rows
//            (a closed curve does not repeat its first vertex)
//
// Numbers: shortest round-trip text (io::append_number), locale-free, -0 written as 0.
// Readers parse with std::from_chars (io::LineReader, io::split_fields), accept space, tab,
// comma or ';' separators and '#'/'%' comments, and throw InputError{file, line}.
#pragma once

#include "scanpath/io/output.hpp"
#include "scanpath/synth/synth.hpp"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace scanpath::synth {

// Write the points as "x y z" lines, coordinates divided by `mm_per_unit` (1 = mm).
// Memory: O(1) beyond the scan (flushes every MiB). Throws OutputError on write failure.
void write_points_xyz(io::Output& out, const Scan& scan, double mm_per_unit = 1.0);

// Write the .truth file: the header line (object, strategy, sampling, points, paths, units,
// spacing, line_spacing, angle_deg, noise_xy, noise_z, nonuniform, z_plate, seed; lengths in
// `units`), "# columns: path_id inf", then one row per point.
void write_truth(io::Output& out, const Scan& scan, const std::string& units = "mm",
                 double mm_per_unit = 1.0);

// Write curves (creases or outline) in the GMT multisegment format above.
void write_curves(io::Output& out, const std::vector<Curve>& curves, double mm_per_unit = 1.0);

// The same three formats into a string (tests, small scans).
std::string points_xyz_text(const Scan& scan);
std::string truth_text(const Scan& scan);
std::string curves_text(const std::vector<Curve>& curves);

struct Truth {
    std::map<std::string, std::string> header; // key=value pairs of the header line
    std::vector<std::uint32_t> path_id;
    std::vector<std::uint8_t> inf;
};

// Read a .truth file written by write_truth ("-" = stdin).
// Throws: InputError on a missing header or a malformed row.
Truth read_truth(const std::string& file);

// Read a curve file written by write_curves ("-" = stdin): kind, closed and label from the
// '>' lines (other keys ignored). Throws: InputError on malformed lines.
std::vector<Curve> read_curves(const std::string& file);

} // namespace scanpath::synth
