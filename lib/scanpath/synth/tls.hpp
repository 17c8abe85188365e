// tls.hpp: ray-cast scanner models with ground truth — terrestrial laser scans (TLS) and
// optical range images without a base plate (docs/scan-scenes.md).
//
// A scanner casts one beam per grid cell against an analytic scene (scene.hpp) and writes a
// point for every return, in acquisition order, x y z in world coordinates (mm), no markers:
//   tls    a scanner at `position` sweeping spherically: vertical sweeps of constant azimuth
//          (elevation increasing; serpentine: alternately up and down), azimuth stepped
//          from the scanner's right to its left (counter-clockwise seen from above), equal
//          angular steps.
//   range  parallel rays along `view` from a grid of rows (along the grid's u axis, stepped
//          along w), as an optical range camera or a line scanner moving along w.
// Beams that hit nothing give no point (nothing exists beyond the scene), a dropout gives no
// point, a beam that straddles a depth jump gives a mixed pixel (a point between the two
// ranges), range noise is Gaussian along the beam.
//
// Scenes (local frame of the scanner: x forward, y left, z up for tls; the world for range):
//   tls-sphere     sphere target, radius 50 mm, centre `distance` ahead
//   tls-plane-box  ground 1500 below the scanner, 3000 wide, from 2500 before to 5000 beyond
//                  `distance`, with a 200 mm step up (a riser facing the scanner) 1000
//                  beyond it, and a 600 mm cube standing on it at `distance`, turned 30
//                  degrees: two sides and the top seen, a long shadow behind it
//   range-blob     a box 80 x 60 x 30 mm with a blob (two overlapping spheres) in front of it
//                  as seen from the range camera; no plate, only object returns
//
// Determinism: the output depends only on the SceneSpec; random draws come from rng.hpp in
// acquisition order (two uniforms per beam, one Gaussian per return).
#pragma once

#include "scanpath/synth/scene.hpp"
#include "scanpath/synth/synth.hpp"

#include <cstdint>
#include <string_view>
#include <vector>

namespace scanpath::synth {

enum class Scene { TlsSphere, TlsPlaneBox, RangeBlob };
enum class SweepOrder { Raster, Serpentine };

struct SceneSpec {
    Scene scene = Scene::TlsSphere;
    SweepOrder order = SweepOrder::Raster; // raster: every sweep / row restarts at its start
    std::size_t target_points = 5000;      // approximate number of returns; sets the step
    double step = 0;          // tls: angular step (rad); range: grid step (mm); 0 = derive
    double distance = 7000;   // tls: scanner to the sphere centre / the wall (mm, 3000-15000)
    V3 position{0, 0, 0};     // tls: scanner position, world (mm)
    double yaw_deg = 0;       // tls: azimuth of the scanner's forward axis (deg, from +x to +y)
    double pitch_deg = 0;     // tls: elevation of the forward axis (deg)
    V3 view{0.3, 0.2, -1};    // range: view direction (any length > 0)
    double noise_range = 0.5; // Gaussian sigma along the beam (mm, >= 0)
    double beam_width = 0.5;  // beam diameter in steps (> 0); sub-rays at +-half of it
    double mixed = 1.0;       // probability that a straddling beam returns a mixed pixel
    double dropout = 0.005;   // probability that a beam returns nothing
    std::uint64_t seed = 1;
};

struct SceneScan {
    std::vector<std::array<double, 3>> points; // acquisition order, noisy, world mm
    std::vector<std::uint32_t> path_id;        // sweep (tls) or row (range) of each point:
                                               // a new id = a true path break
    std::vector<std::uint32_t> segment_id;     // also broken where a sweep is interrupted
    std::vector<std::uint8_t> inf;             // 1 = mixed pixel (on no true surface)
    std::vector<std::uint16_t> surface;        // face id hit (scene.hpp); 0 = mixed pixel
    std::vector<Curve> creases;                // visible crease lines (kind upper/lower)
    std::vector<Curve> silhouette;             // outline in the scanner's view (kind boundary)
    RayScene scene;                            // the true surface, world coordinates
    V3 origin{}, forward{}, left{}, up{};      // tls: scanner frame; range: grid origin, view,
                                               // u, w
    double spacing = 0;                        // sample spacing at `distance` (tls) or the
                                               // grid step (range), mm
    SceneSpec spec;                            // the request, step filled in
    std::size_t path_count() const;
    std::size_t segment_count() const;
};

// generate_scene_scan: cast the scanner's beams against the scene.
//
// Input:   spec  scene, sweep order, density, scanner pose, noise, artefacts, seed
// Output:  the returns in acquisition order and their truth (SceneScan). Every path has >= 2
//          points (a sweep with a single return writes nothing). A new segment starts at every
//          path start, after a missing beam (dropout or miss), at and after a mixed pixel, and
//          between two returns on faces that are not continuous (scene.hpp).
// Pre:     distance in [100, 1e6] mm; noise_range, dropout, mixed >= 0 and <= 1 where a
//          probability; beam_width > 0; view not zero
// Throws:  UsageError on a bad spec or more than 5e7 beams
// Cost:    O(beams · faces) time, O(points) memory
SceneScan generate_scene_scan(const SceneSpec& spec);

// Names: "tls-sphere", "tls-plane-box", "range-blob"; "raster", "serpentine".
std::string_view to_string(Scene s);
std::string_view to_string(SweepOrder o);
// Inverse of to_string; throws UsageError naming the accepted values.
Scene parse_scene(std::string_view name);
SweepOrder parse_sweep_order(std::string_view name);
// True for the tls-* scenes (spherical scanner), false for range-* (planar grid).
bool is_spherical(Scene s);

} // namespace scanpath::synth
