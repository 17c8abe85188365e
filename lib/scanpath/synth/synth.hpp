// synth.hpp: synthetic digitizer scans with ground truth, for tests and benchmarks.
//
// A scan is a sequence of points sampled along straight scan lines over a height field
// (an object standing on a base plate at z = 0), emitted in acquisition order with no path
// markers, plus the truth a splitter / bend detector / trimmer must recover: the true path
// (scan line) of every point, which points are off the object (∞-points on the plate), the
// true crease curves and the true footprint outline. docs/generator.md describes the objects,
// strategies and file formats.
//
// Units: mm throughout. All objects are height fields over the x-y plane; the plate is z = 0.
// Vertical walls are modelled as steep but finite (kWallAngleDeg from the horizontal), so
// scan lines climb them and every crease lies on the surface (docs/generator.md, "Walls").
//
// Determinism: the output depends only on the ScanSpec (seed included): randomness comes from
// std::mt19937_64 through our own [0,1) mapping and Box-Muller (rng.hpp), never from
// std::*_distribution. Build with -ffp-contract=off (the project default).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace scanpath::synth {

// Steepness of every "vertical" wall (cylinder sides, risers, roof walls, cut faces), degrees
// from the horizontal. A wall of height h occupies a band h / tan(84°) ≈ 0.105 h wide.
inline constexpr double kWallAngleDeg = 84.0;

enum class Object { Cylinders, TorusCut, CTorus, Roof, Piston, Steps, Plane };

// Acquisition order. Raster, ZigZag and Meander scan lines parallel to x; Oblique and
// CrossRaster use ScanSpec::angle_deg.
enum class Strategy { Raster, ZigZag, Oblique, Meander, CrossRaster };

// How the along-line spacing is measured.
//   ArcLength: equal 3D arc length along the surface profile (a touch probe moving at constant
//              speed; steep walls get many points with tiny x-y steps). Default.
//   Projected: equal x-y distance (a laser line scanner; walls get few points).
enum class Sampling { ArcLength, Projected };

struct ScanSpec {
    Object object = Object::Cylinders;
    Strategy strategy = Strategy::Raster;
    std::size_t target_points = 50000; // approximate point count; spacing derived from it
    double spacing = 0;      // along-line sample spacing (mm, > 0); 0 = derive from target_points
    double line_spacing = 0; // distance between lines (mm, > 0); 0 = derive (2.5 x spacing)
    double angle_deg = 30;   // line direction for Oblique and CrossRaster (from the x axis, deg);
                             // CrossRaster adds a second raster at angle_deg + 90
    double noise_xy = 0;     // Gaussian sigma added to x and to y (mm, >= 0)
    double noise_z = 0;      // Gaussian sigma added to z (mm, >= 0)
    bool nonuniform = false; // vary the along-line spacing by about +-40% (smooth + random)
    Sampling sampling = Sampling::ArcLength;
    double clip_radius = 0; // > 0: scan only inside the disc of this radius (mm) about the centre
                            // of the object's scan region (a boundary-limited digitizer scan)
    std::uint64_t seed = 1;
};

enum CurveKind : int { kLower = -1, kBoundary = 0, kUpper = 1 };

struct Curve {
    int kind = 0;        // +1 upper (convex ridge), -1 lower (concave valley / foot), 0 boundary
    bool closed = false; // closed: the last point connects to the first (not repeated)
    std::vector<std::array<double, 3>> pts; // on the true surface (height(x, y) == z)
    std::string label;                      // e.g. "cyl0-rim"; informational only
};

namespace detail {
class Shape; // objects.hpp
}

struct Scan {
    std::vector<std::array<double, 3>> points;  // acquisition order, with noise
    std::vector<std::uint32_t> path_id;         // true path (scan line) per point, 0, 1, 2, ...;
                                                // a new id = a true path break
    std::vector<std::uint8_t> inf;              // 1 = point is off the object (on the base plate)
    std::vector<Curve> creases;                 // true crease curves with kind
    std::vector<Curve> outline;                 // true footprint boundary, kind 0
    double z_plate = 0;                         // plate level (inf points: z = z_plate + noise)
    double spacing = 0, line_spacing = 0;       // what was used (mm)
    ScanSpec spec;                              // the request, with spacings filled in
    std::shared_ptr<const detail::Shape> shape; // the object (shared, immutable)

    // True surface height at (x, y), mm; z_plate off the object.
    double height(double x, double y) const;
    // True footprint test: height(x, y) > z_plate. Consistent with `inf` by construction
    // (evaluated at the noise-free sample position).
    bool on_object(double x, double y) const;
    // Number of true paths (max path_id + 1; 0 for an empty scan).
    std::size_t path_count() const;
};

// generate_scan: sample an object along scan lines.
//
// Input:   spec  object, strategy, density, noise, seed (see ScanSpec)
// Output:  the scan and its ground truth. Every path has >= 2 points. Points are emitted line
//          after line; within a line at the spacing, the line's last point exactly at its end.
// Pre:     target_points >= 100 unless spacing > 0; spacing, line_spacing, noise >= 0; finite
// Throws:  UsageError (core/errors.hpp) on a bad spec
// Cost:    O(points) time and memory; about 10 height evaluations per point
// Determinism: identical output for identical spec on every IEEE-754 machine with the same libm
Scan generate_scan(const ScanSpec& spec);

// The "piston" reference scan: the piston top raster-scanned to about 11,314 points (the size
// of the piston data set in [W]), 5 um noise in z, exact x-y (a tactile digitizer commands
// its x-y positions), seed 1.
ScanSpec piston_wfig2();

// Names used by the CLI and the truth header: "cylinders", "torus-cut", "c-torus", "roof",
// "piston", "steps", "plane"; "raster", "zigzag", "oblique", "meander", "cross-raster"; "arc",
// "projected".
std::string_view to_string(Object o);
std::string_view to_string(Strategy s);
std::string_view to_string(Sampling s);
// Inverse of to_string; throws UsageError naming the accepted values.
Object parse_object(std::string_view name);
Strategy parse_strategy(std::string_view name);
Sampling parse_sampling(std::string_view name);
std::string_view to_string_kind(int kind); // "upper", "lower", "boundary"

} // namespace scanpath::synth
