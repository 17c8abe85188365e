#include "scanpath/mesh/segment_eval.hpp"

#include "scanpath/core/errors.hpp"
#include "scanpath/mesh/aabb_tree.hpp"
#include "scanpath/mesh/mesh_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace scanpath::mesh {

namespace {

V3 to_v3(const std::array<double, 3>& p) {
    return {p[0], p[1], p[2]};
}

// The interface polyline as degenerate triangles (a, b, b): nearest() on them is the distance
// to the segments.
TriangleTree polyline_tree(const std::vector<std::array<double, 3>>& line) {
    std::vector<V3> pts;
    pts.reserve(line.size());
    for (const auto& p : line)
        pts.push_back(to_v3(p));
    std::vector<std::array<std::uint32_t, 3>> segs;
    for (std::uint32_t i = 0; i + 1 < pts.size(); ++i)
        segs.push_back({i, i + 1, i + 1});
    if (segs.empty() && !pts.empty())
        segs.push_back({0, 0, 0});
    return TriangleTree(std::move(pts), std::move(segs));
}

void score_faces(const MeshData& m, const std::vector<std::uint8_t>& part,
                 const std::vector<std::uint8_t>& truth, const TriangleTree& iface, double near,
                 SegmentEvaluation& r) {
    for (std::size_t f = 0; f < m.faces.size(); ++f) {
        if (!truth[f])
            continue;
        const V3 a = v3(m.vertices[m.faces[f][0]]), b = v3(m.vertices[m.faces[f][1]]),
                 c = v3(m.vertices[m.faces[f][2]]);
        const double area = triangle_area(a, b, c);
        const bool right = part[f] == truth[f];
        r.area += area;
        r.area_right += right ? area : 0;
        ++r.faces;
        r.faces_right += right;
        const V3 centroid = (1.0 / 3.0) * (a + b + c);
        if (iface.nearest(centroid).dist2 <= near * near) {
            r.near_area += area;
            r.near_area_right += right ? area : 0;
            ++r.near_faces;
        }
    }
}

double mean_path_distance(const std::vector<std::array<double, 3>>& path, const TriangleTree& iface,
                          double step) {
    double sum = 0;
    std::uint64_t n = 0;
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
        const V3 a = to_v3(path[i]), b = to_v3(path[i + 1]);
        const V3 d = b - a;
        const double len = std::sqrt(dot(d, d));
        const int k = std::max(1, static_cast<int>(std::ceil(len / step)));
        for (int j = 0; j < k; ++j) {
            const V3 q = a + ((j + 0.5) / k) * d;
            sum += std::sqrt(iface.nearest(q).dist2);
            ++n;
        }
    }
    return n ? sum / static_cast<double>(n) : 0;
}

} // namespace

SegmentEvaluation evaluate_segmentation(const MeshData& m, const std::vector<std::uint8_t>& part,
                                        const std::vector<std::uint8_t>& truth,
                                        const std::vector<std::array<double, 3>>& path,
                                        const std::vector<std::array<double, 3>>& interface,
                                        double near, double mean_edge) {
    SCANPATH_ASSERT(part.size() == m.faces.size() && truth.size() == m.faces.size(),
                    "one label per face");
    SCANPATH_ASSERT(near > 0 && mean_edge > 0, "positive distances");
    SegmentEvaluation r;
    if (interface.empty())
        return r;
    const TriangleTree iface = polyline_tree(interface);
    score_faces(m, part, truth, iface, near, r);
    r.path_deviation = mean_path_distance(path, iface, mean_edge / 10);
    r.path_deviation_edges = r.path_deviation / mean_edge;
    return r;
}

PlaneCut best_plane_cut(const MeshData& m, const std::vector<std::uint8_t>& truth,
                        const std::array<double, 3>& up,
                        const std::vector<std::array<double, 3>>& interface, double near,
                        double mean_edge) {
    const V3 u0 = to_v3(up);
    const V3 u = (1.0 / norm(u0)) * u0;
    struct Face {
        double h, area;
        std::uint8_t truth;
    };
    std::vector<Face> faces;
    double upper_area = 0; // labelled right when everything is lower: the lower area
    for (std::size_t f = 0; f < m.faces.size(); ++f) {
        if (!truth[f])
            continue;
        const V3 a = v3(m.vertices[m.faces[f][0]]), b = v3(m.vertices[m.faces[f][1]]),
                 c = v3(m.vertices[m.faces[f][2]]);
        faces.push_back({dot((1.0 / 3.0) * (a + b + c), u), triangle_area(a, b, c), truth[f]});
        upper_area += truth[f] == 1 ? faces.back().area : 0;
    }
    std::sort(faces.begin(), faces.end(), [](const Face& x, const Face& y) { return x.h < y.h; });
    // Sweep the plane upwards: below it lower, above it upper.
    double right = upper_area, best = right;
    PlaneCut r;
    r.height = faces.empty() ? 0 : faces.front().h - 1;
    for (std::size_t i = 0; i < faces.size(); ++i) {
        right += faces[i].truth == 2 ? faces[i].area : -faces[i].area;
        if (right > best && (i + 1 == faces.size() || faces[i + 1].h > faces[i].h)) {
            best = right;
            r.height = i + 1 < faces.size() ? 0.5 * (faces[i].h + faces[i + 1].h) : faces[i].h + 1;
        }
    }
    std::vector<std::uint8_t> part(m.faces.size(), 0);
    for (std::size_t f = 0; f < m.faces.size(); ++f) {
        const V3 a = v3(m.vertices[m.faces[f][0]]), b = v3(m.vertices[m.faces[f][1]]),
                 c = v3(m.vertices[m.faces[f][2]]);
        part[f] = dot((1.0 / 3.0) * (a + b + c), u) > r.height ? 1 : 2;
    }
    r.ev = evaluate_segmentation(m, part, truth, {}, interface, near, mean_edge);
    return r;
}

} // namespace scanpath::mesh
