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
            // depth-first search for a chain a → b along tagged edges, monotone along the
            // segment and within tol of it
            auto t_of = [&](std::uint32_t v) {
                const auto& P = r.vertices[v];
                return ((P.x - A.x) * dx + (P.y - A.y) * dy) / l2;
            };
            auto d_of = [&](std::uint32_t v) {
                const auto& P = r.vertices[v];
                return std::fabs(dx * (P.y - A.y) - dy * (P.x - A.x)) / std::sqrt(l2);
            };
            std::vector<std::uint32_t> stack{a};
            std::vector<std::uint32_t> seen{a};
            bool found = false;
            std::size_t guard = 0;
            while (!stack.empty() && !found && ++guard < 100000) {
                const std::uint32_t cur = stack.back();
                stack.pop_back();
                const double tc = cur == a ? 0.0 : t_of(cur);
                for (std::uint32_t nb : adj[cur]) {
                    if (nb == b) {
                        found = true;
                        break;
                    }
                    const double t = t_of(nb);
                    if (t > tc && t < 1 && d_of(nb) <= tol &&
                        std::find(seen.begin(), seen.end(), nb) == seen.end()) {
                        seen.push_back(nb);
                        stack.push_back(nb);
                    }
                }
            }
            if (!found)
                return "path edge " + std::to_string(a) + "-" + std::to_string(b) + " missing";
        }
        k += path.size();
    }
    return {};
}

} // namespace scanpath::testgen
