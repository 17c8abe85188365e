#include "scanpath/tri/triangulation.hpp"

#include "scanpath/core/errors.hpp"
#include "scanpath/geom/predicates.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace scanpath::tri {

void Triangulation::reserve(std::size_t n) {
    xy_.reserve(2 * n);
    vt_.reserve(n);
    rep_.reserve(n);
    tri_.reserve(6 * n + 16);
    twin_.reserve(6 * n + 16);
    flag_.reserve(6 * n + 16);
}

std::uint32_t Triangulation::add_vertex(double px, double py) {
    const auto v = static_cast<std::uint32_t>(vt_.size());
    SCANPATH_ASSERT(v < kInfinite - 1, "too many vertices for 32-bit indices");
    xy_.push_back(px);
    xy_.push_back(py);
    max_abs_ = std::max(max_abs_, std::max(std::fabs(px), std::fabs(py)));
    vt_.push_back(kNone);
    rep_.push_back(v);
    return v;
}

int Triangulation::orient(std::uint32_t a, std::uint32_t b, std::uint32_t c) const {
    return geom::orient2d(x(a), y(a), x(b), y(b), x(c), y(c));
}

std::uint32_t Triangulation::new_triangle() {
    const auto t = static_cast<std::uint32_t>(tri_.size() / 3);
    SCANPATH_ASSERT(tri_.size() + 3 < 0xfffffff0u, "too many triangles for 32-bit indices");
    const std::size_t s = tri_.size();
    tri_.resize(s + 3);
    twin_.resize(s + 3);
    flag_.resize(s + 3);
    for (std::size_t i = s; i < s + 3; ++i) {
        tri_[i] = kInfinite;
        twin_[i] = kNone;
        flag_[i] = 0;
    }
    return t;
}

std::uint32_t Triangulation::find_edge(std::uint32_t a, std::uint32_t b) const {
    const std::uint32_t start = vt_[a];
    if (start == kNone)
        return kNone;
    std::uint32_t e = start;
    std::size_t guard = 0;
    do {
        if (tri_[next_he(e)] == b)
            return e;
        e = ccw_around(e);
        SCANPATH_ASSERT(++guard < (1u << 26), "vertex star does not close");
    } while (e != start);
    return kNone;
}

bool Triangulation::is_hull_vertex(std::uint32_t v) const {
    const std::uint32_t start = vt_[v];
    if (start == kNone)
        return false;
    std::uint32_t e = start;
    do {
        if (tri_[next_he(e)] == kInfinite)
            return true;
        e = ccw_around(e);
    } while (e != start);
    return false;
}

std::uint32_t Triangulation::real_edge(std::uint32_t e) const {
    if (e == kNone || e >= tri_.size())
        return 0;
    const std::uint32_t t = e / 3;
    if (is_ghost(t))
        return twin_[3 * t]; // ghosts keep their hull edge in slot 0
    return e;
}

void Triangulation::start_triangulation(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    if (orient(a, b, c) < 0)
        std::swap(b, c);
    const std::uint32_t t = new_triangle();
    const std::uint32_t e = 3 * t;
    tri_[e] = a;
    tri_[e + 1] = b;
    tri_[e + 2] = c;
    // Ghosts (y, x, ∞) across each hull edge x→y: slot 0 y→x, slot 1 x→∞, slot 2 ∞→y.
    const std::uint32_t gab = 3 * new_triangle(), gbc = 3 * new_triangle(),
                        gca = 3 * new_triangle();
    auto set_ghost = [&](std::uint32_t g, std::uint32_t yv, std::uint32_t xv) {
        tri_[g] = yv;
        tri_[g + 1] = xv;
        tri_[g + 2] = kInfinite;
    };
    set_ghost(gab, b, a);
    set_ghost(gbc, c, b);
    set_ghost(gca, a, c);
    link(e, gab);
    link(e + 1, gbc);
    link(e + 2, gca);
    // ghost x→∞ (slot 1) meets the previous ghost's ∞→x (slot 2)
    link(gab + 1, gca + 2);
    link(gbc + 1, gab + 2);
    link(gca + 1, gbc + 2);
    vt_[a] = e;
    vt_[b] = e + 1;
    vt_[c] = e + 2;
    last_ = e;
}

