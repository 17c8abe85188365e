// aabb_tree.hpp: a bounding-volume hierarchy over triangles for exact nearest-point queries
// and for vertical (x–y containment) queries.
//
// Input:   points (the mesh's vertices), faces (index triples; a triple a,a,a is a single point,
//          so a point set can be indexed as degenerate triangles).
// Build:   faces sorted along a Morton (Z-order) curve of their centroids (21 bits per axis,
//          ties by face index), the sorted range split where its highest differing code bit
//          flips (a linear BVH), leaves of ≤ 4 triangles, boxes bottom-up. O(F log F) time
//          (one sort), O(F) memory; depth ≤ 100 (deeper ranges become leaves).
// nearest: exact closest point of the union of triangles (closest_point_on_triangle at the
//          leaves, subtrees pruned by box distance, nearer child first). Typical O(log F).
// visit_xy: calls f(face) for every triangle whose x–y bounding box contains (x, y) (the
//          caller does the exact test). Typical O(log F + hits).
// Determinism: the tree depends only on the input order; among equally near triangles the
//          lowest face index wins.
#pragma once

#include "scanpath/mesh/triangle_distance.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

namespace scanpath::mesh {

class TriangleTree {
public:
    TriangleTree(std::vector<V3> points, std::vector<std::array<std::uint32_t, 3>> faces);

    struct Hit {
        double dist2 = std::numeric_limits<double>::infinity();
        std::uint32_t face = 0xffffffffu;
        V3 point;
        bool found() const { return face != 0xffffffffu; }
    };
    Hit nearest(V3 q) const;

    template <class F> void visit_xy(double x, double y, F&& f) const {
        if (nodes_.empty())
            return;
        std::uint32_t stack[128];
        int sp = 0;
        stack[sp++] = 0;
        while (sp > 0) {
            const Node& n = nodes_[stack[--sp]];
            if (x < n.lo.x || x > n.hi.x || y < n.lo.y || y > n.hi.y)
                continue;
            if (n.count > 0) {
                for (std::uint32_t i = n.first; i < n.first + n.count; ++i) {
                    const auto& t = faces_[order_[i]];
                    const V3 &a = points_[t[0]], &b = points_[t[1]], &c = points_[t[2]];
                    if (x < std::min({a.x, b.x, c.x}) || x > std::max({a.x, b.x, c.x}) ||
                        y < std::min({a.y, b.y, c.y}) || y > std::max({a.y, b.y, c.y}))
                        continue;
                    f(order_[i]);
                }
            } else {
                stack[sp++] = n.first;
                stack[sp++] = n.first + 1;
            }
        }
    }

    // The height offset q.z − z_T(q.x, q.y) against the triangles T whose x–y projection holds
    // (q.x, q.y) (closed, barycentric tolerance 1e-12; vertical and degenerate triangles have
    // no height): the one of smallest magnitude, ties to the first visited. false: no triangle
    // covers the point.
    bool vertical_offset(V3 q, double& dz) const;

    const std::vector<V3>& points() const { return points_; }
    const std::array<std::uint32_t, 3>& face(std::uint32_t i) const { return faces_[i]; }
    std::size_t size() const { return faces_.size(); }

private:
    struct Node {
        V3 lo, hi;
        std::uint32_t first = 0; // leaf: first index into order_; inner: left child
        std::uint32_t count = 0; // leaf: number of faces; inner: 0
    };
    void build(std::uint32_t node, std::uint32_t begin, std::uint32_t end, int depth);
    std::vector<V3> points_;
    std::vector<std::array<std::uint32_t, 3>> faces_;
    std::vector<std::uint32_t> order_;
    std::vector<Node> nodes_;
    std::vector<std::uint64_t> codes_; // during the build only
};

} // namespace scanpath::mesh
