#include "scanpath/tri/path_triangulation.hpp"

#include "scanpath/core/errors.hpp"
#include "scanpath/core/parallel.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>

namespace scanpath::tri {

namespace {

constexpr std::uint8_t kPathCode = static_cast<std::uint8_t>(EdgeKind::Path); // 1
constexpr std::uint8_t kInfCode = static_cast<std::uint8_t>(EdgeKind::Inf);   // 2

int count_trailing_zeros(std::uint64_t v) {
    int n = 0;
    while ((v & 1u) == 0 && n < 63) {
        v >>= 1;
        ++n;
    }
    return n;
}

// Position of cell (x, y) along the Hilbert curve filling a 2^16 × 2^16 grid.
std::uint32_t hilbert_index(std::uint32_t x, std::uint32_t y) {
    constexpr std::uint32_t kN = 1u << 16;
    std::uint32_t d = 0;
    for (std::uint32_t s = kN / 2; s > 0; s /= 2) {
        const std::uint32_t rx = (x & s) ? 1u : 0u, ry = (y & s) ? 1u : 0u;
        d += s * s * ((3u * rx) ^ ry);
        if (ry == 0) {
            if (rx == 1) {
                x = kN - 1 - x;
                y = kN - 1 - y;
            }
            std::swap(x, y);
        }
    }
    return d;
}

} // namespace

void PathTriangulator::reserve(std::size_t points) {
    pts_.reserve(points);
    advise_huge_pages(pts_.data(), pts_.capacity() * sizeof(PathPoint));
}

void PathTriangulator::add_path(const Path& path) {
    add_path(path.points);
}

void PathTriangulator::add_path(const std::vector<PathPoint>& p) {
    if (p.empty())
        return;
    given_ += p.size();
    SCANPATH_ASSERT(pts_.size() + p.size() < 0xfff00000u, "too many points for 32-bit indices");
    start_.push_back(static_cast<std::uint32_t>(pts_.size()));
    const std::size_t n = p.size();
    for (std::size_t i = 0; i < n; ++i) {
        // ∞-run: keep its first and last point only
        if (p[i].inf && ((i > 0 && i + 1 < n && p[i - 1].inf && p[i + 1].inf) ||
                         (opt_.skip_measured_inf && !p[i].steiner))) {
            ++dropped_;
            continue;
        }
        pts_.push_back(p[i]);
    }
}

void extract_edges(const Triangulation& t, const std::vector<std::uint32_t>& out_id,
                   std::uint32_t nv, std::vector<MeshEdge>& edges) {
    // Two passes over the constrained half-edges: count per smaller end, then fill buckets
    // in place; a small sort inside each bucket. O(n), no second copy.
    const std::size_t nh = t.halfedge_count();
    std::vector<std::uint32_t> start(static_cast<std::size_t>(nv) + 1, 0);
    auto ends = [&](std::uint32_t e, std::uint32_t& a, std::uint32_t& b) {
        const std::uint32_t oa = out_id[t.origin(e)], ob = out_id[t.dest(e)];
        a = std::min(oa, ob);
        b = std::max(oa, ob);
    };
    std::size_t ne = 0;
    for (std::uint32_t e = 0; e < nh; ++e) {
        if (!t.constraint(e) || t.origin(e) > t.dest(e))
            continue;
        std::uint32_t a = 0, b = 0;
        ends(e, a, b);
        ++start[a + 1];
        ++ne;
    }
    for (std::size_t i = 0; i < nv; ++i)
        start[i + 1] += start[i];
    edges.clear();
    edges.resize(ne);
    for (std::uint32_t e = 0; e < nh; ++e) {
        const std::uint8_t k = t.constraint(e);
        if (!k || t.origin(e) > t.dest(e))
            continue;
        std::uint32_t a = 0, b = 0;
        ends(e, a, b);
        edges[start[a]++] = {a, b, static_cast<EdgeKind>(k)};
    }
    std::uint32_t lo = 0;
    for (std::size_t k = 0; k < nv; ++k) {
        const std::uint32_t hi = start[k];
        if (hi - lo > 1)
            std::sort(edges.begin() + lo, edges.begin() + hi,
                      [](const MeshEdge& l, const MeshEdge& r) { return l.b < r.b; });
        lo = hi;
    }
}

void extract_faces(const Triangulation& t, const std::vector<std::uint32_t>& out_id,
                   std::uint32_t nv, std::vector<std::array<std::uint32_t, 3>>& faces) {
    // Canonical faces: rotated so the smallest index comes first, then sorted. Filled in
    // place by buckets of the first index (two passes over the triangles, no second copy).
    const std::size_t nt = t.triangle_slots();
    auto canon = [&](std::uint32_t tr) {
        std::array<std::uint32_t, 3> f{out_id[t.origin(3 * tr)], out_id[t.origin(3 * tr + 1)],
                                       out_id[t.origin(3 * tr + 2)]};
        if (f[1] < f[0] && f[1] < f[2])
            f = {f[1], f[2], f[0]};
        else if (f[2] < f[0] && f[2] < f[1])
            f = {f[2], f[0], f[1]};
        return f;
    };
    std::vector<std::uint32_t> start(static_cast<std::size_t>(nv) + 1, 0);
    std::size_t nf = 0;
    for (std::uint32_t tr = 0; tr < nt; ++tr) {
        if (t.is_ghost(tr))
            continue;
        ++start[canon(tr)[0] + 1];
        ++nf;
    }
    for (std::size_t i = 0; i < nv; ++i)
        start[i + 1] += start[i];
    faces.clear();
    faces.reserve(nf);
    advise_huge_pages(faces.data(), nf * sizeof(faces[0]));
    faces.resize(nf);
    for (std::uint32_t tr = 0; tr < nt; ++tr) {
        if (t.is_ghost(tr))
            continue;
        const auto f = canon(tr);
        faces[start[f[0]]++] = f;
    }
    std::uint32_t b = 0;
    for (std::size_t k = 0; k < nv; ++k) {
        const std::uint32_t e = start[k];
        if (e - b > 1)
            std::sort(faces.begin() + b, faces.begin() + e);
        b = e;
    }
}

void extract_mesh(const Triangulation& t, const std::vector<std::uint32_t>& out_id,
                  std::vector<std::array<std::uint32_t, 3>>& faces, std::vector<MeshEdge>& edges) {
    std::uint32_t nv = 0;
    for (std::uint32_t o : out_id)
        if (o != kNone)
            nv = std::max(nv, o + 1);
    extract_edges(t, out_id, nv, edges);
    extract_faces(t, out_id, nv, faces);
}

namespace {

double now_seconds() {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}

// Bounding box of the local coordinates of vertices [0, n), grown from the origin (the
// first point).
struct LocalBox {
    double minx = 0, maxx = 0, miny = 0, maxy = 0;
};

LocalBox local_box(const Triangulation& T, std::uint32_t n) {
    LocalBox b;
    for (std::uint32_t i = 0; i < n; ++i) {
        b.minx = std::min(b.minx, T.x(i));
        b.maxx = std::max(b.maxx, T.x(i));
        b.miny = std::min(b.miny, T.y(i));
        b.maxy = std::max(b.maxy, T.y(i));
    }
    return b;
}

// Vertices [0, n) in Hilbert order over a 2^16 grid on the box (`cells` per side), input
// (scan) order among points of one grid cell: two stable radix passes over the 32-bit key.
std::vector<std::uint32_t> hilbert_order(const Triangulation& T, std::uint32_t n,
                                         const LocalBox& bb, double cells) {
    std::vector<std::uint32_t> order(n), tmp(n), key(n);
    const double side = std::max(bb.maxx - bb.minx, bb.maxy - bb.miny);
    const double q = side > 0 ? (cells - 1) / side : 0.0;
    for (std::uint32_t i = 0; i < n; ++i) {
        const auto cx = static_cast<std::uint32_t>((T.x(i) - bb.minx) * q);
        const auto cy = static_cast<std::uint32_t>((T.y(i) - bb.miny) * q);
        key[i] = hilbert_index(std::min(cx, 65535u), std::min(cy, 65535u));
        order[i] = i;
    }
    std::vector<std::uint32_t> cnt(65537);
    for (int pass = 0; pass < 2; ++pass) {
        const int sh = 16 * pass;
        std::fill(cnt.begin(), cnt.end(), 0);
        for (std::uint32_t i = 0; i < n; ++i)
            ++cnt[((key[order[i]] >> sh) & 0xffff) + 1];
        for (std::size_t b = 1; b < cnt.size(); ++b)
            cnt[b] += cnt[b - 1];
        for (std::uint32_t i = 0; i < n; ++i)
            tmp[cnt[(key[order[i]] >> sh) & 0xffff]++] = order[i];
        order.swap(tmp);
    }
    return order;
}

// BRIO rounds: a point is in the last round with probability 1/2, the one before with 1/4,
// ... (a fixed seed); a stable sort by round keeps the given order inside each round.
void sort_into_rounds(std::vector<std::uint32_t>& order) {
    const auto n = static_cast<std::uint32_t>(order.size());
    int rounds = 0;
    while ((std::uint64_t{64} << rounds) < n && rounds < 40)
        ++rounds;
    std::vector<std::uint32_t> tmp(n), key(n);
    std::mt19937_64 rng(0x5ca9a7u);
    for (std::uint32_t i = 0; i < n; ++i) {
        const int tz = count_trailing_zeros(rng() | (std::uint64_t{1} << 63));
        key[i] = static_cast<std::uint32_t>(rounds - std::min(rounds, tz));
    }
    std::vector<std::uint32_t> cnt(static_cast<std::size_t>(rounds) + 2, 0);
    for (std::uint32_t i = 0; i < n; ++i)
        ++cnt[key[i] + 1];
    for (std::size_t l = 1; l < cnt.size(); ++l)
        cnt[l] += cnt[l - 1];
    for (std::uint32_t i = 0; i < n; ++i)
        tmp[cnt[key[order[i]]]++] = order[i];
    order.swap(tmp);
}

// Insert the vertices in `order`. Walk start: the last inserted vertex (close in Hilbert
// order), the previous point of the scan when it is in already, or the last vertex inserted
// in the point's cell of a coarse grid (about 8 points per cell) — whichever is closest.
void insert_in_order(Triangulation& T, const std::vector<std::uint32_t>& order,
                     const LocalBox& bb) {
    const double w = std::max(bb.maxx - bb.minx, 1e-300), hgt = std::max(bb.maxy - bb.miny, 1e-300);
    const double cells = std::max(1.0, static_cast<double>(order.size()) / 8.0);
    double cs = std::sqrt(w * hgt / cells);
    if (!(cs > 0) || !std::isfinite(cs))
        cs = std::max(w, hgt);
    const auto gx = static_cast<std::uint32_t>(std::clamp(w / cs + 1, 1.0, 4096.0));
    const auto gy = static_cast<std::uint32_t>(std::clamp(hgt / cs + 1, 1.0, 4096.0));
    const double sx = gx / w, sy = gy / hgt;
    std::vector<std::uint32_t> cell_last(static_cast<std::size_t>(gx) * gy, kNone);
    auto cell_of = [&](std::uint32_t v) {
        const auto cx = static_cast<std::uint32_t>(
            std::clamp((T.x(v) - bb.minx) * sx, 0.0, static_cast<double>(gx - 1)));
        const auto cy = static_cast<std::uint32_t>(
            std::clamp((T.y(v) - bb.miny) * sy, 0.0, static_cast<double>(gy - 1)));
        return static_cast<std::size_t>(cy) * gx + cx;
    };
    auto d2 = [&](std::uint32_t a, std::uint32_t b) {
        const double dx = T.x(a) - T.x(b), dy = T.y(a) - T.y(b);
        return dx * dx + dy * dy;
    };
    std::uint32_t last = kNone;
    for (std::uint32_t v : order) {
        const std::size_t c = cell_of(v);
        std::uint32_t from = last;
        if (v > 0 && T.edge_of(v - 1) != kNone && (from == kNone || d2(v - 1, v) < d2(from, v)))
            from = v - 1;
        const std::uint32_t g = cell_last[c];
        if (g != kNone && T.edge_of(g) != kNone && (from == kNone || d2(g, v) < d2(from, v)))
            from = g;
        if (T.insert(v, from == kNone ? kNone : T.edge_of(from)) == v) {
            cell_last[c] = v;
            last = v;
        }
    }
}

// Merged z per group of equal projections: the mean, kept in the representative.
void merge_duplicate_z(const Triangulation& T, std::vector<PathPoint>& pts) {
    if (!T.counters.duplicates)
        return;
    const auto n = static_cast<std::uint32_t>(pts.size());
    std::vector<std::uint32_t> cnt(n, 1);
    for (std::uint32_t i = 0; i < n; ++i) {
        const std::uint32_t r = T.rep(i);
        if (r != i) {
            pts[r].z += pts[i].z;
            ++cnt[r];
        }
    }
    for (std::uint32_t i = 0; i < n; ++i)
        if (cnt[i] > 1)
            pts[i].z /= static_cast<double>(cnt[i]);
}

// The Steiner vertices created while forcing the path edges: their points (z interpolated
// on the two crossing path edges) and the original edges they lie on.
class SteinerPoints {
public:
    SteinerPoints(const Triangulation& T, const std::vector<PathPoint>& pts, double x0, double y0,
                  SteinerZ mode)
        : T_(T), pts_(pts), n_(static_cast<std::uint32_t>(pts.size())), x0_(x0), y0_(y0),
          mode_(mode) {}

