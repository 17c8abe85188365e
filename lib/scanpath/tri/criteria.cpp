#include "scanpath/tri/criteria.hpp"

#include "scanpath/core/errors.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <numeric>
#include <random>

namespace scanpath::tri {

namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

using V3 = std::array<double, 3>;

V3 sub(const V3& a, const V3& b) {
    return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
}
V3 cross(const V3& a, const V3& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const V3& a, const V3& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
double norm(const V3& a) {
    return std::sqrt(dot(a, a));
}
double angle(const V3& a, const V3& b) {
    return std::atan2(norm(cross(a, b)), dot(a, b));
}

V3 pos(const TriangulationWork& w, std::uint32_t v) {
    return {w.t.x(v), w.t.y(v), w.z[v]};
}

V3 normal(const TriangulationWork& w, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    const V3 pa = pos(w, a);
    return cross(sub(pos(w, b), pa), sub(pos(w, c), pa));
}

bool real(const Triangulation& t, std::uint32_t e) {
    return !t.is_ghost(e / 3);
}

// Free interior edge: both triangles real, not constrained.
bool free_interior(const Triangulation& t, std::uint32_t e) {
    return !t.constraint(e) && real(t, e) && real(t, t.twin(e));
}

double edge_abn(const TriangulationWork& w, std::uint32_t e) {
    const Triangulation& t = w.t;
    const std::uint32_t f = t.twin(e);
    const std::uint32_t a = t.origin(e), b = t.dest(e), c = t.origin(prev_he(e)),
                        d = t.origin(prev_he(f));
    return angle(normal(w, a, b, c), normal(w, b, a, d));
}

// Undo a flip done by Triangulation::flip(e): the diagonal now sits at next(e).
void unflip(Triangulation& t, std::uint32_t e) {
    t.flip(next_he(e));
}

struct Queue {
    std::deque<std::array<std::uint32_t, 2>> q;
    void push(std::uint32_t a, std::uint32_t b) { q.push_back({a, b}); }
};

void push_star(const Triangulation& t, std::uint32_t v, Queue& q) {
    const std::uint32_t s = t.edge_of(v);
    if (s == kNone)
        return;
    std::uint32_t e = s;
    do {
        const std::uint32_t d = t.dest(e);
        if (d != kInfinite)
            q.push(v, d);
        e = t.ccw_around(e);
    } while (e != s);
}

} // namespace

double abn_energy(const TriangulationWork& w) {
    const Triangulation& t = w.t;
    double s = 0;
    for (std::uint32_t e = 0; e < t.halfedge_count(); ++e)
        if (t.origin(e) < t.dest(e) && free_interior(t, e))
            s += edge_abn(w, e);
    return s;
}

double vertex_tac(const TriangulationWork& w, std::uint32_t v) {
    const Triangulation& t = w.t;
    const std::uint32_t s = t.edge_of(v);
    if (s == kNone || t.rep(v) != v)
        return 0;
    // star in counter-clockwise order
    static thread_local std::vector<V3> dirs;
    dirs.clear();
    const V3 pv = pos(w, v);
    std::uint32_t e = s;
    do {
        const std::uint32_t u = t.dest(e);
        if (u == kInfinite)
            return 0; // hull vertex
        V3 q = sub(pos(w, u), pv);
        const double l = norm(q);
        dirs.push_back({q[0] / l, q[1] / l, q[2] / l});
        e = t.ccw_around(e);
    } while (e != s);
    const std::size_t k = dirs.size();
    const V3* D = dirs.data();
    double sum_theta = 0;
    for (std::size_t i = 0; i < k; ++i)
        sum_theta += angle(D[i], D[(i + 1) % k]);
    const double K = kTwoPi - sum_theta;
    // K+: perimeter of the spherical convex hull of the directions. A pointed cone whose
    // projection surrounds v contains +z or -z, so its extreme rays keep the star order.
    double kplus = 0;
    static thread_local std::vector<std::uint32_t> keep;
    for (int pole = 1; pole >= -1; pole -= 2) {
        keep.resize(k);
        std::iota(keep.begin(), keep.end(), 0u);
        bool changed = true;
        while (changed && keep.size() >= 3) {
            changed = false;
            for (std::size_t i = 0; i < keep.size() && keep.size() >= 3;) {
                const std::size_t m = keep.size();
                const V3& a = D[keep[(i + m - 1) % m]];
                const V3& b = D[keep[i]];
                const V3& c = D[keep[(i + 1) % m]];
                const double det = dot(a, cross(b, c));
                if (pole * det <= 0) {
                    keep.erase(keep.begin() + static_cast<std::ptrdiff_t>(i));
                    changed = true;
                } else {
                    ++i;
                }
            }
        }
        if (keep.size() < 3)
            continue;
        bool ok = true;
        double per = 0;
        for (std::size_t i = 0; i < keep.size() && ok; ++i) {
            const V3& a = D[keep[i]];
            const V3& b = D[keep[(i + 1) % keep.size()]];
            ok = a[0] * b[1] - a[1] * b[0] > 0; // gap below π around the pole
            per += angle(a, b);
        }
        if (ok && per < kTwoPi) {
            kplus = kTwoPi - per;
            break;
        }
    }
    const double kminus = kplus - K;
    return kplus + kminus;
}

double tac_energy(const TriangulationWork& w) {
    double s = 0;
    for (std::uint32_t v = 0; v < w.t.vertex_count(); ++v)
        s += vertex_tac(w, v);
    return s;
}

std::uint64_t improve_abn(TriangulationWork& w) {
    Triangulation& t = w.t;
    Queue q;
    for (std::uint32_t e = 0; e < t.halfedge_count(); ++e)
        if (t.origin(e) < t.dest(e) && free_interior(t, e))
            q.push(t.origin(e), t.dest(e));
    std::uint64_t flips = 0;
    std::uint64_t guard = 0;
    const std::uint64_t cap = 200 * static_cast<std::uint64_t>(t.halfedge_count()) + 1000;
    while (!q.q.empty()) {
        SCANPATH_ASSERT(++guard < cap, "ABN improvement does not terminate");
        const auto [u, v] = q.q.front();
        q.q.pop_front();
        const std::uint32_t e = t.find_edge(u, v);
        if (e == kNone || !free_interior(t, e) || !t.flippable(e))
            continue;
        // energy of the edge and its four neighbours, before and after
        const std::uint32_t f = t.twin(e);
        const std::uint32_t c = t.origin(prev_he(e)), d = t.origin(prev_he(f));
        const std::array<std::uint32_t, 4> around{next_he(e), prev_he(e), next_he(f), prev_he(f)};
        double before = edge_abn(w, e);
        for (std::uint32_t h : around)
            if (free_interior(t, h))
                before += edge_abn(w, h);
        t.flip(e);
        double after = edge_abn(w, next_he(e));
        std::array<std::uint32_t, 4> now{};
        // the same four edges after the flip, found by their endpoints
        const std::array<std::array<std::uint32_t, 2>, 4> ends{{{u, d}, {d, v}, {v, c}, {c, u}}};
        for (std::size_t i = 0; i < 4; ++i) {
            now[i] = t.find_edge(ends[i][0], ends[i][1]);
            if (now[i] != kNone && free_interior(t, now[i]))
                after += edge_abn(w, now[i]);
        }
        if (after < before - 1e-12 * (1 + before)) {
            ++flips;
            for (const auto& p : ends)
                q.push(p[0], p[1]);
        } else {
            unflip(t, e);
        }
    }
    return flips;
}

namespace {

// Greedy TAC descent from a queue; tac[] holds each vertex's TAC and is kept current.
std::uint64_t tac_descent(TriangulationWork& w, std::vector<double>& tac, Queue& q, double* total) {
    Triangulation& t = w.t;
    std::uint64_t flips = 0, guard = 0;
    const std::uint64_t cap = 400 * static_cast<std::uint64_t>(t.halfedge_count()) + 1000;
    while (!q.q.empty()) {
        SCANPATH_ASSERT(++guard < cap, "TAC improvement does not terminate");
        const auto [u, v] = q.q.front();
        q.q.pop_front();
        const std::uint32_t e = t.find_edge(u, v);
        if (e == kNone || !free_interior(t, e) || !t.flippable(e))
            continue;
        const std::uint32_t c = t.origin(prev_he(e)), d = t.origin(prev_he(t.twin(e)));
        const std::array<std::uint32_t, 4> vs{u, v, c, d};
        double before = 0;
        for (std::uint32_t x : vs)
            before += tac[x];
        t.flip(e);
        std::array<double, 4> nt{};
        double after = 0;
        for (std::size_t i = 0; i < 4; ++i) {
            nt[i] = vertex_tac(w, vs[i]);
            after += nt[i];
        }
        if (after < before - 1e-12 * (1 + before)) {
            ++flips;
            for (std::size_t i = 0; i < 4; ++i)
                tac[vs[i]] = nt[i];
            if (total)
                *total += after - before;
            for (std::uint32_t x : vs)
                push_star(t, x, q);
        } else {
            unflip(t, e);
        }
    }
    return flips;
}

std::vector<double> all_tac(const TriangulationWork& w) {
    std::vector<double> tac(w.t.vertex_count(), 0.0);
    for (std::uint32_t v = 0; v < tac.size(); ++v)
        tac[v] = vertex_tac(w, v);
    return tac;
}

} // namespace

std::uint64_t improve_tac(TriangulationWork& w) {
    Triangulation& t = w.t;
    auto tac = all_tac(w);
    Queue q;
    for (std::uint32_t e = 0; e < t.halfedge_count(); ++e)
        if (t.origin(e) < t.dest(e) && free_interior(t, e))
            q.push(t.origin(e), t.dest(e));
    return tac_descent(w, tac, q, nullptr);
}

EaResult optimize_tac_ea(TriangulationWork& w, const EaOptions& opt) {
    SCANPATH_ASSERT(opt.parents >= 1 && opt.offspring >= 1 && opt.generations >= 0,
                    "bad EA options");
    struct Member {
        TriangulationWork w;
        std::vector<double> tac;
        double total = 0;
    };
    EaResult res;
    std::mt19937_64 rng(opt.seed);
    std::vector<Member> pop;
    {
        Member m;
        m.w = w;
        m.tac = all_tac(m.w);
        m.total = std::accumulate(m.tac.begin(), m.tac.end(), 0.0);
        res.tac_start = m.total;
        pop.assign(static_cast<std::size_t>(opt.parents), m);
    }
    std::size_t free_edges = 0;
    for (std::uint32_t e = 0; e < w.t.halfedge_count(); ++e)
        free_edges += w.t.origin(e) < w.t.dest(e) && free_interior(w.t, e);
    const double m0 = std::max(1.0, opt.mutation * static_cast<double>(free_edges));
    const auto ne = static_cast<std::uint64_t>(w.t.halfedge_count());
    for (int g = 0; g < opt.generations && ne > 0; ++g) {
        const auto m = static_cast<std::size_t>(std::max(1.0, std::floor(m0 / (1.0 + g))));
        std::vector<Member> kids;
        kids.reserve(static_cast<std::size_t>(opt.offspring));
        for (int j = 0; j < opt.offspring; ++j) {
            const Member& parent = pop[rng() % pop.size()];
            Member kid = parent;
            Triangulation& t = kid.w.t;
            Queue q;
            for (std::size_t f = 0; f < m; ++f) {
                for (int attempt = 0; attempt < 64; ++attempt) {
                    const auto e = static_cast<std::uint32_t>(rng() % ne);
                    if (!free_interior(t, e) || !t.flippable(e))
                        continue;
                    const std::uint32_t u = t.origin(e), v = t.dest(e);
                    const std::uint32_t c = t.origin(prev_he(e)), d = t.origin(prev_he(t.twin(e)));
                    t.flip(e);
                    ++res.flips;
                    for (std::uint32_t x : {u, v, c, d}) {
                        const double nt = vertex_tac(kid.w, x);
                        kid.total += nt - kid.tac[x];
                        kid.tac[x] = nt;
                    }
                    for (std::uint32_t x : {u, v, c, d})
                        push_star(t, x, q);
                    break;
                }
            }
            res.flips += tac_descent(kid.w, kid.tac, q, &kid.total);
            kids.push_back(std::move(kid));
        }
        // truncation selection over parents + offspring (stable: parents win ties)
        std::vector<Member*> all;
        for (auto& p : pop)
            all.push_back(&p);
        for (auto& k : kids)
            all.push_back(&k);
        std::stable_sort(all.begin(), all.end(),
                         [](const Member* a, const Member* b) { return a->total < b->total; });
        std::vector<Member> next;
        next.reserve(pop.size());
        for (std::size_t i = 0; i < pop.size(); ++i)
            next.push_back(std::move(*all[i]));
        pop = std::move(next);
        ++res.generations;
    }
    w = std::move(pop[0].w);
    res.tac_best = tac_energy(w);
    return res;
}

} // namespace scanpath::tri
