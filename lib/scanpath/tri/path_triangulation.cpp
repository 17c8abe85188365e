#include "scanpath/tri/path_triangulation.hpp"

#include "scanpath/core/errors.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace scanpath::tri {

namespace {

constexpr std::uint8_t kPathCode = static_cast<std::uint8_t>(EdgeKind::Path);  // 1
constexpr std::uint8_t kInfCode = static_cast<std::uint8_t>(EdgeKind::Inf);    // 2

int count_trailing_zeros(std::uint64_t v) {
    int n = 0;
    while ((v & 1u) == 0 && n < 63) {
        v >>= 1;
        ++n;
    }
    return n;
}

} // namespace

void PathTriangulator::reserve(std::size_t points) { pts_.reserve(points); }

void PathTriangulator::add_path(const Path& path) { add_path(path.points); }

void PathTriangulator::add_path(const std::vector<PathPoint>& p) {
    if (p.empty())
        return;
    given_ += p.size();
    SCANPATH_ASSERT(pts_.size() + p.size() < 0xfff00000u, "too many points for 32-bit indices");
    start_.push_back(static_cast<std::uint32_t>(pts_.size()));
    const std::size_t n = p.size();
    for (std::size_t i = 0; i < n; ++i) {
        // ∞-run: keep its first and last point only
        if (p[i].inf && i > 0 && i + 1 < n && p[i - 1].inf && p[i + 1].inf) {
            ++dropped_;
            continue;
        }
        pts_.push_back(p[i]);
    }
}

void extract_mesh(const Triangulation& t, const std::vector<std::uint32_t>& out_id,
                  std::vector<std::array<std::uint32_t, 3>>& faces, std::vector<MeshEdge>& edges) {
    faces.clear();
    edges.clear();
    const std::size_t nt = t.triangle_slots();
    faces.reserve(nt);
    for (std::uint32_t tr = 0; tr < nt; ++tr) {
        if (t.is_ghost(tr))
            continue;
        std::array<std::uint32_t, 3> f{out_id[t.origin(3 * tr)], out_id[t.origin(3 * tr + 1)],
                                       out_id[t.origin(3 * tr + 2)]};
        if (f[1] < f[0] && f[1] < f[2])
            f = {f[1], f[2], f[0]};
        else if (f[2] < f[0] && f[2] < f[1])
            f = {f[2], f[0], f[1]};
        faces.push_back(f);
    }
    std::sort(faces.begin(), faces.end());
    for (std::uint32_t e = 0; e < t.halfedge_count(); ++e) {
        const std::uint8_t k = t.constraint(e);
        if (!k)
            continue;
        const std::uint32_t a = t.origin(e), b = t.dest(e);
        if (a > b)
            continue;
        const std::uint32_t oa = out_id[a], ob = out_id[b];
        edges.push_back({std::min(oa, ob), std::max(oa, ob), static_cast<EdgeKind>(k)});
    }
    std::sort(edges.begin(), edges.end(), [](const MeshEdge& l, const MeshEdge& r) {
        return l.a != r.a ? l.a < r.a : l.b < r.b;
    });
}