std::pair<Triangulation::Where, std::uint32_t> Triangulation::locate(double px, double py,
                                                                     std::uint32_t start) {
    std::uint32_t t = real_edge(start) / 3;
    std::uint32_t entered = kNone;
    std::size_t guard = 0;
    for (;;) {
        ++counters.walk_steps;
        SCANPATH_ASSERT(++guard < (1u << 30), "point location does not terminate");
        const std::uint32_t base = 3 * t;
        const std::uint32_t r = rnd() % 3;
        int o[3] = {1, 1, 1};
        bool moved = false;
        for (std::uint32_t k = 0; k < 3; ++k) {
            const std::uint32_t h = base + (r + k) % 3;
            if (h == entered)
                continue;
            const std::uint32_t a = tri_[h], b = tri_[next_he(h)];
            const int s = geom::orient2d(x(a), y(a), x(b), y(b), px, py);
            o[h - base] = s;
            if (s < 0) {
                const std::uint32_t g = twin_[h];
                const std::uint32_t tg = g / 3;
                if (is_ghost(tg))
                    return {Where::Outside, g};
                entered = g;
                t = tg;
                moved = true;
                break;
            }
        }
        if (moved)
            continue;
        const int zeros = (o[0] == 0) + (o[1] == 0) + (o[2] == 0);
        if (zeros == 0)
            return {Where::Inside, base};
        if (zeros == 1) {
            for (std::uint32_t i = 0; i < 3; ++i)
                if (o[i] == 0)
                    return {Where::OnEdge, base + i};
        }
        // two zero edges: their shared vertex equals the point
        for (std::uint32_t i = 0; i < 3; ++i) {
            const std::uint32_t j = (i + 1) % 3;
            if (o[i] == 0 && o[j] == 0)
                return {Where::OnVertex, base + j};
        }
        SCANPATH_ASSERT(false, "degenerate triangle met during point location");
    }
}

void Triangulation::split_triangle(std::uint32_t e, std::uint32_t v) {
    const std::uint32_t t = e / 3;
    const std::uint32_t e0 = 3 * t, e1 = e0 + 1, e2 = e0 + 2;
    const std::uint32_t a = tri_[e0], b = tri_[e1], c = tri_[e2];
    const std::uint32_t h = 3 * new_triangle();
    const std::uint32_t g = 3 * new_triangle();
    const std::uint32_t tw1 = twin_[e1], tw2 = twin_[e2];
    const std::uint8_t fl1 = flag_[e1], fl2 = flag_[e2];
    tri_[e2] = v; // T0 = (a, b, v)
    tri_[h] = b;  // T1 = (b, c, v)
    tri_[h + 1] = c;
    tri_[h + 2] = v;
    tri_[g] = c; // T2 = (c, a, v)
    tri_[g + 1] = a;
    tri_[g + 2] = v;
    link(h, tw1);
    flag_[h] = fl1;
    link(g, tw2);
    flag_[g] = fl2;
    link(e1, h + 2);
    link(h + 1, g + 2);
    link(g + 1, e2);
    flag_[e1] = flag_[e2] = 0;
    vt_[v] = e2;
    vt_[b] = h;
    vt_[c] = h + 1;
    vt_[a] = e0;
    legal_stack_.push_back(e0);
    legal_stack_.push_back(h);
    legal_stack_.push_back(g);
}