    // Triangulation::force_edge's callback: Steiner vertex s where a–b crosses c–d.
    void add(std::uint32_t s, std::uint32_t a, std::uint32_t b, std::uint8_t ka, std::uint32_t c,
             std::uint32_t d, std::uint8_t kc) {
        const auto A = orig_edge(a, b), B = orig_edge(c, d);
        const double px = T_.x(s), py = T_.y(s);
        double la = 0, lb = 0;
        const double za = z_on(A, px, py, la), zb = z_on(B, px, py, lb);
        double z = zb; // the crossed edge was forced first: it belongs to the earlier path
        if (mode_ == SteinerZ::Weighted && la + lb > 0)
            z = (za * lb + zb * la) / (la + lb);
        PathPoint q;
        q.x = px + x0_;
        q.y = py + y0_;
        q.z = z;
        q.inf = ka == kInfCode && kc == kInfCode;
        q.steiner = true;
        if (slot_.size() <= s - n_)
            slot_.resize(s - n_ + 1, kNone);
        slot_[s - n_] = static_cast<std::uint32_t>(pts_s_.size());
        pts_s_.push_back(q);
        orig_.push_back({A[0], A[1], B[0], B[1]});
    }

    std::size_t size() const { return pts_s_.size(); }
    // The point of triangulation vertex s ≥ n, or nullptr when s is unused.
    const PathPoint* point(std::uint32_t s) const {
        const std::uint32_t k = s - n_ < slot_.size() ? slot_[s - n_] : kNone;
        return k == kNone ? nullptr : &pts_s_[k];
    }

private:
    double zx(std::uint32_t v) const { return T_.x(v); }
    double zy(std::uint32_t v) const { return T_.y(v); }
    double zof(std::uint32_t v) const { return v < n_ ? pts_[v].z : pts_s_[slot_[v - n_]].z; }

