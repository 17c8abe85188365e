#include "scanpath/trim/point_deviation.hpp"

#include "scanpath/core/errors.hpp"
#include "scanpath/mesh/aabb_tree.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace scanpath::trim {

namespace {

mesh::TriangleTree tree_of(const std::vector<PathPoint>& vertices,
                           const std::vector<std::array<std::uint32_t, 3>>& faces) {
    std::vector<mesh::V3> v;
    v.reserve(vertices.size());
    for (const auto& p : vertices)
        v.push_back(mesh::v3(p));
    return mesh::TriangleTree(std::move(v), faces);
}

// The summary figures from the measured distances (kept in point order).
void summarise(PointDeviation& r, std::vector<double>& d, double sum2_h) {
    r.measured = d.size();
    if (d.empty())
        return;
    const double n = static_cast<double>(d.size());
    double sum = 0, sum2 = 0;
    for (double x : d) {
        sum += x;
        sum2 += x * x;
    }
    r.mean = sum / n;
    r.rms = std::sqrt(sum2 / n);
    r.h_rms = std::sqrt(sum2_h / n);
    const auto k = static_cast<std::size_t>(std::ceil(0.99 * n)) - 1;
    std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(k), d.end());
    r.p99 = d[k];
}

} // namespace

PointDeviation point_deviation(const MeshData& frame_mesh,
                               const std::vector<PathPoint>* world_vertices,
                               const std::vector<PathPoint>& frame_pts,
                               const std::vector<PathPoint>& world_pts, double bound,
                               const ProgressFn& progress) {
    if (frame_pts.size() != world_pts.size() ||
        (world_vertices && world_vertices->size() != frame_mesh.vertices.size()))
        throw InternalError("point_deviation: frame and world inputs differ");
    PointDeviation r;
    r.points = frame_pts.size();
    r.bound = bound;
    if (frame_mesh.faces.empty())
        return r;
    const mesh::TriangleTree over = tree_of(frame_mesh.vertices, frame_mesh.faces);
    std::optional<mesh::TriangleTree> world_tree;
    if (world_vertices)
        world_tree.emplace(tree_of(*world_vertices, frame_mesh.faces));
    const mesh::TriangleTree& near = world_tree ? *world_tree : over;
    std::vector<double> d;
    double sum2_h = 0;
    for (std::size_t i = 0; i < frame_pts.size(); ++i) {
        if (progress && (i & 0xffff) == 0)
            progress("point deviation", i, frame_pts.size());
        if (frame_pts[i].inf) {
            ++r.inf;
            continue;
        }
        double dh = 0;
        if (!over.vertical_offset(mesh::v3(frame_pts[i]), dh)) {
            ++r.outside;
            continue;
        }
        const mesh::V3 q = mesh::v3(world_pts[i]);
        const double di = std::sqrt(near.nearest(q).dist2);
        if (d.empty() || di > r.max) {
            r.max = di;
            r.where = {q.x, q.y, q.z};
        }
        r.h_max = std::max(r.h_max, std::fabs(dh));
        sum2_h += dh * dh;
        if (bound > 0 && di > bound)
            ++r.beyond;
        d.push_back(di);
    }
    summarise(r, d, sum2_h);
    return r;
}

} // namespace scanpath::trim