void Triangulation::split_edge(std::uint32_t e, std::uint32_t v) {
    const std::uint32_t e1 = next_he(e), e2 = prev_he(e);
    const std::uint32_t f = twin_[e], f1 = next_he(f), f2 = prev_he(f);
    const std::uint32_t a = tri_[e], b = tri_[e1], c = tri_[e2], d = tri_[f2];
    const std::uint8_t fe = flag_[e];
    const std::uint32_t tw_e1 = twin_[e1], tw_f1 = twin_[f1];
    const std::uint8_t fl_e1 = flag_[e1], fl_f1 = flag_[f1];
    const std::uint32_t n = 3 * new_triangle(); // N1 = (v, b, c)
    const std::uint32_t m = 3 * new_triangle(); // N2 = (v, a, d)
    tri_[n] = v;
    tri_[n + 1] = b;
    tri_[n + 2] = c;
    tri_[m] = v;
    tri_[m + 1] = a;
    tri_[m + 2] = d;
    tri_[e1] = v; // T1' = (a, v, c)
    tri_[f1] = v; // T2' = (b, v, d)
    link(n + 1, tw_e1);
    flag_[n + 1] = fl_e1;
    link(n + 2, e1);
    link(n, f);
    link(m + 1, tw_f1);
    flag_[m + 1] = fl_f1;
    link(m + 2, f1);
    link(m, e);
    flag_[e] = flag_[m] = flag_[f] = flag_[n] = fe;
    flag_[e1] = flag_[n + 2] = flag_[f1] = flag_[m + 2] = 0;
    vt_[v] = n;
    vt_[b] = n + 1;
    vt_[a] = e;
    legal_stack_.push_back(e2);
    legal_stack_.push_back(n + 1);
    if (d != kInfinite) {
        legal_stack_.push_back(f2);
        legal_stack_.push_back(m + 1);
    }
}

void Triangulation::insert_outside(std::uint32_t g, std::uint32_t v) {
    // g: slot 0 of a ghost whose hull edge sees v. Extend to the whole visible chain.
    auto visible = [&](std::uint32_t gt) {
        const std::uint32_t b0 = 3 * gt;
        return geom::orient2d(x(tri_[b0]), y(tri_[b0]), x(tri_[b0 + 1]), y(tri_[b0 + 1]), x(v),
                              y(v)) > 0;
    };
    std::uint32_t first = g / 3, last = g / 3;
    for (;;) {
        const std::uint32_t p = twin_[3 * first + 1] / 3; // previous hull edge's ghost
        if (p == last || !visible(p))
            break;
        first = p;
    }
    for (;;) {
        const std::uint32_t q = twin_[3 * last + 2] / 3; // next hull edge's ghost
        if (q == first || !visible(q))
            break;
        last = q;
    }
    const std::uint32_t before = twin_[3 * first + 1]; // slot 2 of the ghost before the chain
    const std::uint32_t after = twin_[3 * last + 2];   // slot 1 of the ghost after the chain
    const std::uint32_t xs = tri_[3 * first + 1];
    const std::uint32_t xe = tri_[3 * last];
    // relabel the chain: ∞ → v (the ghosts become real triangles (x_{j+1}, x_j, v))
    for (std::uint32_t t = first;; t = twin_[3 * t + 2] / 3) {
        tri_[3 * t + 2] = v;
        legal_stack_.push_back(3 * t);
        if (t == last)
            break;
    }
    const std::uint32_t h1 = 3 * new_triangle(); // (v, xs, ∞)
    const std::uint32_t h2 = 3 * new_triangle(); // (xe, v, ∞)
    tri_[h1] = v;
    tri_[h1 + 1] = xs;
    tri_[h1 + 2] = kInfinite;
    tri_[h2] = xe;
    tri_[h2 + 1] = v;
    tri_[h2 + 2] = kInfinite;
    link(h1, 3 * first + 1);
    link(h1 + 1, before);
    link(h1 + 2, h2 + 1);
    link(h2, 3 * last + 2);
    link(h2 + 2, after);
    vt_[v] = 3 * first + 2;
}