TriangulationResult PathTriangulator::finish(TriangulationWork* keep) {
    TriangulationResult res;
    res.input_points = given_;
    res.dropped_inf = dropped_;
    TriangulationWork local;
    TriangulationWork& W = keep ? *keep : local;
    W = TriangulationWork{};
    Triangulation& T = W.t;
    const auto n = static_cast<std::uint32_t>(pts_.size());
    if (n == 0)
        return res;
    W.x0 = pts_[0].x;
    W.y0 = pts_[0].y;
    T.reserve(n + n / 64 + 16);
    for (const auto& p : pts_)
        T.add_vertex(p.x - W.x0, p.y - W.y0);

    // BRIO rounds: a point is in the last round with probability 1/2, the one before with 1/4,
    // ...; within a round, input (scan) order. Stable counting sort by round.
    {
        int rounds = 0;
        while ((std::uint64_t{64} << rounds) < n && rounds < 40)
            ++rounds;
        std::vector<std::uint8_t> level(n);
        std::vector<std::uint32_t> count(static_cast<std::size_t>(rounds) + 2, 0);
        std::mt19937_64 rng(0x5ca9a7u);
        for (std::uint32_t i = 0; i < n; ++i) {
            const int tz = count_trailing_zeros(rng() | (std::uint64_t{1} << 63));
            const int l = rounds - std::min(rounds, tz);
            level[i] = static_cast<std::uint8_t>(l);
            ++count[static_cast<std::size_t>(l) + 1];
        }
        for (std::size_t l = 1; l < count.size(); ++l)
            count[l] += count[l - 1];
        std::vector<std::uint32_t> order(n);
        for (std::uint32_t i = 0; i < n; ++i)
            order[count[level[i]]++] = i;
        level.clear();
        level.shrink_to_fit();
        for (std::uint32_t v : order)
            T.insert(v);
    }
    res.degenerate = !T.has_triangles();

    // merged z per group (mean)
    W.z.assign(n, 0.0);
    {
        std::vector<std::uint32_t> cnt(n, 0);
        for (std::uint32_t i = 0; i < n; ++i) {
            const std::uint32_t r = T.rep(i);
            W.z[r] += pts_[i].z;
            ++cnt[r];
        }
        for (std::uint32_t i = 0; i < n; ++i)
            if (cnt[i] > 1)
                W.z[i] /= static_cast<double>(cnt[i]);
    }

    // Force the path edges in path order.
    std::vector<PathPoint> steiner_pts;
    std::vector<std::array<std::uint32_t, 4>> steiner_orig;  // per vertex id - n
    std::vector<std::uint32_t> steiner_slot;                 // per vertex id - n: index or kNone
    auto zx = [&](std::uint32_t v) { return T.x(v); };
    auto zy = [&](std::uint32_t v) { return T.y(v); };
    auto orig_edge = [&](std::uint32_t p, std::uint32_t q) -> std::array<std::uint32_t, 2> {
        const bool ps = p >= n, qs = q >= n;
        if (!ps && !qs)
            return {p, q};
        const double mx = 0.5 * (zx(p) + zx(q)), my = 0.5 * (zy(p) + zy(q));
        std::array<std::uint32_t, 2> best{p, q};
        double best_d = std::numeric_limits<double>::infinity();
        auto consider = [&](std::uint32_t u, std::uint32_t v) {
            const double dx = zx(v) - zx(u), dy = zy(v) - zy(u);
            const double len = std::hypot(dx, dy);
            if (!(len > 0))
                return;
            const double d = std::fabs(dx * (my - zy(u)) - dy * (mx - zx(u))) / len;
            if (d < best_d) {
                best_d = d;
                best = {u, v};
            }
        };
        for (std::uint32_t s : {p, q}) {
            if (s < n)
                continue;
            const std::uint32_t slot = s - n < steiner_slot.size() ? steiner_slot[s - n] : kNone;
            if (slot == kNone)
                continue;
            consider(steiner_orig[slot][0], steiner_orig[slot][1]);
            consider(steiner_orig[slot][2], steiner_orig[slot][3]);
        }
        return best;
    };
    auto z_on = [&](const std::array<std::uint32_t, 2>& e, double px, double py, double& len) {
        const double dx = zx(e[1]) - zx(e[0]), dy = zy(e[1]) - zy(e[0]);
        const double l2 = dx * dx + dy * dy;
        len = std::sqrt(l2);
        double t = l2 > 0 ? ((px - zx(e[0])) * dx + (py - zy(e[0])) * dy) / l2 : 0.0;
        t = std::clamp(t, 0.0, 1.0);
        return W.z[e[0]] + t * (W.z[e[1]] - W.z[e[0]]);
    };
    const Triangulation::SteinerFn on_steiner = [&](std::uint32_t s, std::uint32_t a,
                                                    std::uint32_t b, std::uint8_t ka,
                                                    std::uint32_t c, std::uint32_t d,
                                                    std::uint8_t kc) {
        const auto A = orig_edge(a, b), B = orig_edge(c, d);
        const double px = T.x(s), py = T.y(s);
        double la = 0, lb = 0;
        const double za = z_on(A, px, py, la), zb = z_on(B, px, py, lb);
        double z = zb;  // the crossed edge was forced first: it belongs to the earlier path
        if (opt_.steiner_z == SteinerZ::Weighted && la + lb > 0)
            z = (za * lb + zb * la) / (la + lb);
        PathPoint q;
        q.x = px + W.x0;
        q.y = py + W.y0;
        q.z = z;
        q.inf = ka == kInfCode && kc == kInfCode;
        q.steiner = true;
        if (steiner_slot.size() <= s - n)
            steiner_slot.resize(s - n + 1, kNone);
        steiner_slot[s - n] = static_cast<std::uint32_t>(steiner_pts.size());
        steiner_pts.push_back(q);
        steiner_orig.push_back({A[0], A[1], B[0], B[1]});
        if (W.z.size() <= s)
            W.z.resize(s + 1, 0.0);
        W.z[s] = z;
    };
    for (std::size_t p = 0; p < start_.size(); ++p) {
        const std::uint32_t b0 = start_[p];
        const std::uint32_t e0 = p + 1 < start_.size() ? start_[p + 1] : n;
        for (std::uint32_t i = b0; i + 1 < e0; ++i) {
            const std::uint32_t a = T.rep(i), b = T.rep(i + 1);
            if (a == b)
                continue;
            ++res.path_edges;
            if (res.degenerate)
                continue;
            const std::uint8_t kind = (pts_[i].inf || pts_[i + 1].inf) ? kInfCode : kPathCode;
            T.force_edge(a, b, kind, on_steiner);
        }
    }
    if (opt_.check && !res.degenerate) {
        const std::string err = check_triangulation(T, true);
        SCANPATH_ASSERT(err.empty(), "triangulation invalid: " + err);
    }
    res.counters = T.counters;
    res.steiner = steiner_pts.size();
    W.z.resize(T.vertex_count(), 0.0);

    // Output numbering: groups of equal projections in order of their first member, then
    // Steiner vertices in order of creation. Merge in place (a group's id ≤ its first index).
    W.out_id.assign(T.vertex_count(), kNone);
    res.input_vertex.resize(n);
    std::uint32_t next = 0;
    for (std::uint32_t i = 0; i < n; ++i) {
        const std::uint32_t r = T.rep(i);
        std::uint32_t& o = W.out_id[r];
        if (o == kNone) {
            o = next++;
            pts_[o] = pts_[i];
            pts_[o].z = W.z[r];
        } else {
            PathPoint& m = pts_[o];
            const PathPoint& q = pts_[i];
            m.inf = m.inf && q.inf;
            m.steiner = m.steiner && q.steiner;
            if (q.feature != FeatureKind::None &&
                (m.feature == FeatureKind::None || q.value > m.value)) {
                m.feature = q.feature;
                m.value = q.value;
            }
            ++res.merged;
        }
        res.input_vertex[i] = o;
    }
    pts_.resize(next);
    for (std::uint32_t s = n; s < T.vertex_count(); ++s) {
        const std::uint32_t slot = s - n < steiner_slot.size() ? steiner_slot[s - n] : kNone;
        if (slot == kNone)
            continue;
        W.out_id[s] = next++;
        pts_.push_back(steiner_pts[slot]);
    }
    if (!res.degenerate) {
        extract_mesh(T, W.out_id, res.faces, res.edges);
    } else {
        // No triangles: report the path edges as given.
        for (std::size_t p = 0; p < start_.size(); ++p) {
            const std::uint32_t b0 = start_[p];
            const std::uint32_t e0 = p + 1 < start_.size() ? start_[p + 1] : n;
            for (std::uint32_t i = b0; i + 1 < e0; ++i) {
                const std::uint32_t a = res.input_vertex[i], b = res.input_vertex[i + 1];
                if (a == b)
                    continue;
                const bool inf = pts_[a].inf || pts_[b].inf;
                res.edges.push_back({std::min(a, b), std::max(a, b),
                                     inf ? EdgeKind::Inf : EdgeKind::Path});
            }
        }
        std::sort(res.edges.begin(), res.edges.end(), [](const MeshEdge& l, const MeshEdge& r) {
            return l.a != r.a ? l.a < r.a : l.b < r.b;
        });
        res.edges.erase(std::unique(res.edges.begin(), res.edges.end(),
                                    [](const MeshEdge& l, const MeshEdge& r) {
                                        return l.a == r.a && l.b == r.b;
                                    }),
                        res.edges.end());
    }
    res.vertices = std::move(pts_);
    pts_ = {};
    start_ = {};
    return res;
}

TriangulationResult triangulate_paths(const std::vector<Path>& paths,
                                      const PathTriangulationOptions& opt) {
    PathTriangulator b(opt);
    std::size_t total = 0;
    for (const auto& p : paths)
        total += p.points.size();
    b.reserve(total);
    for (const auto& p : paths)
        b.add_path(p);
    return b.finish();
}

} // namespace scanpath::tri
