// two_part_mesh.hpp: generated two-part test meshes for mesh-segment, with ground truth.
//
// A closed drum (radius R, height H, axis +z; optional flat caps, else two boundary holes)
// whose side wall is an upper and a lower body meeting along a wavy, interlocking crevice:
//   interface    z = w(θ) = A sin(kθ)
//   wall radius  r(θ, z) = R − D f(θ) exp(−(t/s)²) + C f(θ) [exp(−((t−t0)/c)²) + exp(−((t+t0)/c)²)]
//                with t = z − w(θ): a Gaussian notch (depth D, half-width s) flanked by two convex
//                crowns (height C at t = ±t0, width c).
//   f(θ) = 1, except on [closed_from, closed_to] where it fades smoothly to 0: there the crevice
//   is closed (smooth wall) and only the graph cut can find the parts.
// Wall vertices on an n_theta × n_z grid in (θ, z), jittered by ±jitter cells (seeded
// mt19937_64, own mapping to [0,1)); caps triangulated in concentric rings of decreasing count.
// Ground truth: a wall face is upper when its centroid in (θ, z) has t > 0; cap faces are
// upper (top) or lower (bottom). The true interface is the curve t = 0 on the smooth surface.
#pragma once

#include "scanpath/core/mesh_data.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace scanpath::testing {

using P3 = std::array<double, 3>;

struct TwoPartSpec {
    double radius = 10, height = 12;
    int n_theta = 160, n_z = 30;
    double amplitude = 1.5;                // A
    int lobes = 5;                         // k
    double depth = 1.0;                    // D
    double width = 0.8;                    // s
    double crown = 0.4;                    // C
    double crown_offset = 1.6;             // t0
    double crown_width = 0.6;              // c
    double closed_from = 0, closed_to = 0; // θ range in radians; empty = crevice open all round
    double jitter = 0.2;                   // of a cell
    bool caps = true;
    std::uint64_t seed = 1;
};

struct TwoPartMesh {
    TwoPartSpec spec;
    MeshData mesh;
    std::vector<std::uint8_t> truth; // per face: 1 upper, 2 lower
    std::vector<double> vertex_t;    // per vertex: t = z − w(θ) (wall), NaN on caps
    std::vector<P3> interface;       // the true interface, closed polyline (last = first)
    double wall_cell = 0;            // mean wall cell size (for tests)
};

TwoPartMesh make_two_part_mesh(const TwoPartSpec& spec);

// The point of the true interface at angle θ.
P3 interface_point(const TwoPartSpec& spec, double theta);

// Mean edge length of the mesh's unique edges.
double mean_edge_length(const MeshData& mesh);

// Mean distance from a polyline (resampled every `step` along its length) to a polyline.
double mean_distance_to(const std::vector<P3>& path, const std::vector<P3>& curve, double step);

// Fraction of equal entries.
double agreement(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b);

// Append b to a (vertices shifted by `offset`); returns the index of b's first face in a.
std::size_t append_mesh(MeshData& a, const MeshData& b, const P3& offset);

// Choose n_theta and n_z (square wall cells) so that the mesh has about `faces` triangles.
TwoPartSpec spec_for_faces(std::size_t faces, TwoPartSpec base = {});

} // namespace scanpath::testing
