#include "scanpath/geom/reduce_dtpss.hpp"

#include "scanpath/core/errors.hpp"
#include "scanpath/geom/predicates.hpp"
#include "scanpath/geom/reduce_delaunay.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <tuple>

namespace scanpath::geom {

namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;
using V3 = std::array<double, 3>;

V3 cross(const V3& a, const V3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const V3& a, const V3& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
double angle_between(const V3& a, const V3& b) {
    return std::atan2(std::sqrt(dot(cross(a, b), cross(a, b))), dot(a, b));
}

} // namespace

double star_tac(const V3& v, const V3* ring, std::size_t k) {
    if (k < 3)
        return 0;
    static thread_local std::vector<V3> dir;
    static thread_local std::vector<std::uint32_t> hull;
    dir.resize(k);
    for (std::size_t i = 0; i < k; ++i) {
        const V3 d{ring[i][0] - v[0], ring[i][1] - v[1], ring[i][2] - v[2]};
        const double l = std::sqrt(dot(d, d));
        dir[i] = {d[0] / l, d[1] / l, d[2] / l};
    }
    double theta = 0;
    for (std::size_t i = 0; i < k; ++i)
        theta += angle_between(dir[i], dir[(i + 1) % k]);
    const double K = kTwoPi - theta;
    // K+: the star's cone is pointed exactly when v is a vertex of the star's convex hull;
    // then (the projections surround v) it contains +z or -z, and the hull's edges at v are
    // the extreme directions, in star order: drop directions that are not strictly convex as
    // seen from that pole until none is left to drop.
    double kplus = 0;
    for (int pole = 1; pole >= -1; pole -= 2) {
        hull.resize(k);
        for (std::size_t i = 0; i < k; ++i)
            hull[i] = static_cast<std::uint32_t>(i);
        for (bool dropped = true; dropped && hull.size() >= 3;) {
            dropped = false;
            std::size_t i = 0;
            while (i < hull.size() && hull.size() >= 3) {
                const std::size_t m = hull.size();
                const V3& a = dir[hull[(i + m - 1) % m]];
                const V3& b = dir[hull[i]];
                const V3& c = dir[hull[(i + 1) % m]];
                if (pole * dot(a, cross(b, c)) <= 0) {
                    hull.erase(hull.begin() + static_cast<std::ptrdiff_t>(i));
                    dropped = true;
                } else {
                    ++i;
                }
            }
        }
        if (hull.size() < 3)
            continue;
        bool surrounds = true; // every gap between extreme directions below pi around the pole
        double perimeter = 0;
        for (std::size_t i = 0; i < hull.size() && surrounds; ++i) {
            const V3& a = dir[hull[i]];
            const V3& b = dir[hull[(i + 1) % hull.size()]];
            surrounds = a[0] * b[1] - a[1] * b[0] > 0;
            perimeter += angle_between(a, b);
        }
        if (surrounds && perimeter < kTwoPi) {
            kplus = kTwoPi - perimeter;
            break;
        }
    }
    return 2 * kplus - K; // K+ + K-, K- = K+ - K
}

namespace {

struct Entry {
    double tac;
    std::uint32_t v, version;
    bool operator>(const Entry& o) const { return std::tie(tac, v) > std::tie(o.tac, o.v); }
};

class Remover {
public:
    Remover(const DelaunayGraph& g, const std::vector<std::uint8_t>& pinned, double eps,
            DtpssStats& st)
        : g_(g), eps_(eps), st_(st) {
        const std::size_t n = g.size();
        rings_.resize(n);
        removable_.assign(n, 0);
        removed_.assign(n, 0);
        version_.assign(n, 0);
        for (std::uint32_t v = 0; v < n; ++v) {
            if (g.rep[v] != v)
                continue;
            rings_[v].assign(g.neighbours(v), g.neighbours(v) + g.degree(v));
            removable_[v] = !g.hull[v] && g.group_size[v] == 1;
        }
        if (!pinned.empty())
            for (std::uint32_t i = 0; i < n; ++i)
                if (pinned[i])
                    removable_[g.rep[i]] = 0;
        for (std::uint32_t v = 0; v < n; ++v)
            if (removable_[v]) {
                ++st_.candidates;
                update(v);
            }
    }

    void run() {
        while (!heap_.empty()) {
            const Entry e = heap_.top();
            heap_.pop();
            if (removed_[e.v] || e.version != version_[e.v])
                continue;
            remove(e.v, e.tac);
        }
    }