    // The original path edge that the piece p–q of a forced edge lies on.
    std::array<std::uint32_t, 2> orig_edge(std::uint32_t p, std::uint32_t q) const {
        const bool ps = p >= n_, qs = q >= n_;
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
            if (s < n_)
                continue;
            const std::uint32_t k = s - n_ < slot_.size() ? slot_[s - n_] : kNone;
            if (k == kNone)
                continue;
            consider(orig_[k][0], orig_[k][1]);
            consider(orig_[k][2], orig_[k][3]);
        }
        return best;
    }

    // z on edge e at the foot of (px, py); len = the edge's length.
    double z_on(const std::array<std::uint32_t, 2>& e, double px, double py, double& len) const {
        const double dx = zx(e[1]) - zx(e[0]), dy = zy(e[1]) - zy(e[0]);
        const double l2 = dx * dx + dy * dy;
        len = std::sqrt(l2);
        double t = l2 > 0 ? ((px - zx(e[0])) * dx + (py - zy(e[0])) * dy) / l2 : 0.0;
        t = std::clamp(t, 0.0, 1.0);
        return zof(e[0]) + t * (zof(e[1]) - zof(e[0]));
    }

    const Triangulation& T_;
    const std::vector<PathPoint>& pts_;
    const std::uint32_t n_;
    const double x0_, y0_;
    const SteinerZ mode_;
    std::vector<PathPoint> pts_s_;
    std::vector<std::array<std::uint32_t, 4>> orig_; // per Steiner point: its two edges
    std::vector<std::uint32_t> slot_;                // per vertex id - n: index or kNone
};

// Force the path edges in path order (counted in res.path_edges even when degenerate).
void force_path_edges(Triangulation& T, const std::vector<PathPoint>& pts,
                      const std::vector<std::uint32_t>& start, SteinerPoints& steiner,
                      TriangulationResult& res) {
    const auto n = static_cast<std::uint32_t>(pts.size());
    const Triangulation::SteinerFn on_steiner =
        [&](std::uint32_t s, std::uint32_t a, std::uint32_t b, std::uint8_t ka, std::uint32_t c,
            std::uint32_t d, std::uint8_t kc) { steiner.add(s, a, b, ka, c, d, kc); };
    for (std::size_t p = 0; p < start.size(); ++p) {
        const std::uint32_t b0 = start[p];
        const std::uint32_t e0 = p + 1 < start.size() ? start[p + 1] : n;
        for (std::uint32_t i = b0; i + 1 < e0; ++i) {
            const std::uint32_t a = T.rep(i), b = T.rep(i + 1);
            if (a == b)
                continue;
            ++res.path_edges;
            if (res.degenerate)
                continue;
            const std::uint8_t kind = (pts[i].inf || pts[i + 1].inf) ? kInfCode : kPathCode;
            T.force_edge(a, b, kind, on_steiner);
        }
    }
}

// The criteria's z per triangulation vertex.
void keep_vertex_z(const Triangulation& T, const std::vector<PathPoint>& pts,
                   const SteinerPoints& steiner, TriangulationWork& W) {
    const auto n = static_cast<std::uint32_t>(pts.size());
    W.z.assign(T.vertex_count(), 0.0);
    for (std::uint32_t v = 0; v < n; ++v)
        W.z[v] = pts[v].z;
    for (std::uint32_t s = n; s < T.vertex_count(); ++s)
        if (const PathPoint* q = steiner.point(s))
            W.z[s] = q->z;
}

// Output numbering: groups of equal projections in order of their first member, then
// Steiner vertices in order of creation. Merges in place (a group's id ≤ its first index)
// and appends the Steiner points; returns the vertex count.
std::uint32_t number_vertices(const Triangulation& T, std::vector<PathPoint>& pts,
                              const SteinerPoints& steiner, TriangulationWork& W,
                              TriangulationResult& res) {
    const auto n = static_cast<std::uint32_t>(pts.size());
    W.out_id.assign(T.vertex_count(), kNone);
    res.input_vertex.resize(n);
    std::uint32_t next = 0;
    for (std::uint32_t i = 0; i < n; ++i) {
        const std::uint32_t r = T.rep(i);
        std::uint32_t& o = W.out_id[r];
        if (o == kNone) {
            o = next++;
            const double zm = pts[r].z;
            pts[o] = pts[i];
            pts[o].z = zm;
        } else {
            PathPoint& m = pts[o];
            const PathPoint& q = pts[i];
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
    pts.resize(next);
    for (std::uint32_t s = n; s < T.vertex_count(); ++s) {
        const PathPoint* q = steiner.point(s);
        if (!q)
            continue;
        W.out_id[s] = next++;
        pts.push_back(*q);
    }
    return next;
}

// No triangles: the path edges as given, sorted, each once.
void list_path_edges(const std::vector<PathPoint>& pts, const std::vector<std::uint32_t>& start,
                     std::uint32_t n, TriangulationResult& res) {
    for (std::size_t p = 0; p < start.size(); ++p) {
        const std::uint32_t b0 = start[p];
        const std::uint32_t e0 = p + 1 < start.size() ? start[p + 1] : n;
        for (std::uint32_t i = b0; i + 1 < e0; ++i) {
            const std::uint32_t a = res.input_vertex[i], b = res.input_vertex[i + 1];
            if (a == b)
                continue;
            const bool inf = pts[a].inf || pts[b].inf;
            res.edges.push_back(
                {std::min(a, b), std::max(a, b), inf ? EdgeKind::Inf : EdgeKind::Path});
        }
    }
    std::sort(res.edges.begin(), res.edges.end(), [](const MeshEdge& l, const MeshEdge& r) {
        return l.a != r.a ? l.a < r.a : l.b < r.b;
    });
    res.edges.erase(
        std::unique(res.edges.begin(), res.edges.end(),
                    [](const MeshEdge& l, const MeshEdge& r) { return l.a == r.a && l.b == r.b; }),
        res.edges.end());
}

} // namespace

TriangulationResult PathTriangulator::finish(TriangulationWork* keep) {
    TriangulationResult res;
    res.input_points = given_;
    res.dropped_inf = dropped_;
    TriangulationWork local;
    TriangulationWork& W = keep ? *keep : local;
    W = TriangulationWork{};
    const auto n = static_cast<std::uint32_t>(pts_.size());
    if (n == 0)
        return res;
    const double t0 = now_seconds();
    insert_points(W);
    res.degenerate = !W.t.has_triangles();
    const double t1 = now_seconds();
    res.seconds_insert = t1 - t0;
    merge_duplicate_z(W.t, pts_);
    {
        SteinerPoints steiner(W.t, pts_, W.x0, W.y0, opt_.steiner_z);
        force_path_edges(W.t, pts_, start_, steiner, res);
        if (opt_.check && !res.degenerate) {
            const std::string err = check_triangulation(W.t, true);
            SCANPATH_ASSERT(err.empty(), "triangulation invalid: " + err);
        }
        res.seconds_force = now_seconds() - t1;
        res.counters = W.t.counters;
        res.steiner = steiner.size();
        if (keep)
            keep_vertex_z(W.t, pts_, steiner, W);
        number_vertices(W.t, pts_, steiner, W, res);
    }
    extract_result(W, n, keep != nullptr, res);
    res.vertices = std::move(pts_);
    pts_ = {};
    start_ = {};
    return res;
}

void PathTriangulator::insert_points(TriangulationWork& W) {
    Triangulation& T = W.t;
    const auto n = static_cast<std::uint32_t>(pts_.size());
    W.x0 = pts_[0].x;
    W.y0 = pts_[0].y;
    T.reserve(n + n / 4 + 16); // room for Steiner points: address space only
    for (const auto& p : pts_)
        T.add_vertex(p.x - W.x0, p.y - W.y0);
    // BRIO rounds, Hilbert order within a round: O(n) by stable radix sorts. The Hilbert
    // order gives the walks and the triangle memory locality even where the scan revisits a
    // region (a second raster across the first).
    const LocalBox bb = local_box(T, n);
    std::vector<std::uint32_t> order = hilbert_order(T, n, bb, opt_.hilbert_cells);
    sort_into_rounds(order);
    insert_in_order(T, order, bb);
}

void PathTriangulator::extract_result(TriangulationWork& W, std::uint32_t n, bool keep,
                                      TriangulationResult& res) const {
    const auto next = static_cast<std::uint32_t>(pts_.size());
    if (res.degenerate) {
        list_path_edges(pts_, start_, n, res);
        return;
    }
    // Both only read the finished triangulation (no adjacency): the edges on a second
    // thread while this one extracts the faces.
    if (!keep)
        W.t.drop_adjacency();
    run_side_by_side([&] { extract_faces(W.t, W.out_id, next, res.faces); },
                     [&] { extract_edges(W.t, W.out_id, next, res.edges); });
    if (!keep)
        W = TriangulationWork{};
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