void Triangulation::legalize(std::uint32_t v) {
    while (!legal_stack_.empty()) {
        const std::uint32_t e = legal_stack_.back();
        legal_stack_.pop_back();
        if (flag_[e])
            continue;
        const std::uint32_t f = twin_[e];
        const std::uint32_t tf = f / 3;
        if (tri_[3 * tf + 2] == kInfinite) // ghosts hold ∞ in slot 2
            continue;
        const std::uint32_t a = tri_[e], b = tri_[next_he(e)], d = tri_[prev_he(f)];
        if (geom::incircle(x(a), y(a), x(b), y(b), x(v), y(v), x(d), y(d)) > 0) {
            flip(e);
            ++counters.insert_flips;
            legal_stack_.push_back(e);
            legal_stack_.push_back(prev_he(f));
        }
    }
}

void Triangulation::flip(std::uint32_t e) {
    const std::uint32_t e1 = next_he(e), e2 = prev_he(e);
    const std::uint32_t f = twin_[e], f1 = next_he(f), f2 = prev_he(f);
    const std::uint32_t a = tri_[e], b = tri_[e1], c = tri_[e2], d = tri_[f2];
    const std::uint32_t h_ad = twin_[f1], h_bc = twin_[e1];
    const std::uint8_t fl_ad = flag_[f1], fl_bc = flag_[e1];
    tri_[e1] = d;
    tri_[f1] = c;
    link(e, h_ad);
    flag_[e] = fl_ad;
    link(f, h_bc);
    flag_[f] = fl_bc;
    link(e1, f1);
    flag_[e1] = flag_[f1] = 0;
    vt_[a] = e;
    vt_[b] = f;
    vt_[c] = f1;
    vt_[d] = e1;
}

bool Triangulation::flippable(std::uint32_t e) const {
    const std::uint32_t f = twin_[e];
    if (is_ghost(e / 3) || is_ghost(f / 3))
        return false;
    const std::uint32_t a = tri_[e], b = tri_[next_he(e)], c = tri_[prev_he(e)],
                        d = tri_[prev_he(f)];
    const int o1 = orient(c, d, a), o2 = orient(c, d, b);
    return o1 * o2 < 0;
}

bool Triangulation::locally_delaunay(std::uint32_t e) const {
    const std::uint32_t f = twin_[e];
    if (is_ghost(e / 3) || is_ghost(f / 3))
        return true;
    const std::uint32_t a = tri_[e], b = tri_[next_he(e)], c = tri_[prev_he(e)],
                        d = tri_[prev_he(f)];
    return geom::incircle(x(a), y(a), x(b), y(b), x(c), y(c), x(d), y(d)) <= 0;
}

std::uint32_t Triangulation::insert(std::uint32_t v, std::uint32_t hint) {
    if (tri_.empty()) {
        // Wait for a first non-degenerate triple.
        pending_.push_back(v);
        const std::uint32_t p0 = pending_[0];
        if (seed1_ == kNone) {
            if (x(v) != x(p0) || y(v) != y(p0))
                seed1_ = v;
            return kNone;
        }
        if (orient(p0, seed1_, v) == 0)
            return kNone;
        start_triangulation(p0, seed1_, v);
        const std::uint32_t s1 = seed1_;
        std::vector<std::uint32_t> rest;
        rest.swap(pending_);
        for (std::uint32_t p : rest)
            if (p != p0 && p != s1 && p != v)
                insert_point(p, kNone);
        return rep_[v];
    }
    return insert_point(v, hint);
}

std::uint32_t Triangulation::insert_point(std::uint32_t v, std::uint32_t hint) {
    const auto [where, e] = locate(x(v), y(v), hint == kNone ? last_ : hint);
    switch (where) {
    case Where::OnVertex: {
        const std::uint32_t w = tri_[e];
        rep_[v] = w;
        ++counters.duplicates;
        last_ = e;
        return w;
    }
    case Where::Inside:
        split_triangle(e, v);
        break;
    case Where::OnEdge:
        split_edge(e, v);
        break;
    case Where::Outside:
        insert_outside(e, v);
        break;
    }
    legalize(v);
    last_ = vt_[v];
    return v;
}

