// two_part_mesh.hpp: generated two-part test meshes for mesh-segment, with ground truth (the
// generator is synth/jaws.hpp), and the measures the tests take on them.
#pragma once

#include "scanpath/core/mesh_data.hpp"
#include "scanpath/synth/jaws.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace scanpath::testing {

using P3 = std::array<double, 3>;

using TwoPartSpec = synth::JawsSpec;
using TwoPartMesh = synth::JawsMesh;

inline TwoPartMesh make_two_part_mesh(const TwoPartSpec& spec) {
    return synth::make_jaws(spec);
}

// The point of the true interface at angle θ.
inline P3 interface_point(const TwoPartSpec& spec, double theta) {
    return synth::jaws_interface_point(spec, theta);
}

// Mean edge length of the mesh's unique edges.
double mean_edge_length(const MeshData& mesh);

// Mean distance from a polyline (resampled every `step` along its length) to a polyline.
double mean_distance_to(const std::vector<P3>& path, const std::vector<P3>& curve, double step);

// Fraction of equal entries.
double agreement(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b);

// Append b to a (vertices shifted by `offset`); returns the index of b's first face in a.
std::size_t append_mesh(MeshData& a, const MeshData& b, const P3& offset);

// Choose n_theta and n_z (square wall cells) so that the mesh has about `faces` triangles.
inline TwoPartSpec spec_for_faces(std::size_t faces, TwoPartSpec base = {}) {
    return synth::jaws_spec_for_faces(faces, base);
}

} // namespace scanpath::testing
