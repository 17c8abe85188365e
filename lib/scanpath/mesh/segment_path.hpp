// segment_path.hpp: the cut path of mesh-segment (SPEC §8.2) — shortest paths between
// consecutive control points on the mesh with the even edge partition of Le et al. [L §2.3].
//
// Graph: the nodes are the mesh vertices plus, on every edge of length L, the n−1 inner ends of
// n = max(1, floor(L / d_min)) equal intervals (each interval ≥ d_min, as many as fit; capped at
// max_intervals). Two nodes are joined when they lie on a common triangle and not on the same
// edge, or when they are consecutive on one edge. Curvature at inner ends is interpolated
// linearly between the edge's vertices. With edge_partition off (or d_min ≥ every edge), the
// graph is the plain vertex-to-vertex edge graph.
// Arc cost [L Eq. 2 with a stated map]: C(i,j) = |p_i p_j| · (c(K_i) + c(K_j)),
//   c(K) = exp(β·K)  (β = curvature_weight, per radian): positive and increasing, so convex
//   vertices (K > 0) are expensive and a crevice (K < 0) is cheap; c(0) = 1 makes a flat
//   surface cost twice its length. |p_i p_j| is the 3-D Euclidean distance. β·K is clamped to
//   ±40 (c within e^±40: no overflow, and no zero cost, whatever β).
// Search: A* with the admissible, consistent heuristic 2·c_min·|p − target|; only the region
// the leg needs is touched. Ties are broken by node id.
// Memory: 13 bytes per node for the search arrays (kept between legs), 4 bytes per edge.
#pragma once

#include "scanpath/core/mesh_data.hpp"
#include "scanpath/mesh/segment_topology.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

namespace scanpath::mesh {

using Vec3d = std::array<double, 3>;

struct CutPathOptions {
    bool edge_partition = true;
    double min_interval = 0;     // d_min, input units (> 0 when edge_partition)
    unsigned max_intervals = 64; // per edge
    double curvature_weight = 4; // β of c(K) = exp(β K), per radian (≥ 0)
};

// No path between two control points (different components).
class NoPathError : public std::runtime_error {
public:
    NoPathError(std::size_t leg, const std::string& what) : std::runtime_error(what), leg_(leg) {}
    std::size_t leg() const { return leg_; }

private:
    std::size_t leg_;
};

class PartitionGraph {
public:
    static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
    // mesh, topo and curvature must outlive the graph.
    PartitionGraph(const MeshData& mesh, const SegmentTopology& topo,
                   const std::vector<double>& curvature, const CutPathOptions& opt);

    std::size_t n_nodes() const { return n_nodes_; }
    std::uint32_t n_vertices() const { return nv_; }
    bool is_vertex(std::uint32_t node) const { return node < nv_; }
    // Edge node → its edge, its position k (1..n−1) and the edge's interval count n.
    void locate(std::uint32_t node, std::uint32_t& edge, std::uint32_t& k, std::uint32_t& n) const;
    std::uint32_t intervals(std::uint32_t edge) const {
        return edge_node_start_[edge + 1] - edge_node_start_[edge] + 1;
    }
    std::uint32_t edge_node(std::uint32_t edge, std::uint32_t k) const; // k in 0..n (0,n: vertices)
    Vec3d position(std::uint32_t node) const;
    double curvature(std::uint32_t node) const;
    double cost_factor(std::uint32_t node) const; // c(K)
    double cost_of(double K) const { return std::exp(exponent(K)); }
    double min_cost_factor() const { return c_min_; }
    void neighbors(std::uint32_t node, std::vector<std::uint32_t>& out) const;
    // Neighbours with their positions and curvatures (no per-neighbour lookup).
    struct Neighbor {
        std::uint32_t node;
        Vec3d p;
        double K;
    };
    void neighbors(std::uint32_t node, std::vector<Neighbor>& out) const;
    const SegmentTopology& topology() const { return topo_; }

    // β·K clamped to ±kMaxExponent.
    static constexpr double kMaxExponent = 40;
    double exponent(double K) const {
        const double x = beta_ * K;
        return x > kMaxExponent ? kMaxExponent : x < -kMaxExponent ? -kMaxExponent : x;
    }

private:
    const MeshData& mesh_;
    const SegmentTopology& topo_;
    const std::vector<double>& K_;
    double beta_;
    double c_min_ = 1;
    std::uint32_t nv_;
    std::size_t n_nodes_;
    std::vector<std::uint32_t> edge_node_start_; // prefix sums of inner nodes per edge
};

struct CutLeg {
    std::uint32_t from = 0, to = 0; // control vertices
    double length = 0, cost = 0;
    std::uint64_t settled = 0;  // nodes settled by the search
    std::size_t first_node = 0; // index into CutPath::nodes where the leg starts
};

struct CutPath {
    std::vector<std::uint32_t> nodes; // graph nodes in order; a closed path repeats the first
    std::vector<CutLeg> legs;
    double length = 0, cost = 0;
};

// Shortest path through control vertices in order (and back to the first when closed).
// Consecutive equal control vertices give empty legs. Throws NoPathError naming the leg.
CutPath shortest_cut_path(const PartitionGraph& g, const std::vector<std::uint32_t>& control,
                          bool closed);

} // namespace scanpath::mesh