// The segment a–b being forced, with the side and nearness tests of its steps.
struct Triangulation::SegmentProbe {
    const Triangulation& t;
    double ax, ay, bx, by;
    double dxab, dyab, len2, snap;

    SegmentProbe(const Triangulation& tr, std::uint32_t a, std::uint32_t b)
        : t(tr), ax(tr.x(a)), ay(tr.y(a)), bx(tr.x(b)), by(tr.y(b)), dxab(bx - ax), dyab(by - ay),
          len2(dxab * dxab + dyab * dyab), snap(tr.snap_distance()) {}

    // Which side of a→b q lies on (exact): > 0 left, < 0 right, 0 on the line.
    int side(std::uint32_t q) const { return geom::orient2d(ax, ay, bx, by, t.x(q), t.y(q)); }
    // q lies ahead of a in the direction of b.
    bool ahead(std::uint32_t q) const {
        return (t.x(q) - ax) * (bx - ax) + (t.y(q) - ay) * (by - ay) > 0;
    }
    // A vertex within rounding distance of the segment's interior counts as lying on it
    // (Steiner points of earlier crossings are rounded): split there instead of creating
    // a new crossing next to it.
    bool near(std::uint32_t q) const {
        const double qx = t.x(q) - ax, qy = t.y(q) - ay;
        const double tt = qx * dxab + qy * dyab;
        if (!(tt > 0 && tt < len2))
            return false;
        const double area = dxab * qy - dyab * qx;
        const double lhs = area * area, rhs = snap * snap * len2;
        if (std::isfinite(lhs) && std::isfinite(rhs) && (area == 0 || std::isnormal(lhs)) &&
            (snap == 0 || std::isnormal(rhs)))
            return lhs <= rhs;
        // coordinates near the readers' limits (1e100, 1e-100) overflow or underflow the
        // squares: inf <= inf or 0 <= 0 made every vertex "near" and the forcing split forever
        // (fuzz_triangulate, 2026-12-20); the unsquared form stays in range
        return std::fabs(area) <= snap * std::sqrt(len2);
    }
};

void Triangulation::force_edge(std::uint32_t a0, std::uint32_t b0, std::uint8_t kind,
                               const SteinerFn& on_steiner) {
    SCANPATH_ASSERT(kind != 0, "constraint kind must be non-zero");
    work_.clear();
    dirty_.clear();
    work_.push_back({a0, b0, kind});
    std::size_t guard = 0;
    while (!work_.empty()) {
        SCANPATH_ASSERT(++guard < (1u << 24), "constraint forcing does not terminate");
        const Seg s = work_.back();
        work_.pop_back();
        force_piece(s, on_steiner);
    }
    restore_delaunay(dirty_);
}

void Triangulation::mark_forced(std::uint32_t e, std::uint8_t kind) {
    const std::uint8_t old = flag_[e];
    // a path edge overlapping an ∞-edge stays a path edge (the smaller non-zero code)
    if (old == 0 || kind < old)
        set_constraint(e, kind);
}

void Triangulation::force_piece(const Seg& s, const SteinerFn& on_steiner) {
    const std::uint32_t a = s.a, b = s.b;
    if (a == b)
        return;
    if (const std::uint32_t e = find_edge(a, b); e != kNone) {
        mark_forced(e, s.kind);
        return;
    }
    ++counters.forced_edges;
    const SegmentProbe p(*this, a, b);
    std::uint32_t split_at = kNone;
    std::uint32_t h = exit_edge(a, p, split_at);
    crossed_.clear();
    bool crossing = false;
    if (split_at == kNone) {
        SCANPATH_ASSERT(h != kNone, "no triangle at a vertex faces the constraint");
        crossing = collect_crossed(h, b, p, split_at);
    }
    if (split_at != kNone) {
        ++counters.vertex_splits;
        work_.push_back({split_at, b, s.kind});
        work_.push_back({a, split_at, s.kind});
        return;
    }
    if (crossing) {
        split_at_crossing(s, h, p, on_steiner);
        return;
    }
    flip_crossed_away(a, b, p);
    const std::uint32_t e = find_edge(a, b);
    SCANPATH_ASSERT(e != kNone, "forced constraint missing after flips");
    mark_forced(e, s.kind);
}

