// scanpath_split.hpp: path extraction from an unmarked point sequence (SPEC §1, [A] §2).
//
// Input:   points in acquisition order (x y z), input units.
// Output:  a path stream: every point once, in input order, cut into paths; column `inf`
//          when a plate level is set; header stats phi, sigma, phi_z, sigma_z, sigma_xy,
//          precision, tau, z_plate, spacing, path-length figures.
// Rules:   consecutive points p_i, p_{i+1} (projected step l) stay on one path when
//          (1) l ≤ φ — unless the step turns by more than --turn-angle against a reference
//              direction, both long against the x–y noise (beyond [A]: reversals and the
//              90° corners of serpentines, see --help);
//          (2) l > φ and the step is a forward fuzzy collinear continuation (2a)/(2b) with a
//              noise-aware angular tolerance.
//          Then the crossing check removes long (l > φ) edges whose z at a crossing with
//          another path edge deviates from the reciprocal-length mean by more than τ (not
//          where a noisy path crosses itself on a steep wall).
// Cost:    O(n log n) for the statistics (medians), O(n + k) expected for the crossings
//          (a self-crossing walks at most 640 points to see whether the noise explains it).
// Memory:  whole input: about 40 bytes per point plus the crossing grid.
#pragma once

#include "scanpath/core/types.hpp"
#include "scanpath/geom/scan_outline.hpp"
#include "scanpath/io/json.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace spdlog {
class logger;
}

namespace scanpath {

struct SplitOptions {
    double lambda_mm = 4.0;            // decay length of rule (2b), mm
    double tolerance_deg = 5.0;        // base angular tolerance of (2a)/(2b), degrees
    bool break_on_turn = true;         // --break-on-reversal
    double turn_angle_deg = 60.0;      // turn that starts a new path when l ≤ φ, degrees
    double resolve_factor = 8.0;       // steps and reference chords shorter than this × σ_xy
                                       // give no direction (never break by turning); also the
                                       // x–y radius of a self-crossing the noise explains and
                                       // of a point thrown back by the noise
    int reference_points = 5;          // k: at most k points back for the reference direction
    bool noise_aware = true;           // widen the tolerance by the direction uncertainty
    double noise_sigmas = 5.0;         // ... by this many standard deviations of it
    std::optional<double> sigma_xy;    // x–y noise; estimated when absent
    std::optional<double> precision;   // scanner precision (z); estimated when absent
    std::optional<double> tds_epsilon; // data reduced with TDS tolerance ε: τ = 4ε
    double tau_factor = 5.0;           // τ = tau_factor × precision
    bool crossing_check = true;
    std::optional<double> z_plate; // z ≤ z_plate is an ∞-point
    bool plate_auto = false;       // estimate z_plate
    double mm_per_unit = 1.0;
    // The outline and occlusions without a plate (geom/scan_outline.hpp): Auto marks them when
    // no plate marks the outside (--plate auto found none) or the scan is in a scanner frame.
    enum class Outline { Off, On, Auto } outline = Outline::Off;
    bool scanner_frame = false; // the points are in a frame other than xy
    geom::OutlineOptions outline_opt;
};

struct SplitResult {
    std::vector<std::uint32_t> path_start; // index of the first point of each path
    std::vector<std::uint8_t> inf;         // per point
    geom::OutlineMarks outline;            // virtual ∞-points (when the outline is marked)
    StreamHeader header;                   // stats filled in
    io::Json report;
};

// Decide the paths of `pts`. Pure: no I/O.
SplitResult split_paths(const std::vector<std::array<double, 3>>& pts, const SplitOptions& opt,
                        spdlog::logger* log = nullptr);

// Estimate the plate level: the lowest dominant z level with the object clearly above it.
// Returns nullopt when the data show no such level.
std::optional<double> estimate_plate(const std::vector<std::array<double, 3>>& pts,
                                     double precision);

} // namespace scanpath
