// frame.hpp: the scanner frame — the coordinates in which a scan is a height field (SPEC §9).
//
// [A] takes the scan to be a height field over world x–y. A scanner sees a height field in its
// own frame: a tactile probe or a range camera along its view axis, a terrestrial laser scanner
// (TLS) about its own centre, a turntable scanner about its axis. Every stage of the pipeline
// works on frame coordinates (u, v, h) — footprint u, v and height h — exactly as it worked on
// (x, y, z): scanpath-split maps the world points into the frame and records the frame in the
// stream header, the later stages carry the header unchanged, and trim-boundary maps the mesh
// and its boundary back to world coordinates.
//
//   xy           u = x, v = y, h = z (the identity; nothing is written to the header)
//   view         a planar projection along the view axis a (pointing from the object towards
//                the scanner): u = e1·p, v = e2·p, h = a·p, with e1, e2 ⟂ a
//   spherical    about the scanner centre o with vertical axis e3: azimuth θ about e3 (zero
//                along e1), elevation φ above the e1–e2 plane, range ρ = |p − o|;
//                u = r0 θ, v = r0 φ (arc length at the median range r0), h = −ρ
//   cylindrical  about an axis through o along e3: θ about e3 (zero along e1), t along e3,
//                ρ the distance from the axis; u = r0 θ, v = t, h = ρ (seen from outside)
//
// Header (stream stats, shortest round-trip numbers, so the inverse is the same on every
// machine): frame=view|spherical|cylindrical, frame_origin=ox,oy,oz,
// frame_rotation=r00,r01,…,r22 (rows e1, e2, e3), frame_scale=r0.
#pragma once

#include "scanpath/core/types.hpp"

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace scanpath {

enum class FrameKind { Xy, View, Spherical, Cylindrical };

struct Frame {
    using P3 = std::array<double, 3>;
    FrameKind kind = FrameKind::Xy;
    P3 origin{0, 0, 0};
    std::array<double, 9> rotation{1, 0, 0, 0, 1, 0, 0, 0, 1}; // rows e1, e2, e3
    double scale = 1; // r0: spherical and cylindrical footprints are arc lengths at r0

    bool identity() const { return kind == FrameKind::Xy; }

    // World → frame (u, v, h) and back. to_world(to_frame(p)) == p up to rounding (a few ulp
    // of |p − o|). Pre: finite input.
    P3 to_frame(const P3& p) const;
    P3 to_world(const P3& q) const;

    // The header statistics of this frame (nothing for xy), and the frame a header records
    // (xy when it records none). read() throws std::invalid_argument naming the offending
    // statistic when they are malformed.
    void write(StreamHeader& h) const;
    static Frame read(const StreamHeader& h);

    // "xy", "view:ax,ay,az", "spherical:ox,oy,oz", "cylindrical:ox,oy,oz,ax,ay,az" (what
    // --frame accepts), shortest round-trip numbers.
    std::string describe() const;
    const char* kind_name() const;
    P3 axis() const; // e3 (the view axis, the vertical, the cylinder axis)
};

// What --frame asks for. Given parts are used as they are; the rest is estimated from the data.
struct FrameRequest {
    enum class Kind { Xy, View, Spherical, Cylindrical, Auto } kind = Kind::Xy;
    bool have_origin = false;
    Frame::P3 origin{0, 0, 0};
    bool have_axis = false;
    Frame::P3 axis{0, 0, 1};
};

// Parse --frame: xy | view:AX,AY,AZ | auto | spherical | spherical:X,Y,Z |
// cylindrical:X,Y,Z,AX,AY,AZ. Throws UsageError naming what is wrong.
FrameRequest parse_frame_request(std::string_view text);

// A frame on its own (rotation completed from one axis, deterministic).
Frame view_frame(const Frame::P3& axis);
Frame spherical_frame(const Frame::P3& origin, const Frame::P3& up, double azimuth_zero, double r0);
Frame cylindrical_frame(const Frame::P3& origin, const Frame::P3& axis, double azimuth_zero,
                        double r0);

// Map points into the frame in place (nothing for xy). Cost O(n).
void to_frame(const Frame& f, std::vector<std::array<double, 3>>& pts);
// Map path points (x y z) into the frame in place, flags kept (nothing for xy).
void to_frame(const Frame& f, std::vector<PathPoint>& pts);
// Map path points (x y z holding u v h) back to world coordinates in place (nothing for xy).
void to_world(const Frame& f, std::vector<PathPoint>& pts);

} // namespace scanpath