std::uint32_t Triangulation::exit_edge(std::uint32_t a, const SegmentProbe& p,
                                       std::uint32_t& split_at) const {
    const std::uint32_t start = vt_[a];
    std::uint32_t e = start;
    std::size_t g2 = 0;
    do {
        SCANPATH_ASSERT(++g2 < (1u << 26), "vertex star does not close");
        if (!is_ghost(e / 3)) {
            const std::uint32_t u = tri_[next_he(e)], w = tri_[prev_he(e)];
            const int ou = p.side(u), ow = p.side(w);
            if ((ou == 0 && p.ahead(u)) || p.near(u)) {
                split_at = u;
                return kNone;
            }
            if ((ow == 0 && p.ahead(w)) || p.near(w)) {
                split_at = w;
                return kNone;
            }
            if (ou < 0 && ow > 0)
                return next_he(e);
        }
        e = ccw_around(e);
    } while (e != start);
    return kNone;
}

bool Triangulation::collect_crossed(std::uint32_t& h, std::uint32_t b, const SegmentProbe& p,
                                    std::uint32_t& split_at) {
    for (;;) {
        if (flag_[h])
            return true;
        const std::uint32_t R = tri_[h], L = tri_[next_he(h)];
        crossed_.push_back({R, L});
        const std::uint32_t g = twin_[h];
        SCANPATH_ASSERT(!is_ghost(g / 3), "constraint leaves the convex hull");
        const std::uint32_t q = tri_[prev_he(g)];
        if (q == b)
            return false;
        const int oq = p.side(q);
        if (oq == 0 || p.near(q)) {
            split_at = q;
            return false;
        }
        h = oq < 0 ? prev_he(g) : next_he(g);
    }
}

void Triangulation::split_at_crossing(const Seg& s, std::uint32_t h, const SegmentProbe& p,
                                      const SteinerFn& on_steiner) {
    const std::uint32_t a = s.a, b = s.b;
    const std::uint32_t R = tri_[h], L = tri_[next_he(h)];
    const std::uint8_t kc = flag_[h];
    const double rx = x(R), ry = y(R), lx = x(L), ly = y(L);
    const double o1 = (lx - rx) * (p.ay - ry) - (ly - ry) * (p.ax - rx);
    const double o2 = (lx - rx) * (p.by - ry) - (ly - ry) * (p.bx - rx);
    double t = o1 / (o1 - o2);
    if (!(t >= 0))
        t = 0;
    if (t > 1)
        t = 1;
    double px = p.ax + t * (p.bx - p.ax), py = p.ay + t * (p.by - p.ay);
    // keep the point inside the crossed edge's bounding box
    px = std::clamp(px, std::min(rx, lx), std::max(rx, lx));
    py = std::clamp(py, std::min(ry, ly), std::max(ry, ly));
    std::uint32_t w = kNone;
    for (std::uint32_t q : {a, b, R, L}) {
        const double ddx = px - x(q), ddy = py - y(q);
        if (ddx * ddx + ddy * ddy <= p.snap * p.snap)
            w = q;
    }
    bool created = false;
    if (w == kNone) {
        set_constraint(h, 0); // re-forced below, as one edge or as two pieces
        const std::uint32_t sv = add_vertex(px, py);
        w = insert_point(sv, h);
        created = w == sv; // else it rounded onto an existing vertex: use that one
    }
    if (created) {
        ++counters.steiner;
        if (on_steiner)
            on_steiner(w, a, b, s.kind, R, L, kc);
    }
    if (w != a && w != b) {
        work_.push_back({w, b, s.kind});
        work_.push_back({a, w, s.kind});
    } else {
        work_.push_back({a, b, s.kind});
    }
    if (w != R && w != L) {
        work_.push_back({w, L, kc});
        work_.push_back({R, w, kc});
    } else {
        work_.push_back({R, L, kc});
    }
}

