// feature_graph.hpp: the feature-graph stage (SPEC §6, [A] §6) — build the sharp feature graphs
// of a path-adaptive triangulation and force their edges into it.
//
// Input:   a mesh stream (path-triangulate's output): vertices with the feature kind and
//          valuation from bend-detect, ∞ flags; path and ∞ edges tagged.
// Output:  the same mesh with every kept feature edge present and tagged EdgeKind::Feature
//          (split into pieces where it crosses path edges: the Steiner points get the path
//          edge's z and are appended to the vertices, flagged steiner). Header stats
//          path_spacing (when absent) and feature_dmax added, history line appended.
// Memory:  whole input (the mesh plus about 100 bytes per triangle).
// Determinism: depends only on the input and the options.
#pragma once

#include "scanpath/core/mesh_data.hpp"
#include "scanpath/core/progress.hpp"
#include "scanpath/features/crease_refine.hpp"
#include "scanpath/features/feature_graph.hpp"
#include "scanpath/io/json.hpp"

namespace spdlog {
class logger;
}

namespace scanpath {

struct FeatureGraphStageOptions {
    features::FeatureGraphOptions graph;
    bool insert = true;             // step 4: force the edges into the triangulation
    bool restore_delaunay = true;   // Lawson-flip the free edges around each insertion
    bool delaunay_fraction = true;  // report the share of feature edges not in the Delaunay
                                    // triangulation of the mesh's vertices
    bool refine = true;             // step 0: crease fit, relocation, directions
                                    // (features/crease_refine.hpp); false = [A]
    double refine_radius = 1.5;     // its neighbourhood radius, in path spacings
    double refine_radius_max = 2.5; // the larger one where the first shows no crease
    unsigned threads = 0;           // crease fit and graph threads; 0 = the machine's cores
    double trace_step = 1.0;        // crease tracing step, in path spacings (0 = no tracing)
    features::CreaseRefineOptions refine_opt; // radius is set from refine_radius
    ProgressFn progress; // phases "crease fit", "feature graphs", "inserting edges" (stderr)
};

// Runs SPEC §6 steps 1–5 on `in`. Fills `report` (feature points, trees, graphs, edges per
// kind, rejected candidates, insertion figures, not-Delaunay fraction).
MeshData run_feature_graph(const MeshData& in, const FeatureGraphStageOptions& opt,
                           io::Json& report, spdlog::logger* log = nullptr);
// The same, freeing `in` (left empty) as soon as the triangulation is built from it, so that
// the later steps reuse its memory.
MeshData run_feature_graph(MeshData&& in, const FeatureGraphStageOptions& opt, io::Json& report,
                           spdlog::logger* log = nullptr);

} // namespace scanpath
