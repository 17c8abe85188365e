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

// The plane of one slab: through the seed s and the other corners a, b of one Delaunay
// triangle at s; `q` its shape quality (0: none found).
struct SlabSeed {
    double q = 0;
    std::uint32_t a = 0, b = 0;
    std::array<double, 3> normal{};
};

// The marking of the Delaunay graph's vertices (steps 1-4 of the header) and what it
// records per vertex and per slab.
class SlabSelector {
  public:
    SlabSelector(const DelaunayGraph& g, double eps)
        : g_(g), eps_(eps), n_(g.size()), state_(n_, kUnmarked), stamp_(n_, kNoSlab),
          plane_id_(n_, kNoSlab), dist_(n_, 0.0) {}

    // Step 1: hull vertices, pinned points and groups of equal x-y are Relevant seeds.
    void mark_initial(const std::vector<std::uint8_t>& pinned) {
        for (std::uint32_t i = 0; i < n_; ++i) {
            const std::uint32_t v = g_.rep[i];
            if (g_.hull[v] || g_.group_size[v] > 1 || (!pinned.empty() && pinned[i]))
                state_[v] = kRelevant;
        }
        for (std::uint32_t v = 0; v < n_; ++v)
            if (g_.rep[v] == v && state_[v] == kRelevant) {
                ++st_.pinned;
                seeds_.push({g_.x[v], g_.y[v], v});
            }
    }

    // Steps 2-4 until no seed has Unmarked neighbours.
    void run() {
        while (!seeds_.empty()) {
            const std::uint32_t s = seeds_.top().v;
            seeds_.pop();
            if (!has_unmarked(s))
                continue;
            const SlabSeed p = best_plane(s);
            if (p.q == 0) {
                make_neighbours_relevant(s);
                continue;
            }
            grow_slab(s, p);
            seeds_.push({g_.x[s], g_.y[s], s});
        }
    }

    // Keep flags (and slab ids) per input point; the planes in input coordinates.
    void write(std::vector<std::uint8_t>& keep, std::vector<std::uint32_t>* slab_of,
               std::vector<SlabPlane>* planes) const {
        for (std::uint32_t i = 0; i < keep.size(); ++i) {
            const std::uint32_t v = g_.rep[i];
            SCANPATH_ASSERT(state_[v] != kUnmarked, "select_2dtds: a point was never marked");
            keep[i] = state_[v] == kRelevant;
            if (slab_of && state_[v] == kRedundant)
                (*slab_of)[i] = plane_id_[v];
        }
        if (planes) {
            planes->reserve(plane_local_.size());
            for (const auto& p : plane_local_)
                planes->push_back({{p[0] + g_.x0, p[1] + g_.y0, p[2]}, {p[3], p[4], p[5]}});
        }
    }

    const Tds2Stats& stats() const { return st_; }

  private:
    bool has_unmarked(std::uint32_t v) const {
        const std::uint32_t* r = g_.neighbours(v);
        for (std::size_t k = 0, d = g_.degree(v); k < d; ++k)
            if (state_[r[k]] == kUnmarked)
                return true;
        return false;
    }

    void make_relevant(std::uint32_t v) {
        state_[v] = kRelevant;
        seeds_.push({g_.x[v], g_.y[v], v});
    }

    // No plane at s: its Unmarked neighbours are singular, Relevant.
    void make_neighbours_relevant(std::uint32_t s) {
        const std::uint32_t* r = g_.neighbours(s);
        for (std::size_t k = 0, d = g_.degree(s); k < d; ++k)
            if (state_[r[k]] == kUnmarked) {
                make_relevant(r[k]);
                ++st_.singular;
            }
    }

    // Step 2: the best-shaped triangle at s with an Unmarked corner and no Redundant one.
    SlabSeed best_plane(std::uint32_t s) const {
        const std::uint32_t* r = g_.neighbours(s);
        const std::size_t d = g_.degree(s);
        const std::size_t pairs = g_.hull[s] ? (d >= 1 ? d - 1 : 0) : d;
        SlabSeed best;
        for (std::size_t k = 0; k < pairs; ++k) {
            const std::uint32_t a = r[k], b = r[(k + 1) % d];
            if (state_[a] == kRedundant || state_[b] == kRedundant)
                continue;
            if (state_[a] != kUnmarked && state_[b] != kUnmarked)
                continue;
            consider_triangle(s, a, b, best);
        }
        return best;
    }