std::size_t Triangulation::pick_flip(std::uint32_t a, std::uint32_t b, const SegmentProbe& p,
                                     std::size_t rr, std::uint32_t& pick_e) const {
    for (int pass = 0; pass < 2; ++pass) {
        const std::size_t k = crossed_.size();
        for (std::size_t j = 0; j < k; ++j) {
            const std::size_t i = pass == 0 ? j : (rr + j) % k;
            const std::uint32_t e = find_edge(crossed_[i][0], crossed_[i][1]);
            SCANPATH_ASSERT(e != kNone, "crossed edge vanished");
            const std::uint32_t u = tri_[e], w = tri_[next_he(e)];
            const std::uint32_t c = tri_[prev_he(e)], d = tri_[prev_he(twin_[e])];
            if (orient(c, d, u) * orient(c, d, w) >= 0)
                continue; // unforceable now
            const bool still = c != a && c != b && d != a && d != b && p.side(c) * p.side(d) < 0;
            if (pass == 0 && still)
                continue;
            pick_e = e;
            return i;
        }
    }
    return kNone;
}

void Triangulation::flip_crossed_away(std::uint32_t a, std::uint32_t b, const SegmentProbe& p) {
    std::size_t rr = 0;
    std::size_t cap = 64 * crossed_.size() * crossed_.size() + 1024;
    while (!crossed_.empty()) {
        SCANPATH_ASSERT(cap-- > 0, "constraint forcing by flips does not terminate");
        std::uint32_t e = kNone;
        const std::size_t pick = pick_flip(a, b, p, rr, e);
        SCANPATH_ASSERT(pick != kNone,
                        "no convex crossed quadrilateral while forcing a constraint");
        const auto [c, d] = flip_queueing_sides(e, dirty_);
        ++counters.force_flips;
        const bool still = c != a && c != b && d != a && d != b && p.side(c) * p.side(d) < 0;
        if (still) {
            crossed_[pick] = {c, d};
            rr = pick + 1;
        } else {
            dirty_.push_back({c, d});
            crossed_.erase(crossed_.begin() + static_cast<std::ptrdiff_t>(pick));
        }
    }
}

void Triangulation::restore_delaunay(std::vector<std::array<std::uint32_t, 2>>& stack) {
    std::size_t guard = 0;
    while (!stack.empty()) {
        SCANPATH_ASSERT(++guard < (1ull << 40), "Delaunay restoration does not terminate");
        const auto [u, w] = stack.back();
        stack.pop_back();
        if (u == kInfinite || w == kInfinite)
            continue;
        const std::uint32_t e = find_edge(u, w);
        if (e == kNone || flag_[e] || locally_delaunay(e))
            continue;
        flip_queueing_sides(e, stack);
        ++counters.restore_flips;
    }
}

std::array<std::uint32_t, 2>
Triangulation::flip_queueing_sides(std::uint32_t e,
                                   std::vector<std::array<std::uint32_t, 2>>& stack) {
    const std::uint32_t u = tri_[e], w = tri_[next_he(e)];
    const std::uint32_t c = tri_[prev_he(e)], d = tri_[prev_he(twin_[e])];
    flip(e);
    stack.push_back({u, d});
    stack.push_back({d, w});
    stack.push_back({w, c});
    stack.push_back({c, u});
    return {c, d};
}

} // namespace scanpath::tri

