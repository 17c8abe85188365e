// tri_check.hpp: result-level checks for path triangulations, shared by the tri tests.
#pragma once

#include "scanpath/tri/path_triangulation.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace scanpath::testgen {

// The ∞ rule of PathTriangulator: inner points of ∞-runs are dropped.
inline std::vector<std::vector<PathPoint>> kept_points(const std::vector<Path>& paths) {
    std::vector<std::vector<PathPoint>> out;
    for (const auto& p : paths) {
        std::vector<PathPoint> k;
        const auto& q = p.points;
        for (std::size_t i = 0; i < q.size(); ++i)
            if (!(q[i].inf && i > 0 && i + 1 < q.size() && q[i - 1].inf && q[i + 1].inf))
                k.push_back(q[i]);
        if (!k.empty())
            out.push_back(std::move(k));
    }
    return out;
}

// Every path edge is present as a chain of tagged edges along its segment (split at Steiner
// points and at vertices lying on it). Returns "" or a description of the first failure.
inline std::string check_path_edges(const std::vector<Path>& paths,
                                    const tri::TriangulationResult& r, double tol) {
    std::vector<std::vector<std::uint32_t>> adj(r.vertices.size());
    for (const auto& e : r.edges) {
        adj[e.a].push_back(e.b);
        adj[e.b].push_back(e.a);
    }
    const auto kept = kept_points(paths);
    std::size_t k = 0;
    for (const auto& path : kept) {
        for (std::size_t i = 0; i + 1 < path.size(); ++i) {
            const std::uint32_t a = r.input_vertex[k + i], b = r.input_vertex[k + i + 1];
            if (a == b)
                continue;
            const auto& A = r.vertices[a];
            const auto& B = r.vertices[b];
            const double dx = B.x - A.x, dy = B.y - A.y, l2 = dx * dx + dy * dy;
            std::uint32_t cur = a;
            double tcur = 0;
            std::size_t guard = 0;
            while (cur != b) {
                std::uint32_t best = UINT32_MAX;
                double bt = 2;
                for (std::uint32_t nb : adj[cur]) {
                    const auto& P = r.vertices[nb];
                    const double t = ((P.x - A.x) * dx + (P.y - A.y) * dy) / l2;
                    const double d = std::fabs(dx * (P.y - A.y) - dy * (P.x - A.x)) / std::sqrt(l2);
                    if (t > tcur && t <= 1 + 1e-12 && d <= tol && t < bt) {
                        bt = t;
                        best = nb;
                    }
                }
                if (best == UINT32_MAX || ++guard > 100000)
                    return "path edge " + std::to_string(a) + "-" + std::to_string(b) +
                           " missing after vertex " + std::to_string(cur);
                cur = best;
                tcur = bt;
            }
        }
        k += path.size();
    }
    return {};
}

} // namespace scanpath::testgen
