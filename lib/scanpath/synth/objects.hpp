// objects.hpp: the synthetic test objects as height fields with analytic ground truth.
//
// Internal to scanpath::synth (generate_scan and the tests use it); the public entry points are
// in synth.hpp. Every object is a height field z = height(x, y) >= 0 over the x-y plane, the
// plate at z = 0. Walls are steep, not vertical: a wall of height h falls at kWallAngleDeg from
// its top edge and meets the plate h / tan(kWallAngleDeg) further out, so both its top edge
// (upper crease) and its foot (lower crease, the outline) are on the surface.
//
// Curves: vertices at most kCurveStep apart (3D), every vertex on the surface up to rounding
// (|height(x, y) - z| < 1e-9 mm); closed curves do not repeat their first vertex.
#pragma once

#include "scanpath/synth/synth.hpp"

#include <memory>
#include <vector>

namespace scanpath::synth::detail {

inline constexpr double kCurveStep = 0.5; // mm, max vertex distance along truth curves
inline constexpr double kMargin = 5.0;    // mm of plate scanned around the footprint

// tan(kWallAngleDeg): height drop per mm of x-y distance on a wall.
double wall_slope();

struct Rect {
    double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

class Shape {
public:
    virtual ~Shape() = default;
    // True surface height at (x, y), mm; 0 (the plate) off the object; never negative.
    virtual double height(double x, double y) const = 0;
    // The axis-aligned region the scan lines cover (footprint bounding box plus kMargin).
    virtual Rect scan_region() const = 0;
    // True crease curves, kind +1 / -1; feet of walls included as lower creases.
    virtual std::vector<Curve> creases() const = 0;
    // Footprint boundary (height > 0 inside), closed curves of kind 0; empty for Plane.
    virtual std::vector<Curve> outline() const = 0;
};

// make_shape: the fixed geometry of each Object (parameters in objects.cpp and
// docs/generator.md). Never null.
std::shared_ptr<const Shape> make_shape(Object object);

// Polyline helpers shared by the objects (exposed for the unit tests).
// densify: insert vertices on straight 3D segments so no edge exceeds max_step (> 0).
std::vector<std::array<double, 3>> densify(const std::vector<std::array<double, 3>>& pts,
                                           bool closed, double max_step);

} // namespace scanpath::synth::detail
