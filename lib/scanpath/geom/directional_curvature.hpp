// directional_curvature.hpp: the up-vector-sensitive curvature of Le et al. [L] (SPEC §8.1).
//
//   K_P = Σ_i (arccos(n_P·u) − arccos(N_i·u)) · sign(u·v_Pi) / |v_Pi|  ÷  Σ_i 1/|v_Pi|
//
// over the triangles F_i incident to vertex P, N_i the unit normal of F_i, n_P the unit vertex
// normal (area-weighted mean of the incident face normals), v_Pi the vector from P to F_i's
// centroid, u the unit up vector. K > 0 convex (a ridge or crown seen along u), K < 0 concave
// (a crevice). Curvature across u (around a vertical cylinder) gives ~0: only the variation of
// the normal's angle to u counts. Units: radians (dimensionless), so no scale constant enters.
// sign(u·v) is 0 for |u·v| ≤ 1e-9 |v| (a face level with P), so that the rounding of a
// centroid's height does not decide it.
//
// Input:   mesh  vertices and triangles (indices in range); faces with a repeated vertex or
//               zero area are skipped; face orientation must be consistent for n_P to make sense
//          up    direction, any length > 0 (normalised here)
//          face_ok optional per-face mask (0 = skip), same length as mesh.faces, or empty
// Output:  K per vertex; 0 for vertices without usable faces
// Cost:    O(V + F) time, 40 bytes per vertex extra memory; two passes over the faces
// Determinism: fixed summation order (face order)
// Ref:     B. H. Le, Z. Deng et al., An interactive geometric technique for upper and lower
//          teeth segmentation, MICCAI 2009, Eq. 1
#pragma once

#include "scanpath/core/mesh_data.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace scanpath::geom {

std::vector<double> directional_curvature(const MeshData& mesh, std::array<double, 3> up,
                                          const std::vector<std::uint8_t>& face_ok = {});

} // namespace scanpath::geom
