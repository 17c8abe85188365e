#include "support/two_part_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <utility>

namespace scanpath::testing {

double mean_edge_length(const MeshData& mesh) {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> e;
    for (const auto& f : mesh.faces)
        for (int k = 0; k < 3; ++k) {
            auto a = f[static_cast<std::size_t>(k)], b = f[static_cast<std::size_t>((k + 1) % 3)];
            e.emplace_back(std::min(a, b), std::max(a, b));
        }
    std::sort(e.begin(), e.end());
    e.erase(std::unique(e.begin(), e.end()), e.end());
    double sum = 0;
    for (const auto& [a, b] : e) {
        const auto& p = mesh.vertices[a];
        const auto& q = mesh.vertices[b];
        sum += std::sqrt((p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y) +
                         (p.z - q.z) * (p.z - q.z));
    }
    return e.empty() ? 0 : sum / static_cast<double>(e.size());
}

namespace {
double seg_dist(const P3& p, const P3& a, const P3& b) {
    const P3 ab{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, ap{p[0] - a[0], p[1] - a[1], p[2] - a[2]};
    const double l2 = ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2];
    double t = l2 > 0 ? (ap[0] * ab[0] + ap[1] * ab[1] + ap[2] * ab[2]) / l2 : 0;
    t = std::clamp(t, 0.0, 1.0);
    const P3 d{ap[0] - t * ab[0], ap[1] - t * ab[1], ap[2] - t * ab[2]};
    return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
}
} // namespace

double mean_distance_to(const std::vector<P3>& path, const std::vector<P3>& curve, double step) {
    std::vector<P3> samples;
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
        const auto& a = path[i];
        const auto& b = path[i + 1];
        const double l = std::sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]) +
                                   (b[2] - a[2]) * (b[2] - a[2]));
        const int n = std::max(1, static_cast<int>(std::ceil(l / step)));
        for (int k = 0; k < n; ++k) {
            const double t = (k + 0.5) / n;
            samples.push_back(
                {a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t});
        }
    }
    if (samples.empty())
        return 0;
    double sum = 0;
    for (const auto& p : samples) {
        double best = 1e300;
        for (std::size_t i = 0; i + 1 < curve.size(); ++i)
            best = std::min(best, seg_dist(p, curve[i], curve[i + 1]));
        sum += best;
    }
    return sum / static_cast<double>(samples.size());
}

double agreement(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
    if (a.size() != b.size() || a.empty())
        return 0;
    std::size_t same = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        same += a[i] == b[i];
    return static_cast<double>(same) / static_cast<double>(a.size());
}

std::size_t append_mesh(MeshData& a, const MeshData& b, const P3& offset) {
    const auto base = static_cast<std::uint32_t>(a.vertices.size());
    for (auto v : b.vertices) {
        v.x += offset[0];
        v.y += offset[1];
        v.z += offset[2];
        a.vertices.push_back(v);
    }
    const std::size_t first = a.faces.size();
    for (const auto& f : b.faces)
        a.faces.push_back({f[0] + base, f[1] + base, f[2] + base});
    return first;
}

} // namespace scanpath::testing