    void consider_triangle(std::uint32_t s, std::uint32_t a, std::uint32_t b,
                           SlabSeed& best) const {
        const double ax = g_.x[a] - g_.x[s], ay = g_.y[a] - g_.y[s], az = g_.z[a] - g_.z[s];
        const double bx = g_.x[b] - g_.x[s], by = g_.y[b] - g_.y[s], bz = g_.z[b] - g_.z[s];
        const std::array<double, 3> nn{ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx};
        const double len = std::sqrt(nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2]);
        const double cx = bx - ax, cy = by - ay, cz = bz - az;
        const double e2 =
            ax * ax + ay * ay + az * az + bx * bx + by * by + bz * bz + cx * cx + cy * cy + cz * cz;
        if (!(e2 > 0))
            return;
        const double q = 2 * std::sqrt(3.0) * len / e2; // 1 for an equilateral triangle
        if (q > 1e-9 && q > best.q) {
            best.q = q;
            best.a = a;
            best.b = b;
            best.normal = {nn[0] / len, nn[1] / len, nn[2] / len};
        }
    }

    double distance(std::uint32_t v, std::uint32_t s, const std::array<double, 3>& bn) const {
        return std::fabs((g_.x[v] - g_.x[s]) * bn[0] + (g_.y[v] - g_.y[s]) * bn[1] +
                         (g_.z[v] - g_.z[s]) * bn[2]);
    }

    // Steps 3-4 for the slab around plane p at s.
    void grow_slab(std::uint32_t s, const SlabSeed& p) {
        const auto slab = static_cast<std::uint32_t>(st_.slabs++);
        plane_local_.push_back({g_.x[s], g_.y[s], g_.z[s], p.normal[0], p.normal[1], p.normal[2]});
        flood_fill(s, p, slab);
        retire_interior(s, p, slab);
        for (std::uint32_t u : members_)
            if (state_[u] == kUnmarked)
                make_relevant(u);
        for (std::uint32_t c : {p.a, p.b})
            if (state_[c] == kUnmarked)
                make_relevant(c);
    }

    // Step 3: breadth first from the defining corners through Unmarked vertices within eps.
    void flood_fill(std::uint32_t s, const SlabSeed& p, std::uint32_t slab) {
        members_.clear();
        frontier_.clear();
        for (std::uint32_t c : {s, p.a, p.b}) {
            stamp_[c] = slab;
            dist_[c] = 0;
            frontier_.push_back(c);
        }
        for (std::size_t f = 0; f < frontier_.size(); ++f) {
            const std::uint32_t u = frontier_[f];
            const std::uint32_t* ru = g_.neighbours(u);
            for (std::size_t k = 0, du = g_.degree(u); k < du; ++k) {
                const std::uint32_t w = ru[k];
                if (state_[w] != kUnmarked || stamp_[w] == slab)
                    continue;
                const double dw = distance(w, s, p.normal);
                if (dw <= eps_) {
                    stamp_[w] = slab;
                    dist_[w] = dw;
                    frontier_.push_back(w);
                    members_.push_back(w);
                }
            }
        }
    }

    // Step 4: interior members become Redundant.
    void retire_interior(std::uint32_t s, const SlabSeed& p, std::uint32_t slab) {
        for (std::uint32_t u : members_) {
            if (u == p.a || u == p.b)
                continue;
            bool interior = true;
            const std::uint32_t* ru = g_.neighbours(u);
            for (std::size_t k = 0, du = g_.degree(u); k < du && interior; ++k) {
                const std::uint32_t w = ru[k];
                interior = stamp_[w] == slab ||
                           (state_[w] == kRelevant && distance(w, s, p.normal) <= eps_);
            }
            if (interior) {
                state_[u] = kRedundant;
                plane_id_[u] = slab;
                ++st_.removed;
                st_.max_plane_distance = std::max(st_.max_plane_distance, dist_[u]);
                st_.sum_plane_distance += dist_[u];
            }
        }
    }

    const DelaunayGraph& g_;
    const double eps_;
    const std::size_t n_;
    Tds2Stats st_;
    std::vector<std::uint8_t> state_;
    std::vector<std::uint32_t> stamp_;    // slab id that reached the vertex
    std::vector<std::uint32_t> plane_id_; // slab of a Redundant vertex
    std::vector<double> dist_;            // distance to the plane of the slab that reached it
    std::vector<std::uint32_t> members_, frontier_;
    std::vector<std::array<double, 6>> plane_local_; // origin (local), unit normal
    std::priority_queue<Seed, std::vector<Seed>, std::greater<>> seeds_;
};

} // namespace

std::vector<std::uint8_t> select_2dtds(const std::vector<PathPoint>& pts,
                                       const std::vector<std::uint8_t>& pinned, double eps,
                                       Tds2Stats* stats, std::vector<std::uint32_t>* slab_of,
                                       std::vector<SlabPlane>* planes) {
    SCANPATH_ASSERT(eps >= 0, "select_2dtds: eps must be >= 0");
    SCANPATH_ASSERT(pinned.empty() || pinned.size() == pts.size(), "select_2dtds: pinned size");
    const std::size_t n = pts.size();
    if (slab_of)
        slab_of->assign(n, kNoSlab);
    if (planes)
        planes->clear();
    std::vector<std::uint8_t> keep(n, 1);
    const DelaunayGraph g = delaunay_graph(pts);
    if (g.degenerate) {
        if (stats) {
            *stats = Tds2Stats{};
            stats->pinned = n;
        }
        return keep;
    }
    SlabSelector sel(g, eps);
    sel.mark_initial(pinned);
    sel.run();
    sel.write(keep, slab_of, planes);
    if (stats)
        *stats = sel.stats();
    return keep;
}

} // namespace scanpath::geom
