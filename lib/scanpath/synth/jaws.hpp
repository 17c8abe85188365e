// jaws.hpp: generated two-part meshes for mesh-segment, with ground truth — two jaws (an upper
// and a lower body) meeting along a wavy, interlocking interface.
//
// A closed drum (radius R, height H, axis +z; optional flat caps, else two boundary holes)
// whose side wall is an upper and a lower body meeting along the interface z = w(θ):
//   w(θ) = A sin(kθ)                       (wave = Sine)
//   w(θ) = A (2/π) asin(sin(kθ))           (wave = Cusp: straight flanks, pointed cusps at ±A)
//   wall radius r(θ, z) = R − D f(θ) exp(−(t/s)²)
//                           + C f(θ) [exp(−((t−t0)/c)²) + exp(−((t+t0)/c)²)],  t = z − w(θ):
//   a Gaussian crevice (depth D, half-width s) flanked by two convex crowns (height C at
//   t = ±t0, width c).
//   f(θ) = 1 (an open crevice), except
//     - on [closed_from, closed_to], where it fades smoothly to 0: a closed crevice (smooth
//       wall) that only the graph cut can find;
//     - in `contact_zones` zones of width contact_span (radians, evenly spaced from
//       contact_start), where it fades to contact_level: the jaws touch, a shallow seam.
// Wall vertices on an n_theta × n_z grid in (θ, z), jittered by ±jitter cells (seeded
// mt19937_64, synth/rng.hpp); caps triangulated in concentric rings of decreasing count.
// Ground truth: a wall face is upper when its centroid in (θ, z) has t > 0; cap faces are
// upper (top) or lower (bottom). The true interface is the curve t = 0 on the smooth surface.
// Units: mm. Determinism: the mesh depends only on the spec (seed included).
#pragma once

#include "scanpath/core/mesh_data.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace scanpath::synth {

using P3 = std::array<double, 3>;

enum class JawWave { Sine, Cusp };

struct JawsSpec {
    double radius = 10, height = 12;
    int n_theta = 160, n_z = 30;
    double amplitude = 1.5; // A
    int lobes = 5;          // k
    JawWave wave = JawWave::Sine;
    double depth = 1.0;                    // D
    double width = 0.8;                    // s
    double crown = 0.4;                    // C
    double crown_offset = 1.6;             // t0
    double crown_width = 0.6;              // c
    double closed_from = 0, closed_to = 0; // θ range in radians; empty = crevice open all round
    int contact_zones = 0;                 // zones where the jaws touch
    double contact_span = 0.6;             // their width, radians
    double contact_start = 0.3;            // the first zone's start, radians
    double contact_level = 0.15;           // crevice and crowns scaled to this there
    // Teeth (0 = none): `teeth` crowns around the drum, the radius scaled by
    //   m(θ, z) = taper(z) · (1 − neck · n(θ) · (0.5 + 0.5 · rootness(z)))
    // with n(θ) = sin²(teeth·θ/2) (0 at a tooth's middle, 1 between two teeth), taper(z) = 1
    // within crown_height of the interface plane z = 0 and falling linearly to apex_ratio at
    // z = ±H/2 (the roots), rootness(z) = the same ramp from 0 to 1; the caps follow the
    // end radius.
    int teeth = 0;
    double neck = 0.25;       // interdental narrowing (fraction of the radius)
    double crown_height = 3;  // |z| up to which the crowns keep their width
    double apex_ratio = 0.35; // radius at the root ends, fraction
    double jitter = 0.2;      // of a cell
    bool caps = true;
    std::uint64_t seed = 1;
};

struct JawsMesh {
    JawsSpec spec;
    MeshData mesh;
    std::vector<std::uint8_t> truth; // per face: 1 upper, 2 lower
    std::vector<double> vertex_t;    // per vertex: t = z − w(θ) (wall), NaN on caps
    std::vector<P3> interface;       // the true interface, closed polyline (last = first)
    double wall_cell = 0;            // mean wall cell size
};

// The mesh, its truth and interface (20 interface samples per wall column).
// Cost: O(n_theta · n_z). Pre: n_theta ≥ 3, n_z ≥ 1, radius > depth + crown.
JawsMesh make_jaws(const JawsSpec& spec);

// The point of the true interface at angle θ (radians).
P3 jaws_interface_point(const JawsSpec& spec, double theta);

// n_theta and n_z (square wall cells) for about `faces` triangles.
JawsSpec jaws_spec_for_faces(std::size_t faces, JawsSpec base = {});

// The jaws of issue 17 (a): R 20, H 16, 20 cusps of ±2 mm (flanks about 52° steep), an
// open crevice (depth 1, half-width 0.6) with three contact zones; about `faces` triangles.
JawsSpec interlocking_jaws_spec(std::size_t faces = 120000, std::uint64_t seed = 1);

// Two arches of teeth with roots (issue 17 (b)): 16 teeth on a drum of R 25, roots to
// H/2 = 12 mm, the arches parted by a deep narrow gap (depth 3, half-width 0.35) except at
// three contacts where they are fused; about `faces` triangles.
JawsSpec fused_teeth_spec(std::size_t faces = 300000, std::uint64_t seed = 1);

// `n` control points on the true interface, evenly spaced in θ from `start` (radians) over
// `span` (2π: all round, the last point one step before the first).
std::vector<P3> jaws_control_points(const JawsSpec& spec, int n, double start = 0.1,
                                    double span = 6.283185307179586);

} // namespace scanpath::synth