    bool removed(std::uint32_t v) const { return removed_[v] != 0; }
    const std::vector<std::uint32_t>& ring(std::uint32_t v) const { return rings_[v]; }

private:
    V3 pos(std::uint32_t v) const { return {g_.x[v], g_.y[v], g_.z[v]}; }

    void update(std::uint32_t v) {
        const auto& r = rings_[v];
        star_.resize(r.size());
        for (std::size_t i = 0; i < r.size(); ++i)
            star_[i] = pos(r[i]);
        const double t = star_tac(pos(v), star_.data(), star_.size());
        ++st_.tac_evaluations;
        ++version_[v];
        if (t < eps_)
            heap_.push({t, v, version_[v]});
    }

    int orient(std::uint32_t a, std::uint32_t b, std::uint32_t c) const {
        return orient2d(g_.x[a], g_.y[a], g_.x[b], g_.y[b], g_.x[c], g_.y[c]);
    }

    // Triangulate the star polygon of v (P, ccw) into tris_ by ears.
    void triangulate_hole(const std::vector<std::uint32_t>& P) {
        const std::size_t k = P.size();
        tris_.clear();
        nxt_.resize(k);
        prv_.resize(k);
        for (std::size_t i = 0; i < k; ++i) {
            nxt_[i] = static_cast<std::uint32_t>((i + 1) % k);
            prv_[i] = static_cast<std::uint32_t>((i + k - 1) % k);
        }
        std::uint32_t head = 0;
        std::size_t m = k;
        auto find_ear = [&](bool delaunay) -> std::uint32_t {
            std::uint32_t i = head;
            for (std::size_t t = 0; t < m; ++t, i = nxt_[i]) {
                const std::uint32_t a = prv_[i], c = nxt_[i];
                if (orient(P[a], P[i], P[c]) <= 0)
                    continue;
                bool ok = true;
                for (std::uint32_t j = nxt_[c]; j != a && ok; j = nxt_[j]) {
                    if (delaunay) {
                        ok = incircle(g_.x[P[a]], g_.y[P[a]], g_.x[P[i]], g_.y[P[i]], g_.x[P[c]],
                                      g_.y[P[c]], g_.x[P[j]], g_.y[P[j]]) <= 0;
                    } else {
                        ok = !(orient(P[a], P[i], P[j]) >= 0 && orient(P[i], P[c], P[j]) >= 0 &&
                               orient(P[c], P[a], P[j]) >= 0);
                    }
                }
                if (ok)
                    return i;
            }
            return 0xffffffffu;
        };
        while (m > 3) {
            std::uint32_t i = find_ear(true);
            if (i == 0xffffffffu) {
                i = find_ear(false);
                ++st_.fallback_ears;
            }
            SCANPATH_ASSERT(i != 0xffffffffu, "dtpss: no ear in a star polygon");
            const std::uint32_t a = prv_[i], c = nxt_[i];
            tris_.push_back({P[a], P[i], P[c]});
            nxt_[a] = c;
            prv_[c] = a;
            head = c;
            --m;
        }
        const std::uint32_t a = prv_[head], c = nxt_[head];
        SCANPATH_ASSERT(orient(P[a], P[head], P[c]) > 0, "dtpss: degenerate last triangle");
        tris_.push_back({P[a], P[head], P[c]});
    }

