// views.hpp: SVG pictures of every stage — top view of paths (and a mesh), profile view
// of paths with their valuations, shaded view of a mesh.
//
// plot_top      x–y view, equal scale. Paths one colour each (8 colours cycled by path order),
//               segments touching an ∞-point grey, feature points as dots (upper red, lower
//               blue; columns feature/value). Optional mesh underneath: untagged edges light
//               grey, path and ∞ edges grey, feature edges red/blue by the kind of their
//               end points (purple when mixed), boundary (edges with one face, or tagged)
//               black. Axes in data units and a scale bar.
//               Simplified drawing: polyline points closer than 0.4 px to the last drawn one
//               are skipped (never a point where the ∞ state or colour changes, never a
//               path's ends or a feature point); mesh edges shorter than 0.4 px on screen are
//               skipped unless tagged.
// plot_profile  z over projected arc length w of one path or a range of paths (side by side,
//               separated by a gap, labelled with their path ids). A second stream (raw)
//               is drawn thin grey underneath; its points are placed at the arc length of
//               their projection onto the main path (a forward search along it). Feature
//               points as triangles (upper ▲ red, lower ▼ blue). With columns av cv uv nv a
//               second panel shows the valuations in [0,1] and the selection threshold.
// plot_shaded   the mesh seen from +z: triangles coloured by height (blue→red over the z
//               range), by Lambert shading (light from azimuth 315°, altitude 45°), or both
//               (height colour × shading). Up to max_triangles faces are drawn as polygons
//               (painter's order: by centroid z, then index); larger meshes are rasterised
//               into square cells of `cell` px (the highest triangle at each cell centre;
//               colours quantised) and written as run-length merged rectangles, so the SVG
//               size depends on the picture size, not on the mesh size.
// Determinism: same input and options → same bytes (plot/svg.hpp).
// Memory: whole input.
// Code: plan_view.cpp, profile_view.cpp, shaded_view.cpp; what they share in view_layout.*.
#pragma once

#include "scanpath/core/mesh_data.hpp"
#include "scanpath/core/types.hpp"

#include <array>
#include <string>
#include <vector>

namespace scanpath::plot {

struct ScanPlotOptions {
    double width = 900;       // page width, px
    double max_height = 900;  // page height limit for the equal-scale views, px
    std::string title;        // shown at the top; default: the view's description
    std::string units = "mm"; // axis labels
    // Axis names: x y z, or u v h for a stream in a scanner frame (footprint u, v; height h).
    std::array<std::string, 3> axis_names{"x", "y", "z"};
    // profile
    long long path_from = -1, path_to = -1; // path ids (attribute path=, else order); -1 = first
    double threshold = 0.5;                 // nv selection threshold line
    // shaded
    std::string shading = "both";      // height | lambert | both
    double cell = 2;                   // raster cell size, px
    std::size_t max_triangles = 20000; // polygons up to this many faces, raster above
};

std::string plot_top(const std::vector<Path>& paths, const StreamHeader& header,
                     const MeshData* mesh, const ScanPlotOptions& opt);

std::string plot_profile(const std::vector<Path>& paths, const StreamHeader& header,
                         const std::vector<Path>* raw, const StreamHeader* raw_header,
                         const ScanPlotOptions& opt);

std::string plot_shaded(const MeshData& mesh, const ScanPlotOptions& opt);

} // namespace scanpath::plot
