#include "scanpath/trim/point_deviation.hpp"

#include "scanpath/core/errors.hpp"
#include "scanpath/mesh/aabb_tree.hpp"

#include <algorithm>
#include <cmath>

namespace scanpath::trim {

namespace {

mesh::TriangleTree tree_of(const MeshData& m) {
    std::vector<mesh::V3> v;
    v.reserve(m.vertices.size());
    for (const auto& p : m.vertices)
        v.push_back(mesh::v3(p));
    return mesh::TriangleTree(std::move(v), m.faces);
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

PointDeviation point_deviation(const MeshData& frame_mesh, const MeshData& world_mesh,
                               const std::vector<PathPoint>& frame_pts,
                               const std::vector<PathPoint>& world_pts, double bound,
                               const ProgressFn& progress) {
    if (frame_pts.size() != world_pts.size() || frame_mesh.faces != world_mesh.faces)
        throw InternalError("point_deviation: frame and world inputs differ");
    PointDeviation r;
    r.points = frame_pts.size();
    r.bound = bound;
    if (frame_mesh.faces.empty())
        return r;
    const mesh::TriangleTree over = tree_of(frame_mesh);
    const mesh::TriangleTree near = tree_of(world_mesh);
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
