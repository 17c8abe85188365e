#include "scanpath/geom/reduce_2dtds.hpp"

#include "scanpath/core/errors.hpp"
#include "scanpath/geom/reduce_delaunay.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <tuple>

namespace scanpath::geom {

namespace {

enum : std::uint8_t { kUnmarked = 0, kRelevant = 1, kRedundant = 2 };

struct Seed {
    double x, y;
    std::uint32_t v;
    bool operator>(const Seed& o) const { return std::tie(x, y, v) > std::tie(o.x, o.y, o.v); }
};

} // namespace

std::vector<std::uint8_t> select_2dtds(const std::vector<PathPoint>& pts,
                                       const std::vector<std::uint8_t>& pinned, double eps,
                                       Tds2Stats* stats, std::vector<std::uint32_t>* slab_of,
                                       std::vector<SlabPlane>* planes) {
    SCANPATH_ASSERT(eps >= 0, "select_2dtds: eps must be >= 0");
    SCANPATH_ASSERT(pinned.empty() || pinned.size() == pts.size(), "select_2dtds: pinned size");
    const std::size_t n = pts.size();
    Tds2Stats st;
    if (slab_of)
        slab_of->assign(n, kNoSlab);
    if (planes)
        planes->clear();
    std::vector<std::uint8_t> keep(n, 1);
    const DelaunayGraph g = delaunay_graph(pts);
    if (g.degenerate) {
        st.pinned = n;
        if (stats)
            *stats = st;
        return keep;
    }
    std::vector<std::uint8_t> state(n, kUnmarked);
    for (std::uint32_t i = 0; i < n; ++i) {
        const std::uint32_t v = g.rep[i];
        if (g.hull[v] || g.group_size[v] > 1 || (!pinned.empty() && pinned[i]))
            state[v] = kRelevant;
    }
    std::priority_queue<Seed, std::vector<Seed>, std::greater<>> seeds;
    for (std::uint32_t v = 0; v < n; ++v)
        if (g.rep[v] == v && state[v] == kRelevant) {
            ++st.pinned;
            seeds.push({g.x[v], g.y[v], v});
        }

    std::vector<std::uint32_t> stamp(n, kNoSlab); // slab id that reached the vertex
    std::vector<std::uint32_t> plane_id(n, kNoSlab);
    std::vector<double> dist(n, 0.0);
    std::vector<std::uint32_t> members, frontier;
    std::vector<std::array<double, 6>> plane_local; // origin (local), unit normal

    auto has_unmarked = [&](std::uint32_t v) {
        const std::uint32_t* r = g.neighbours(v);
        for (std::size_t k = 0, d = g.degree(v); k < d; ++k)
            if (state[r[k]] == kUnmarked)
                return true;
        return false;
    };
    auto make_relevant = [&](std::uint32_t v) {
        state[v] = kRelevant;
        seeds.push({g.x[v], g.y[v], v});
    };

    while (!seeds.empty()) {
        const std::uint32_t s = seeds.top().v;
        seeds.pop();
        if (!has_unmarked(s))
            continue;
        // the plane: best-shaped triangle at s with an Unmarked corner and no Redundant one
        const std::uint32_t* r = g.neighbours(s);
        const std::size_t d = g.degree(s);
        const std::size_t pairs = g.hull[s] ? (d >= 1 ? d - 1 : 0) : d;
        double best_q = 0;
        std::uint32_t ba = 0, bb = 0;
        std::array<double, 3> bn{};
        for (std::size_t k = 0; k < pairs; ++k) {
            const std::uint32_t a = r[k], b = r[(k + 1) % d];
            if (state[a] == kRedundant || state[b] == kRedundant)
                continue;
            if (state[a] != kUnmarked && state[b] != kUnmarked)
                continue;
            const double ax = g.x[a] - g.x[s], ay = g.y[a] - g.y[s], az = g.z[a] - g.z[s];
            const double bx = g.x[b] - g.x[s], by = g.y[b] - g.y[s], bz = g.z[b] - g.z[s];
            const std::array<double, 3> nn{ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx};
            const double len = std::sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
            const double cx = bx - ax, cy = by - ay, cz = bz - az;
            const double e2 = ax * ax + ay * ay + az * az + bx * bx + by * by + bz * bz + cx * cx +
                              cy * cy + cz * cz;
            if (!(e2 > 0))
                continue;
            const double q = 2 * std::sqrt(3.0) * len / e2; // 1 for an equilateral triangle
            if (q > 1e-9 && q > best_q) {
                best_q = q;
                ba = a;
                bb = b;
                bn = {nn[0] / len, nn[1] / len, nn[2] / len};
            }
        }
        if (best_q == 0) {
            for (std::size_t k = 0; k < d; ++k)
                if (state[r[k]] == kUnmarked) {
                    make_relevant(r[k]);
                    ++st.singular;
                }
            continue;
        }
        const auto slab = static_cast<std::uint32_t>(st.slabs++);
        plane_local.push_back({g.x[s], g.y[s], g.z[s], bn[0], bn[1], bn[2]});
        auto distance = [&](std::uint32_t v) {
            return std::fabs((g.x[v] - g.x[s]) * bn[0] + (g.y[v] - g.y[s]) * bn[1] +
                             (g.z[v] - g.z[s]) * bn[2]);
        };
        // flood fill from the defining corners through Unmarked vertices within eps
        members.clear();
        frontier.clear();
        for (std::uint32_t c : {s, ba, bb}) {
            stamp[c] = slab;
            dist[c] = 0;
            frontier.push_back(c);
        }
        for (std::size_t f = 0; f < frontier.size(); ++f) {
            const std::uint32_t u = frontier[f];
            const std::uint32_t* ru = g.neighbours(u);
            for (std::size_t k = 0, du = g.degree(u); k < du; ++k) {
                const std::uint32_t w = ru[k];
                if (state[w] != kUnmarked || stamp[w] == slab)
                    continue;
                const double dw = distance(w);
                if (dw <= eps) {
                    stamp[w] = slab;
                    dist[w] = dw;
                    frontier.push_back(w);
                    members.push_back(w);
                }
            }
        }
        // interior members become redundant, the slab's border relevant
        for (std::uint32_t u : members) {
            if (u == ba || u == bb)
                continue;
            bool interior = true;
            const std::uint32_t* ru = g.neighbours(u);
            for (std::size_t k = 0, du = g.degree(u); k < du && interior; ++k) {
                const std::uint32_t w = ru[k];
                interior = stamp[w] == slab || (state[w] == kRelevant && distance(w) <= eps);
            }
            if (interior) {
                state[u] = kRedundant;
                plane_id[u] = slab;
                ++st.removed;
                st.max_plane_distance = std::max(st.max_plane_distance, dist[u]);
                st.sum_plane_distance += dist[u];
            }
        }
        for (std::uint32_t u : members)
            if (state[u] == kUnmarked)
                make_relevant(u);
        for (std::uint32_t c : {ba, bb})
            if (state[c] == kUnmarked)
                make_relevant(c);
        seeds.push({g.x[s], g.y[s], s});
    }
    for (std::uint32_t i = 0; i < n; ++i) {
        const std::uint32_t v = g.rep[i];
        SCANPATH_ASSERT(state[v] != kUnmarked, "select_2dtds: a point was never marked");
        keep[i] = state[v] == kRelevant;
        if (slab_of && state[v] == kRedundant)
            (*slab_of)[i] = plane_id[v];
    }
    if (planes) {
        planes->reserve(plane_local.size());
        for (const auto& p : plane_local)
            planes->push_back({{p[0] + g.x0, p[1] + g.y0, p[2]}, {p[3], p[4], p[5]}});
    }
    if (stats)
        *stats = st;
    return keep;
}

} // namespace scanpath::geom