namespace scanpath::tri {

std::string check_triangulation(const Triangulation& t, bool delaunay) {
    const std::size_t ne = t.halfedge_count();
    if (ne == 0)
        return {};
    std::size_t real_tris = 0, ghost_tris = 0, real_edges = 0;
    for (std::uint32_t e = 0; e < ne; ++e) {
        const std::uint32_t f = t.twin(e);
        if (f >= ne || t.twin(f) != e)
            return "twin not symmetric at half-edge " + std::to_string(e);
        if (t.origin(f) != t.dest(e) || t.dest(f) != t.origin(e))
            return "twin endpoints differ at half-edge " + std::to_string(e);
        if (t.constraint(e) != t.constraint(f))
            return "constraint flag not symmetric at half-edge " + std::to_string(e);
        if (t.origin(e) != kInfinite && t.dest(e) != kInfinite && t.origin(e) < t.dest(e))
            ++real_edges;
    }
    for (std::uint32_t tr = 0; tr < ne / 3; ++tr) {
        const std::uint32_t a = t.origin(3 * tr), b = t.origin(3 * tr + 1),
                            c = t.origin(3 * tr + 2);
        if (t.is_ghost(tr)) {
            if (c != kInfinite || a == kInfinite || b == kInfinite)
                return "ghost triangle " + std::to_string(tr) + " has a bad layout";
            if (t.constraint(3 * tr + 1) || t.constraint(3 * tr + 2))
                return "constrained edge to infinity";
            ++ghost_tris;
            continue;
        }
        ++real_tris;
        if (t.orient(a, b, c) <= 0)
            return "triangle " + std::to_string(tr) + " (" + std::to_string(a) + " " +
                   std::to_string(b) + " " + std::to_string(c) + ") is not counter-clockwise";
    }
    std::size_t nv = 0;
    for (std::uint32_t v = 0; v < t.vertex_count(); ++v) {
        const std::uint32_t e = t.edge_of(v);
        if (e == kNone)
            continue;
        if (t.rep(v) != v)
            return "duplicate vertex " + std::to_string(v) + " is linked";
        if (t.origin(e) != v)
            return "vertex " + std::to_string(v) + " links an edge it does not start";
        ++nv;
    }
    // Euler: V - E + F = 1 for a triangulated convex polygon.
    const long long euler = static_cast<long long>(nv) - static_cast<long long>(real_edges) +
                            static_cast<long long>(real_tris);
    if (euler != 1)
        return "Euler characteristic " + std::to_string(euler) + " (V=" + std::to_string(nv) +
               " E=" + std::to_string(real_edges) + " F=" + std::to_string(real_tris) + ")";
    // Hull: ghost i holds hull edge x→y in slot 0 as y→x; the next ghost is across slot 2.
    std::uint32_t g0 = kNone;
    for (std::uint32_t tr = 0; tr < ne / 3 && g0 == kNone; ++tr)
        if (t.is_ghost(tr))
            g0 = tr;
    std::size_t hull = 0;
    for (std::uint32_t g = g0;;) {
        const std::uint32_t nx = t.twin(3 * g + 2) / 3;
        const std::uint32_t x0 = t.origin(3 * g + 1), x1 = t.origin(3 * g), x2 = t.origin(3 * nx);
        if (t.origin(3 * nx + 1) != x1)
            return "hull ghosts are not chained";
        if (t.orient(x0, x1, x2) < 0)
            return "hull not convex at vertex " + std::to_string(x1);
        ++hull;
        if (hull > ghost_tris)
            return "hull does not close";
        g = nx;
        if (g == g0)
            break;
    }
    if (hull != ghost_tris)
        return "hull has several loops";
    if (delaunay) {
        for (std::uint32_t e = 0; e < ne; ++e)
            if (!t.constraint(e) && !t.locally_delaunay(e))
                return "edge " + std::to_string(t.origin(e)) + "-" + std::to_string(t.dest(e)) +
                       " is not locally Delaunay";
    }
    return {};
}

} // namespace scanpath::tri