    void remove(std::uint32_t v, double tac) {
        const std::vector<std::uint32_t> P = rings_[v];
        const std::size_t k = P.size();
        SCANPATH_ASSERT(k >= 3, "dtpss: interior vertex with fewer than 3 neighbours");
        triangulate_hole(P);
        // audit: vertical distance of v from the new surface over its x-y
        for (const auto& t : tris_) {
            if (orient(t[0], t[1], v) < 0 || orient(t[1], t[2], v) < 0 || orient(t[2], t[0], v) < 0)
                continue;
            const double x1 = g_.x[t[1]] - g_.x[t[0]], y1 = g_.y[t[1]] - g_.y[t[0]];
            const double x2 = g_.x[t[2]] - g_.x[t[0]], y2 = g_.y[t[2]] - g_.y[t[0]];
            const double px = g_.x[v] - g_.x[t[0]], py = g_.y[v] - g_.y[t[0]];
            const double det = x1 * y2 - x2 * y1;
            const double l1 = (px * y2 - x2 * py) / det, l2 = (x1 * py - px * y1) / det;
            const double z =
                g_.z[t[0]] + l1 * (g_.z[t[1]] - g_.z[t[0]]) + l2 * (g_.z[t[2]] - g_.z[t[0]]);
            const double dv = std::fabs(g_.z[v] - z);
            st_.max_dev = std::max(st_.max_dev, dv);
            st_.sum_dev += dv;
            break;
        }
        // rings of the polygon vertices: v is replaced by the new diagonals at each
        for (std::size_t i = 0; i < k; ++i) {
            const std::uint32_t q = P[i], after = P[(i + 1) % k], before = P[(i + k - 1) % k];
            auto& r = rings_[q];
            const auto it = std::find(r.begin(), r.end(), v);
            SCANPATH_ASSERT(it != r.end(), "dtpss: ring is not symmetric");
            const std::size_t p = static_cast<std::size_t>(it - r.begin());
            const std::size_t d = r.size();
            if (g_.hull[q])
                SCANPATH_ASSERT(p > 0 && p + 1 < d && r[p - 1] == after && r[p + 1] == before,
                                "dtpss: hull ring out of order");
            else
                SCANPATH_ASSERT(r[(p + d - 1) % d] == after && r[(p + 1) % d] == before,
                                "dtpss: ring out of order");
            chain_.clear();
            for (std::uint32_t cur = after;;) {
                std::uint32_t nx = 0xffffffffu;
                for (const auto& t : tris_)
                    for (int c = 0; c < 3; ++c)
                        if (t[c] == q && t[(c + 1) % 3] == cur)
                            nx = t[(c + 2) % 3];
                SCANPATH_ASSERT(nx != 0xffffffffu, "dtpss: hole triangles do not close");
                if (nx == before)
                    break;
                chain_.push_back(nx);
                cur = nx;
            }
            r.erase(it);
            r.insert(r.begin() + static_cast<std::ptrdiff_t>(p), chain_.begin(), chain_.end());
        }
        removed_[v] = 1;
        rings_[v].clear();
        rings_[v].shrink_to_fit();
        ++st_.removed;
        st_.max_removed_tac = std::max(st_.max_removed_tac, tac);
        for (std::uint32_t q : P)
            if (removable_[q])
                update(q);
    }

    const DelaunayGraph& g_;
    double eps_;
    DtpssStats& st_;
    std::vector<std::vector<std::uint32_t>> rings_;
    std::vector<std::uint8_t> removable_, removed_;
    std::vector<std::uint32_t> version_;
    std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap_;
    std::vector<V3> star_;
    std::vector<std::array<std::uint32_t, 3>> tris_;
    std::vector<std::uint32_t> nxt_, prv_, chain_;
};

} // namespace

std::vector<std::uint8_t> select_dtpss(const std::vector<PathPoint>& pts,
                                       const std::vector<std::uint8_t>& pinned, double eps,
                                       DtpssStats* stats,
                                       std::vector<std::array<std::uint32_t, 3>>* faces) {
    SCANPATH_ASSERT(eps >= 0, "select_dtpss: eps must be >= 0");
    SCANPATH_ASSERT(pinned.empty() || pinned.size() == pts.size(), "select_dtpss: pinned size");
    const std::size_t n = pts.size();
    DtpssStats st;
    std::vector<std::uint8_t> keep(n, 1);
    if (faces)
        faces->clear();
    const DelaunayGraph g = delaunay_graph(pts);
    if (g.degenerate) {
        if (stats)
            *stats = st;
        return keep;
    }
    Remover rm(g, pinned, eps, st);
    rm.run();
    for (std::uint32_t i = 0; i < n; ++i)
        keep[i] = !rm.removed(g.rep[i]);
    if (faces) {
        for (std::uint32_t u = 0; u < n; ++u) {
            if (g.rep[u] != u || rm.removed(u))
                continue;
            const auto& r = rm.ring(u);
            const std::size_t d = r.size();
            const std::size_t pairs = g.hull[u] ? (d ? d - 1 : 0) : d;
            for (std::size_t k = 0; k < pairs; ++k) {
                const std::uint32_t a = r[k], b = r[(k + 1) % d];
                if (u < a && u < b)
                    faces->push_back({u, a, b});
            }
        }
        std::sort(faces->begin(), faces->end());
    }
    if (stats)
        *stats = st;
    return keep;
}

} // namespace scanpath::geom
