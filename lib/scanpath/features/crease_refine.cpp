#include "scanpath/features/crease_refine.hpp"

#include "scanpath/core/parallel.hpp"
#include "scanpath/features/feature_graph.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <tuple>
#include <type_traits>
#include <unordered_map>

namespace scanpath::features {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Moments {
    double sxx = 0, sxy = 0, sx = 0, syy = 0, sy = 0, n = 0, sxz = 0, syz = 0, sz = 0, szz = 0;
    void add(const std::array<double, 3>& p) {
        sxx += p[0] * p[0];
        sxy += p[0] * p[1];
        sx += p[0];
        syy += p[1] * p[1];
        sy += p[1];
        n += 1;
        sxz += p[0] * p[2];
        syz += p[1] * p[2];
        sz += p[2];
        szz += p[2] * p[2];
    }
    Moments& operator+=(const Moments& o) {
        sxx += o.sxx;
        sxy += o.sxy;
        sx += o.sx;
        syy += o.syy;
        sy += o.sy;
        n += o.n;
        sxz += o.sxz;
        syz += o.syz;
        sz += o.sz;
        szz += o.szz;
        return *this;
    }
    Moments minus(const Moments& o) const {
        return {sxx - o.sxx, sxy - o.sxy, sx - o.sx,   syy - o.syy, sy - o.sy,
                n - o.n,     sxz - o.sxz, syz - o.syz, sz - o.sz,   szz - o.szz};
    }
};

// Least-squares plane of the moments; ok only with enough points spread over 2D.
PlaneFit fit_plane(const Moments& m, int min_side, double min_spread2, double& sse) {
    PlaneFit f;
    if (m.n < min_side)
        return f;
    const double mx = m.sx / m.n, my = m.sy / m.n, mz = m.sz / m.n;
    const double cxx = m.sxx / m.n - mx * mx, cyy = m.syy / m.n - my * my;
    const double cxy = m.sxy / m.n - mx * my;
    // smaller eigenvalue of the covariance >= min_spread2, without a square root:
    // lambda_min >= s  <=>  trace >= 2 s  and  det >= s (trace - s)
    const double tr = cxx + cyy, det = cxx * cyy - cxy * cxy;
    if (!(tr >= 2 * min_spread2) || !(det >= min_spread2 * (tr - min_spread2)) || !(det > 0))
        return f;
    const double cxz = m.sxz / m.n - mx * mz, cyz = m.syz / m.n - my * mz;
    const double czz = m.szz / m.n - mz * mz;
    f.a = (cxz * cyy - cyz * cxy) / det;
    f.b = (cyz * cxx - cxz * cxy) / det;
    f.c = mz - f.a * mx - f.b * my;
    f.ok = true;
    sse = std::max(0.0, m.n * (czz - f.a * cxz - f.b * cyz));
    return f;
}

struct Scan {
    std::vector<std::pair<double, std::uint32_t>> band; // (s, index) of the points near the line
    std::vector<std::pair<double, std::uint32_t>> tmp;  // bucket sort work space
    std::vector<Moments> bins;                          // scan_bins' work space
    std::vector<Moments> one;                           // scan_bins: each point's own moments
    Moments total;                                      // of all points (any direction)
};

// Sorts w.band (values in [lo, hi]) by a bucket pass and small sorts within the buckets: the
// same order as one std::sort (the buckets are monotone in s), in about linear time.
void sort_band(Scan& w, double lo, double hi) {
    constexpr int kBuckets = 64;
    const std::size_t n = w.band.size();
    const double width = (hi - lo) / kBuckets;
    if (n < 32 || !(width > 0) || !std::isfinite(width)) {
        std::sort(w.band.begin(), w.band.end());
        return;
    }
    std::uint32_t count[kBuckets + 1] = {};
    auto bucket = [&](double v) {
        const double b = std::floor((v - lo) / width);
        return b <= 0 ? 0 : b >= kBuckets - 1 ? kBuckets - 1 : static_cast<int>(b);
    };
    for (const auto& e : w.band)
        ++count[bucket(e.first) + 1];
    for (int b = 0; b < kBuckets; ++b)
        count[b + 1] += count[b];
    w.tmp.resize(n);
    std::uint32_t at[kBuckets];
    std::copy(count, count + kBuckets, at);
    for (const auto& e : w.band)
        w.tmp[at[bucket(e.first)]++] = e;
    for (int b = 0; b < kBuckets; ++b)
        if (count[b + 1] - count[b] > 1)
            std::sort(w.tmp.begin() + count[b], w.tmp.begin() + count[b + 1]);
    w.band.swap(w.tmp);
}

// The split with side 0's moments A (of m points, `total` all of them) along the normal
// (nx, ny) at `off`: becomes best when both planes fit and their squared residual is smaller.
void try_split(const Moments& A, const Moments& total, std::size_t m, double nx, double ny,
               double off, const CreaseRefineOptions& opt, const double (&spread2)[2],
               TwoPlaneFit& best) {
    double e0 = 0, e1 = 0;
    const PlaneFit f0 = fit_plane(A, opt.min_side, spread2[0], e0);
    if (!f0.ok || (best.ok && e0 >= best.sse))
        return;
    const PlaneFit f1 = fit_plane(total.minus(A), opt.min_side, spread2[1], e1);
    if (!f1.ok || (best.ok && e0 + e1 >= best.sse))
        return;
    best.ok = true;
    best.side[0] = f0;
    best.side[1] = f1;
    best.nx = nx;
    best.ny = ny;
    best.offset = off;
    best.sse = e0 + e1;
    best.side_sse[0] = e0;
    best.side_sse[1] = e1;
    best.count[0] = static_cast<std::size_t>(A.n);
    best.count[1] = m - best.count[0];
}

// Best split for one direction of the normal (angle phi) at offsets in [lo, hi]; updates best
// when better. Points below lo (above hi) along the normal are on side 0 (1) for every split
// tried, so only the band [lo, hi] is sorted. spread2[k]: the squared spread side k needs.
void scan_direction(const std::vector<std::array<double, 3>>& pts, double phi,
                    const CreaseRefineOptions& opt, double lo, double hi, double min_step,
                    const double (&spread2)[2], Scan& w, TwoPlaneFit& best) {
    const std::size_t m = pts.size();
    const double nx = std::cos(phi), ny = std::sin(phi);
    Moments A; // side 0: s < split
    double max_low = -1e300, min_high = 1e300;
    w.band.clear();
    for (std::uint32_t i = 0; i < m; ++i) {
        const double si = pts[i][0] * nx + pts[i][1] * ny;
        if (si < lo) {
            A.add(pts[i]);
            max_low = std::max(max_low, si);
        } else if (si > hi) {
            min_high = std::min(min_high, si);
        } else {
            w.band.emplace_back(si, i);
        }
    }
    sort_band(w, lo, hi);
    const double ms = std::max(1, opt.min_side);
    // split positions at least min_step apart (a finer offset changes little)
    double last_off = -1e300;
    const std::size_t nb = w.band.size();
    for (std::size_t k = 0; k <= nb; ++k) {
        if (k > 0)
            A.add(pts[w.band[k - 1].second]);
        const double s0 = k > 0 ? w.band[k - 1].first : max_low;
        const double s1 = k < nb ? w.band[k].first : min_high;
        if (!(s1 > s0) || A.n < ms || static_cast<double>(m) - A.n < ms)
            continue;
        const double off = 0.5 * (s0 + s1);
        if (!(off >= lo && off <= hi) || off - last_off < min_step)
            continue;
        last_off = off;
        try_split(A, w.total, m, nx, ny, off, opt, spread2, best);
    }
}

// The coarse form of scan_direction: the band [lo, hi] cut into `bins` equal bins, the points
// summed per bin (no sort), and the splits tried at the bin edges only; where empty bins lie
// between two points, once, at the middle of the gap. Linear in the points; the split found
// is within one bin width of the best one scan_direction finds at that direction.
// w.one: the moments of each point alone.
void scan_bins(const std::vector<std::array<double, 3>>& pts, double phi,
               const CreaseRefineOptions& opt, double lo, double hi, int bins,
               const double (&spread2)[2], Scan& w, TwoPlaneFit& best) {
    const std::size_t m = pts.size();
    const double nx = std::cos(phi), ny = std::sin(phi);
    const double width = (hi - lo) / bins;
    w.bins.assign(static_cast<std::size_t>(bins) + 2, Moments{});
    for (std::size_t i = 0; i < m; ++i) {
        const auto& p = pts[i];
        const double si = p[0] * nx + p[1] * ny;
        int b;
        if (si < lo)
            b = 0;
        else if (si >= hi)
            b = bins + 1;
        else
            b = 1 + std::min(bins - 1, static_cast<int>((si - lo) / width));
        w.bins[static_cast<std::size_t>(b)] += w.one[i];
    }
    const double ms = std::max(1, opt.min_side);
    Moments A = w.bins[0];
    int last_full = 0; // the last non-empty bin so far (bin 0: below lo)
    // edge e (0..bins) lies between bin e and bin e + 1, at lo + e width
    for (int e = 0; e <= bins; ++e) {
        if (e > 0 && w.bins[static_cast<std::size_t>(e)].n > 0) {
            A += w.bins[static_cast<std::size_t>(e)];
            last_full = e;
        }
        if (e < bins && w.bins[static_cast<std::size_t>(e) + 1].n == 0)
            continue; // the same split as at the next edge
        if (A.n < ms || static_cast<double>(m) - A.n < ms)
            continue;
        const double off = lo + width * 0.5 * (std::max(last_full, 0) + e);
        try_split(A, w.total, m, nx, ny, off, opt, spread2, best);
    }
}

double dist_xy(const std::array<double, 2>& a, const std::array<double, 2>& b) {
    return std::hypot(a[0] - b[0], a[1] - b[1]);
}

// Cosine of the angle between the normals of two planes z = a x + b y + c.
double normals_cos(const PlaneFit& A, const PlaneFit& B) {
    return (A.a * B.a + A.b * B.b + 1) /
           std::sqrt((A.a * A.a + A.b * A.b + 1) * (B.a * B.a + B.b * B.b + 1));
}

bool is_surface(const EditableTriangulation& tri, std::uint32_t u) {
    return !tri.point(u).inf && tri.vertex_triangle(u) != kNone;
}

// Work space of one neighbourhood query (one per thread).
struct Neighbourhood {
    std::vector<std::uint32_t> stamp, queue;
    std::uint32_t gen = 0;
    std::vector<std::array<double, 3>> pts, sub, kept; // relative to the centre; sub, kept:
                                                       // subsets
    std::vector<double> dist2;         // squared x–y distance of each of pts from the centre
    std::vector<std::uint64_t> chords; // long path edges sampled (a << 32 | b)
};

// Whether a point at (dx, dy) from the centre, d2 = dx² + dy², lies within r: decided on
// squares where that is safe (hypot is slow), by hypot near the circle, so the answer is
// exactly hypot(dx, dy) <= r.
bool within(double d2, double dx, double dy, double r) {
    const double r2 = r * r;
    return d2 <= r2 * (1 - 1e-12) || (d2 <= r2 * (1 + 1e-12) && std::hypot(dx, dy) <= r);
}

// The surface neighbours of every surface vertex (CSR), in the order its star walk meets
// them first: a gather over this table visits the same vertices in the same order as one over
// the triangulation, without walking stars (each vertex lies in some thirty neighbourhoods on
// a dense scan). Valid while the triangulation does not change.
struct Adjacency {
    std::vector<std::uint32_t> start, nb;
    // per vertex: the path edges longer than the chord threshold among the edges of its
    // triangles (its own and the opposite ones), as (a, b), a < b
    std::vector<std::uint32_t> cstart;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> chords;
    template <class F> void for_each(std::uint32_t u, F&& f) const {
        for (std::uint32_t k = start[u]; k < start[u + 1]; ++k)
            f(nb[k]);
    }
};

// The path edges of triangle t longer than chord_min (x–y) between surface vertices, to f(a, b)
// with a < b.
template <class F>
void long_path_edges(const EditableTriangulation& tri, std::uint32_t t, double chord_min, F&& f) {
    const auto& v = tri.tri(t);
    for (int j = 0; j < 3; ++j) {
        if (tri.edge_kind(t, j) != EdgeKind::Path)
            continue;
        const std::uint32_t a = v[(j + 1) % 3], b = v[(j + 2) % 3];
        const auto &xa = tri.xy(a), &xb = tri.xy(b);
        const double dx = xb[0] - xa[0], dy = xb[1] - xa[1];
        if (!(dx * dx + dy * dy > chord_min * chord_min) || !is_surface(tri, a) ||
            !is_surface(tri, b))
            continue;
        f(std::min(a, b), std::max(a, b));
    }
}

Adjacency surface_adjacency(const EditableTriangulation& tri, unsigned nthreads, double chord_min) {
    const std::uint32_t nv = static_cast<std::uint32_t>(tri.vertex_count());
    Adjacency A;
    // the neighbours of u (first meetings, surface vertices only) into out; returns the count
    auto list = [&](std::uint32_t u, std::uint32_t* out, std::size_t cap) {
        std::size_t n = 0;
        if (!is_surface(tri, u))
            return n;
        tri.for_each_star(u, [&](std::uint32_t t) {
            for (std::uint32_t w : tri.tri(t)) {
                if (w == u || !is_surface(tri, w))
                    continue;
                bool seen = false;
                for (std::size_t k = 0; k < n && !seen; ++k)
                    seen = out[k] == w;
                if (!seen && n < cap)
                    out[n++] = w;
            }
        });
        return n;
    };
    // over contiguous vertex ranges, one per thread
    auto parallel = [&](auto&& body) {
        const unsigned n = nv < 65536 ? 1u : nthreads;
        const std::uint32_t chunk = (nv + n - 1) / n;
        run_threads(n, [&](unsigned id) {
            const std::uint32_t lo = std::min(nv, id * chunk), hi = std::min(nv, lo + chunk);
            body(lo, hi);
        });
    };
    // A table of per-vertex lists (CSR): the counts first, then the lists into their places.
    // fill(u, out, cap) writes u's list (at most cap entries) and returns its length. A star
    // has at most as many vertices and edges as twice its triangles; 4096 is far beyond any
    // real one.
    constexpr std::size_t kCap = 4096;
    auto csr = [&](auto&& fill, std::vector<std::uint32_t>& start, auto& data) {
        using T = typename std::decay_t<decltype(data)>::value_type;
        start.assign(nv + 1, 0);
        parallel([&](std::uint32_t lo, std::uint32_t hi) {
            std::vector<T> buf(kCap);
            for (std::uint32_t u = lo; u < hi; ++u)
                start[u + 1] = static_cast<std::uint32_t>(fill(u, buf.data(), kCap));
        });
        for (std::uint32_t u = 0; u < nv; ++u)
            start[u + 1] += start[u];
        data.resize(start[nv]);
        parallel([&](std::uint32_t lo, std::uint32_t hi) {
            for (std::uint32_t u = lo; u < hi; ++u)
                fill(u, data.data() + start[u], start[u + 1] - start[u]);
        });
    };
    csr(list, A.start, A.nb);
    // the long path edges around each vertex (none without a threshold)
    auto chords = [&](std::uint32_t u, std::pair<std::uint32_t, std::uint32_t>* out,
                      std::size_t cap) {
        std::size_t n = 0;
        if (!is_surface(tri, u))
            return n;
        tri.for_each_star(u, [&](std::uint32_t t) {
            long_path_edges(tri, t, chord_min, [&](std::uint32_t a, std::uint32_t b) {
                bool seen = false;
                for (std::size_t k = 0; k < n && !seen; ++k)
                    seen = out[k].first == a && out[k].second == b;
                if (!seen && n < cap)
                    out[n++] = {a, b};
            });
        });
        return n;
    };
    if (chord_min > 0)
        csr(chords, A.cstart, A.chords);
    else
        A.cstart.assign(nv + 1, 0);
    return A;
}

// The surface vertices within R (x–y) of centre c reached over triangulation edges from the
// qualifying `seeds`, breadth first, as points relative to (c, z0) with their squared
// distances. adj: the triangulation's surface adjacency, or null to walk its stars (while it
// changes). chord > 0: a path edge longer than chord_min (>= 2 chord) from a vertex found (TDS∞
// reduced it to a chord within ε of the measured profile) also gives points every `chord` along it,
// those within R: where a reduction left a flat top as a few long chords, the plane beside a
// crease has points to be fitted to.
template <class Seeds>
void gather(const EditableTriangulation& tri, const Adjacency* adj, const Seeds& seeds,
            const std::array<double, 2>& c, double z0, double R, double chord, double chord_min,
            Neighbourhood& N) {
    if (N.stamp.size() < tri.vertex_count())
        N.stamp.resize(tri.vertex_count(), 0);
    const std::uint32_t gen = ++N.gen;
    N.queue.clear();
    N.pts.clear();
    N.dist2.clear();
    auto visit = [&](std::uint32_t w) {
        if (N.stamp[w] == gen)
            return;
        N.stamp[w] = gen;
        if (!adj && !is_surface(tri, w))
            return;
        const auto& xw = tri.xy(w);
        const double dx = xw[0] - c[0], dy = xw[1] - c[1], d2 = dx * dx + dy * dy;
        if (within(d2, dx, dy, R)) {
            N.queue.push_back(w);
            N.pts.push_back({dx, dy, tri.point(w).z - z0});
            N.dist2.push_back(d2);
        }
    };
    for (std::uint32_t s : seeds)
        if (!adj || is_surface(tri, s))
            visit(s);
    // points along the long path edge a–b (each edge once per neighbourhood)
    N.chords.clear();
    auto along = [&](std::uint32_t a, std::uint32_t b) {
        const std::uint64_t key = (static_cast<std::uint64_t>(a) << 32) | b;
        for (std::uint64_t k : N.chords)
            if (k == key)
                return;
        N.chords.push_back(key);
        const auto &xa = tri.xy(a), &xb = tri.xy(b);
        const double ex = xb[0] - xa[0], ey = xb[1] - xa[1], len = std::hypot(ex, ey);
        const double za = tri.point(a).z, zb = tri.point(b).z;
        const int n = static_cast<int>(std::ceil(len / chord)) - 1;
        for (int i = 1; i <= n; ++i) {
            const double t = static_cast<double>(i) / (n + 1);
            const double dx = xa[0] + t * ex - c[0], dy = xa[1] + t * ey - c[1];
            const double d2 = dx * dx + dy * dy;
            if (within(d2, dx, dy, R)) {
                N.pts.push_back({dx, dy, za + t * (zb - za) - z0});
                N.dist2.push_back(d2);
            }
        }
    };
    for (std::size_t k = 0; k < N.queue.size(); ++k) {
        const std::uint32_t u = N.queue[k];
        if (adj) {
            adj->for_each(u, visit);
            if (chord > 0)
                for (std::uint32_t q = adj->cstart[u]; q < adj->cstart[u + 1]; ++q)
                    along(adj->chords[q].first, adj->chords[q].second);
        } else {
            tri.for_each_star(u, [&](std::uint32_t t) {
                for (std::uint32_t w : tri.tri(t))
                    visit(w);
                if (chord > 0)
                    long_path_edges(tri, t, chord_min, along);
            });
        }
    }
}

// Squared residual of the least-squares quadric z = c0 + c1 x + c2 y + c3 x² + c4 xy + c5 y²
// (a smooth surface); +inf when the points do not determine it. *slope2: its squared gradient
// at the centre; *hess: c3, c4, c5 (the Hessian is [[2 c3, c4], [c4, 2 c5]]).
double quadric_sse(const std::vector<std::array<double, 3>>& pts, double* slope2 = nullptr,
                   std::array<double, 3>* hess = nullptr) {
    double M[6][7] = {};
    for (const auto& p : pts) {
        const double b[6] = {1, p[0], p[1], p[0] * p[0], p[0] * p[1], p[1] * p[1]};
        for (int i = 0; i < 6; ++i) {
            for (int j = 0; j < 6; ++j)
                M[i][j] += b[i] * b[j];
            M[i][6] += b[i] * p[2];
        }
    }
    double scale = 0;
    for (int i = 0; i < 6; ++i)
        scale = std::max(scale, std::fabs(M[i][i]));
    for (int col = 0; col < 6; ++col) {
        int piv = col;
        for (int r = col + 1; r < 6; ++r)
            if (std::fabs(M[r][col]) > std::fabs(M[piv][col]))
                piv = r;
        if (!(std::fabs(M[piv][col]) > 1e-12 * scale))
            return std::numeric_limits<double>::infinity();
        if (piv != col)
            for (int j = 0; j < 7; ++j)
                std::swap(M[piv][j], M[col][j]);
        for (int r = 0; r < 6; ++r) {
            if (r == col)
                continue;
            const double f = M[r][col] / M[col][col];
            for (int j = col; j < 7; ++j)
                M[r][j] -= f * M[col][j];
        }
    }
    double c[6];
    for (int i = 0; i < 6; ++i)
        c[i] = M[i][6] / M[i][i];
    if (slope2)
        *slope2 = c[1] * c[1] + c[2] * c[2];
    if (hess)
        *hess = {c[3], c[4], c[5]};
    double sse = 0;
    for (const auto& p : pts) {
        const double z = c[0] + c[1] * p[0] + c[2] * p[1] + c[3] * p[0] * p[0] +
                         c[4] * p[0] * p[1] + c[5] * p[1] * p[1];
        sse += (p[2] - z) * (p[2] - z);
    }
    return sse;
}

// A nearer crease inside one side of a two-plane fit, roughly parallel to the first. Where
// two creases run close together (the piston's crown edge 1 mm inside the chamfer edge, and
// beyond that a steep wall), the best split of a neighbourhood around a point of the one can
// be the other: the wall's points misfit any plane through the chamfer so badly that the
// split that isolates them wins, and the crown edge point is moved onto the chamfer edge. So
// each side whose plane misfits its points (squared residual above 4x the noise: z noise plus
// x-y noise times its slope) is split once more, along lines within 30 degrees of the first
// split line and at least R / 8 inside it. When that split bends by at least the minimum, leaves
// at most half of the side's squared residual and lies nearer the centre than the first one,
// the points beyond the first split line are dropped: kept, the rest, holds the nearer crease
// and the surfaces on both sides of it. Returns whether it did; line: the nearer split's unit
// normal (x-y).
bool peel_nearer_crease(const std::vector<std::array<double, 3>>& pts, const TwoPlaneFit& fit,
                        const CreaseRefineOptions& opt, double R, double cos_bend,
                        std::vector<std::array<double, 3>>& kept, std::array<double, 2>& line) {
    const double spread = opt.min_spread > 0 ? opt.min_spread : R / 8;
    const double step = std::clamp(opt.angle_step_deg, 0.5, 90.0) * kPi / 180;
    const int reach = static_cast<int>(std::floor(30 * kPi / 180 / step + 1e-9));
    const double gap = R / 8;
    const double phi1 = std::atan2(fit.ny, fit.nx);
    const double p0x = fit.offset * fit.nx, p0y = fit.offset * fit.ny;
    std::vector<std::array<double, 3>>& side = kept; // work space until the end
    for (int s = 0; s < 2; ++s) {
        const PlaneFit& P = fit.side[s];
        const double n2 =
            opt.noise * opt.noise + (P.a * P.a + P.b * P.b) * opt.noise_xy * opt.noise_xy;
        if (!(fit.side_sse[s] > 4 * static_cast<double>(fit.count[s]) * n2) ||
            fit.count[s] < 2 * static_cast<std::size_t>(std::max(1, opt.min_side)))
            continue;
        side.clear();
        Scan w;
        for (const auto& p : pts)
            if ((p[0] * fit.nx + p[1] * fit.ny > fit.offset) == (s == 1)) {
                side.push_back(p);
                w.total.add(p);
            }
        // Between the first split line and the new one lies a full surface (spread as any
        // side's); beyond the new one, towards the centre, possibly a thin band. Side 0 lies
        // below the first line along its normal, so there the far part is the new split's
        // side 0; for side 1 it is its side 1. (p0: the centre's foot on the first line.)
        const double thin2 = (spread / 8) * (spread / 8);
        const double spread2[2] = {s == 0 ? thin2 : spread * spread,
                                   s == 0 ? spread * spread : thin2};
        TwoPlaneFit best;
        auto search = [&](double phi) {
            const double t0 = p0x * std::cos(phi) + p0y * std::sin(phi);
            if (s == 0)
                scan_direction(side, phi, opt, -R, t0 - gap, R / 32, spread2, w, best);
            else
                scan_direction(side, phi, opt, t0 + gap, R, R / 32, spread2, w, best);
        };
        for (int i = -reach; i <= reach; ++i)
            search(phi1 + i * step);
        if (!best.ok)
            continue;
        const double phi0 = std::atan2(best.ny, best.nx);
        for (int j = -3; j <= 3; ++j)
            if (j != 0)
                search(phi0 + j * step / 4);
        if (!(normals_cos(best.side[0], best.side[1]) <= cos_bend) ||
            !(best.sse <= 0.5 * fit.side_sse[s]) ||
            !(std::fabs(best.offset) < std::fabs(fit.offset)))
            continue;
        kept.clear();
        for (const auto& p : pts)
            if ((p[0] * fit.nx + p[1] * fit.ny > fit.offset) == (s == 1))
                kept.push_back(p);
        line = {best.nx, best.ny};
        return true;
    }
    return false;
}

// A crease of the given kind in points relative to a centre, or !ok.
struct Crease {
    bool ok = false;
    double ga = 0, gb = 0, gc = 0; // crease line: ga x + gb y + gc = 0 (zA − zB)
    std::array<double, 2> dir{0, 0};
    PlaneFit A;
    bool nearer = false; // found by peel_nearer_crease
    bool smooth = false; // a quadric explains the points to within the noise
};

// Whether a smooth quadric explains the points to within the noise (no crease to find). The
// noise in z that a point shows is the z noise plus the x–y noise times the slope (on a steep
// wall x–y noise dominates). quad: the quadric's squared residual.
bool smooth_within_noise(const std::vector<std::array<double, 3>>& pts,
                         const CreaseRefineOptions& opt, double& quad,
                         std::array<double, 3>* hess = nullptr) {
    double slope2 = 0;
    quad = quadric_sse(pts, &slope2, hess);
    const double dof = static_cast<double>(pts.size()) - 6;
    const double noise2 = opt.noise * opt.noise + slope2 * opt.noise_xy * opt.noise_xy;
    return noise2 > 0 && dof > 0 && quad <= 1.5 * dof * noise2;
}
Crease find_crease_in(const std::vector<std::array<double, 3>>& pts, FeatureKind kind,
                      const CreaseRefineOptions& opt, double max_offset, double cos_bend, double R,
                      TwoPlaneFit* fit_out) {
    Crease cr;
    // a smooth quadric that explains the points to within the noise leaves no crease to find
    // (cheap: one 6 x 6 solve; most feature points on noisy data stop here)
    double quad = 0;
    if (smooth_within_noise(pts, opt, quad)) {
        cr.smooth = true;
        return cr;
    }
    const TwoPlaneFit fit = fit_two_planes(pts, opt);
    if (fit_out)
        *fit_out = fit;
    if (!fit.ok)
        return cr;
    const PlaneFit &A = fit.side[0], &B = fit.side[1];
    if (!(normals_cos(A, B) <= cos_bend))
        return cr;
    const double ga = A.a - B.a, gb = A.b - B.b, gc = A.c - B.c; // f = zA − zB
    const double gl = std::hypot(ga, gb);
    if (!(gl > 0) || std::fabs(gc) / gl > max_offset)
        return cr;
    // sense: a ridge is the lower envelope of its planes (zA < zB on side 0), a valley the
    // upper one; probe one point on each side along the split normal
    const double probe = std::max(max_offset, R / 2);
    const double f0 = ga * (fit.offset - probe) * fit.nx + gb * (fit.offset - probe) * fit.ny + gc;
    const double f1 = ga * (fit.offset + probe) * fit.nx + gb * (fit.offset + probe) * fit.ny + gc;
    const bool ridge = f0 < 0 && f1 > 0, valley = f0 > 0 && f1 < 0;
    if (!(kind == FeatureKind::Upper ? ridge : valley))
        return cr;
    // a crease, not a smooth bend: two planes explain the points clearly better than a quadric
    if (opt.min_gain > 0 && !(fit.sse <= opt.min_gain * quad))
        return cr;
    cr.ok = true;
    cr.ga = ga;
    cr.gb = gb;
    cr.gc = gc;
    cr.dir = {-gb / gl, ga / gl};
    cr.A = A;
    return cr;
}

// find_crease_in, and where a nearer crease shows inside one side of its fit
// (peel_nearer_crease), the crease fitted without the points beyond the first split instead,
// when that one lies nearer the centre and runs within 30 degrees of the nearer split line.
// kept: work space.
Crease find_crease(const std::vector<std::array<double, 3>>& pts, FeatureKind kind,
                   const CreaseRefineOptions& opt, double max_offset, double cos_bend, double R,
                   std::vector<std::array<double, 3>>& kept) {
    TwoPlaneFit fit;
    const Crease first = find_crease_in(pts, kind, opt, max_offset, cos_bend, R, &fit);
    std::array<double, 2> line{0, 0};
    if (!fit.ok || !peel_nearer_crease(pts, fit, opt, R, cos_bend, kept, line))
        return first;
    const Crease near = find_crease_in(kept, kind, opt, max_offset, cos_bend, R, nullptr);
    if (!near.ok)
        return first;
    auto dist = [](const Crease& c) { return std::fabs(c.gc) / std::hypot(c.ga, c.gb); };
    // the crease direction is perpendicular to the split normal
    const double along = std::fabs(near.dir[0] * line[1] - near.dir[1] * line[0]);
    if ((first.ok && !(dist(near) < dist(first))) || along < std::cos(30 * kPi / 180))
        return first;
    Crease c = near;
    c.nearer = true;
    return c;
}

// find_crease at the radius opt.radius, then (if that finds none) at opt.radius_max: the
// smallest neighbourhood that shows the crease (close creases stay apart; noisy data gets
// the points it needs). `dist` holds each point's x–y distance from the centre.
Crease find_crease_scales(const std::vector<std::array<double, 3>>& pts,
                          const std::vector<double>& dist2, FeatureKind kind,
                          const CreaseRefineOptions& opt, double cos_bend,
                          std::vector<std::array<double, 3>>& sub,
                          std::vector<std::array<double, 3>>& kept) {
    auto scaled = [&](double r) {
        CreaseRefineOptions o = opt;
        o.radius = r;
        if (opt.max_offset > 0)
            o.max_offset = opt.max_offset * r / opt.radius;
        if (opt.min_spread > 0)
            o.min_spread = opt.min_spread * r / opt.radius;
        return o;
    };
    auto attempt = [&](double r) {
        const CreaseRefineOptions o = scaled(r);
        sub.clear();
        for (std::size_t i = 0; i < pts.size(); ++i)
            if (within(dist2[i], pts[i][0], pts[i][1], r))
                sub.push_back(pts[i]);
        return find_crease(sub, kind, o, o.max_offset > 0 ? o.max_offset : r / 2, cos_bend, r,
                           kept);
    };
    const double r1 = opt.radius, r2 = opt.radius_max;
    // Refit in a strip along a found crease (half-width r1 / 2, half-length r2): as many
    // points along the crease, none of a parallel crease farther than r1 / 2 — a disc across
    // two close creases gives a compromise.
    auto strip = [&](const Crease& c) {
        const CreaseRefineOptions o = scaled(r1);
        sub.clear();
        for (const auto& p : pts) {
            const double along = p[0] * c.dir[0] + p[1] * c.dir[1];
            const double across = -p[0] * c.dir[1] + p[1] * c.dir[0];
            if (std::fabs(across) <= r1 / 2 && std::fabs(along) <= r2)
                sub.push_back(p);
        }
        const Crease cs =
            find_crease(sub, kind, o, o.max_offset > 0 ? o.max_offset : r1 / 2, cos_bend, r1, kept);
        return cs.ok ? cs : c;
    };
    if (!(r2 > r1))
        return attempt(r1);
    // Smooth to within the noise at r2 (pts holds the points within r2): smooth at r1 as
    // well; one test instead of two for most feature points of noisy data.
    double quad = 0;
    std::array<double, 3> h{0, 0, 0};
    if (smooth_within_noise(pts, opt, quad, &h)) {
        Crease c;
        c.smooth = true;
        return c;
    }
    // A ridge (the lower envelope of two planes) bends the quadric down across it, a valley
    // up: a neighbourhood whose quadric is convex (concave) everywhere holds no ridge (valley)
    // to fit. Saddles pass. (On the 1M bench scan a third of the points left here are of the
    // wrong kind for their neighbourhood; one of 2890 would have been fitted.)
    const bool convex = h[0] >= 0 && h[2] >= 0 && 4 * h[0] * h[2] >= h[1] * h[1];
    const bool concave = h[0] <= 0 && h[2] <= 0 && 4 * h[0] * h[2] >= h[1] * h[1];
    if (kind == FeatureKind::Upper ? convex : concave)
        return {};
    Crease c1 = attempt(r1);
    if (c1.ok)
        return c1;
    Crease c2 = attempt(r2);
    if (!c2.ok)
        return c2;
    return strip(c2);
}

// The feature points per kind in a grid of cell h (lookups only: no iteration order matters).
class FeatureGrid {
public:
    FeatureGrid(const EditableTriangulation& tri, double h) : tri_(tri), h_(h) {
        for (std::uint32_t v = 0; v < tri.vertex_count(); ++v)
            if (tri.point(v).feature != FeatureKind::None && is_surface(tri, v))
                add(tri.point(v).feature, v);
    }

    void add(FeatureKind k, std::uint32_t v) { grid_[cell(k, tri_.xy(v))].push_back(v); }

    // A feature point of kind k other than `self` within r of q (r ≤ h).
    bool near(FeatureKind k, const std::array<double, 2>& q, double r, std::uint32_t self) const {
        const auto c = cell(k, q);
        for (long long dx = -1; dx <= 1; ++dx)
            for (long long dy = -1; dy <= 1; ++dy) {
                auto it = grid_.find({std::get<0>(c), std::get<1>(c) + dx, std::get<2>(c) + dy});
                if (it == grid_.end())
                    continue;
                for (std::uint32_t w : it->second)
                    if (w != self && tri_.point(w).feature == k && dist_xy(tri_.xy(w), q) <= r)
                        return true;
            }
        return false;
    }

private:
    using Key = std::tuple<int, long long, long long>;
    Key cell(FeatureKind k, const std::array<double, 2>& q) const {
        return std::make_tuple(k == FeatureKind::Upper ? 0 : 1,
                               static_cast<long long>(std::floor(q[0] / h_)),
                               static_cast<long long>(std::floor(q[1] / h_)));
    }

    const EditableTriangulation& tri_;
    const double h_;
    std::map<Key, std::vector<std::uint32_t>> grid_;
};

// Step 6: trace every fitted crease from its feature points, both ways, in steps of
// opt.trace_step: predict the next point along the direction, fit the crease around it, and
// put a feature point on the fitted line (a new vertex, or an existing one within `snap`).
// A trace stops at a feature point of its kind within 0.6 steps, where the fit fails or turns
// by more than 30 degrees, or at the outside.
class CreaseTracer {
public:
    CreaseTracer(EditableTriangulation& tri, const CreaseRefineOptions& opt, double R,
                 double cos_bend, double snap, double chord, double chord_min,
                 CreaseRefineResult& res)
        : tri_(tri), opt_(opt), h_(opt.trace_step), Rg_(std::max(R, opt.radius_max)),
          cos_bend_(cos_bend), snap_(snap), chord_(chord), chord_min_(chord_min), res_(res),
          grid_(tri, opt.trace_step), limit_(20 * (res.features + 1)) {}

    void run() {
        const std::size_t nseeds = tri_.vertex_count();
        for (std::uint32_t v = 0; v < nseeds; ++v) {
            if (v >= res_.dir.size() || (res_.dir[v][0] == 0 && res_.dir[v][1] == 0))
                continue;
            if (tri_.point(v).feature == FeatureKind::None)
                continue;
            for (double sense : {1.0, -1.0})
                trace_from(v, sense);
        }
        res_.dir.resize(tri_.vertex_count(), {0.0, 0.0});
    }

private:
    // One trace from seed v in direction sense × its crease direction.
    void trace_from(std::uint32_t v, double sense) {
        const FeatureKind kind = tri_.point(v).feature;
        std::uint32_t cur = v;
        std::array<double, 2> p = tri_.xy(v);
        std::array<double, 2> t{sense * res_.dir[v][0], sense * res_.dir[v][1]};
        double zc = tri_.point(v).z;
        for (int step = 0; step < opt_.trace_max && res_.traced < limit_; ++step) {
            std::array<double, 2> d{};
            const std::uint32_t nv = next_point(v, kind, cur, p, t, zc, d);
            if (nv == kNone)
                break;
            if (res_.dir.size() <= nv)
                res_.dir.resize(nv + 1, {0.0, 0.0});
            res_.dir[nv] = d;
            grid_.add(kind, nv);
            cur = nv;
            p = tri_.xy(nv);
            t = d;
            zc = tri_.point(nv).z;
        }
    }

    // One step from vertex cur at p along t: fit the crease one step on and mark its point.
    // Returns the marked vertex (d: the crease direction there), kNone where the trace stops.
    std::uint32_t next_point(std::uint32_t v, FeatureKind kind, std::uint32_t cur,
                             const std::array<double, 2>& p, const std::array<double, 2>& t,
                             double zc, std::array<double, 2>& d) {
        const double cos_turn = std::cos(30 * kPi / 180);
        const std::array<double, 2> q{p[0] + h_ * t[0], p[1] + h_ * t[1]};
        if (grid_.near(kind, q, 0.6 * h_, cur))
            return kNone;
        const std::uint32_t tq = tri_.locate(cur, q);
        if (tq == kNone || is_outside_triangle(tri_, tq))
            return kNone;
        gather(tri_, nullptr, tri_.tri(tq), q, zc, Rg_, chord_, chord_min_, N_);
        const Crease cr =
            find_crease_scales(N_.pts, N_.dist2, kind, opt_, cos_bend_, N_.sub, N_.kept);
        if (!cr.ok)
            return kNone;
        d = cr.dir;
        double dd = d[0] * t[0] + d[1] * t[1];
        if (dd < 0) {
            d = {-d[0], -d[1]};
            dd = -dd;
        }
        if (dd < cos_turn)
            return kNone;
        // the point of the crease line nearest q
        const double g2 = cr.ga * cr.ga + cr.gb * cr.gb;
        const double cx = -cr.gc * cr.ga / g2, cy = -cr.gc * cr.gb / g2;
        const std::array<double, 2> c{q[0] + cx, q[1] + cy};
        if (dist_xy(c, p) < 0.5 * h_)
            return kNone;
        const double z = zc + cr.A.a * cx + cr.A.b * cy + cr.A.c;
        return mark_point(v, kind, cur, c, z);
    }

    // The feature point at c (height z): onto an existing vertex within snap, else a new one.
    std::uint32_t mark_point(std::uint32_t v, FeatureKind kind, std::uint32_t cur,
                             const std::array<double, 2>& c, double z) {
        const std::uint32_t tc = tri_.locate(cur, c);
        if (tc == kNone || is_outside_triangle(tri_, tc))
            return kNone;
        std::uint32_t nv = kNone;
        for (std::uint32_t u : tri_.tri(tc))
            if (dist_xy(tri_.xy(u), c) <= snap_)
                nv = u;
        if (nv != kNone) {
            PathPoint& pu = tri_.point(nv);
            if (pu.inf || pu.feature != FeatureKind::None)
                return kNone;
            pu.feature = kind;
            pu.value = tri_.point(v).value;
            ++res_.traced_onto;
            return nv;
        }
        PathPoint np;
        const PathPoint& pc = tri_.point(cur);
        np.x = pc.x + (c[0] - tri_.xy(cur)[0]);
        np.y = pc.y + (c[1] - tri_.xy(cur)[1]);
        np.z = z;
        np.feature = kind;
        np.value = tri_.point(v).value;
        np.steiner = true;
        nv = tri_.insert_point(cur, np);
        if (nv != kNone)
            ++res_.traced;
        return nv;
    }

    EditableTriangulation& tri_;
    const CreaseRefineOptions& opt_;
    const double h_, Rg_, cos_bend_, snap_, chord_, chord_min_;
    CreaseRefineResult& res_;
    FeatureGrid grid_;
    const std::uint64_t limit_;
    Neighbourhood N_;
};

void trace(EditableTriangulation& tri, const CreaseRefineOptions& opt, double R, double cos_bend,
           double snap, double chord, double chord_min, CreaseRefineResult& res) {
    CreaseTracer(tri, opt, R, cos_bend, snap, chord, chord_min, res).run();
}

} // namespace

TwoPlaneFit fit_two_planes(const std::vector<std::array<double, 3>>& pts,
                           const CreaseRefineOptions& opt) {
    TwoPlaneFit best;
    if (pts.size() < 2 * static_cast<std::size_t>(std::max(1, opt.min_side)) || !(opt.radius > 0))
        return best;
    const double max_offset = opt.max_offset > 0 ? opt.max_offset : opt.radius / 2;
    const double spread = opt.min_spread > 0 ? opt.min_spread : opt.radius / 8;
    const double step = std::clamp(opt.angle_step_deg, 0.5, 90.0) * kPi / 180;
    Scan w;
    w.one.resize(pts.size());
    for (std::size_t i = 0; i < pts.size(); ++i) {
        w.total.add(pts[i]);
        w.one[i].add(pts[i]); // the products once (the same sums as add() per direction)
    }
    const int n = static_cast<int>(std::ceil(kPi / step - 1e-9));
    const double spread2[2] = {spread * spread, spread * spread};
    // Directions and offsets on a grid first (bins of max_offset / 16), then the exact split
    // positions within a bin of the best one.
    constexpr int kBins = 32;
    const double width = 2 * max_offset / kBins;
    for (int i = 0; i < n; ++i)
        scan_bins(pts, i * step, opt, -max_offset, max_offset, kBins, spread2, w, best);
    if (!best.ok)
        return best;
    // no refinement when the coarse best bends by less than half the minimum
    if (normals_cos(best.side[0], best.side[1]) > std::cos(0.5 * opt.min_bend_deg * kPi / 180))
        return best;
    // refine around the best direction
    const double phi0 = std::atan2(best.ny, best.nx);
    for (int j = -3; j <= 3; ++j)
        if (j != 0)
            scan_bins(pts, phi0 + j * step / 4, opt, -max_offset, max_offset, kBins, spread2, w,
                      best);
    const double phi1 = std::atan2(best.ny, best.nx);
    scan_direction(pts, phi1, opt, std::max(-max_offset, best.offset - width),
                   std::min(max_offset, best.offset + width), 0, spread2, w, best);
    return best;
}

namespace {

// The lengths refine_creases works with, from the options (defaults relative to the radius).
struct RefineScales {
    double R, Rg;            // fit radius; the largest radius of the fits (radius_max)
    double max_shift;        // how far along its path a feature point may move
    double snap;             // a target this close to a path vertex lands on it
    double max_dz;           // cap of the apex z against the path's z
    double cos_bend;         // cosine of the minimum bend
    double chord, chord_min; // long path edges sampled every `chord` when over chord_min
};

RefineScales refine_scales(const CreaseRefineOptions& opt) {
    const double R = opt.radius;
    RefineScales k{};
    k.R = R;
    k.max_shift = opt.max_shift > 0 ? opt.max_shift : R / 2;
    k.snap = opt.snap > 0 ? opt.snap : R / 50;
    k.max_dz = opt.max_dz > 0 ? opt.max_dz : R / 2;
    k.cos_bend = std::cos(opt.min_bend_deg * kPi / 180);
    k.Rg = std::max(R, opt.radius_max);
    k.chord = opt.chord_step > 0 ? opt.chord_step * R : 0;
    k.chord_min = std::max(2 * k.chord, opt.chord_min_length);
    return k;
}

// Where a feature point goes: onto vertex a (a == b) or a new vertex at lam on path edge a–b.
struct Target {
    std::uint32_t src = 0;
    std::uint32_t a = 0, b = 0; // path edge a < b; a == b: onto vertex a
    double lam = 0;             // position from a to b
    double z = 0;
    std::array<double, 2> dir{0, 0};
    FeatureKind kind = FeatureKind::None;
    double value = 0;
};

// What steps 1-4 found for one feature point.
struct Outcome {
    bool fitted = false, target = false, capped = false, nearer = false, smooth = false;
    int shared = 0; // smooth by its representative
    std::array<double, 2> dir{0, 0};
    Target tg;
};

// The fitted crease line near v in x-y: f(u) = ga (u - v)_x + gb (u - v)_y + gc, zero on it.
struct CreaseLine {
    double ga, gb, gc;
    std::array<double, 2> xv;
    double at(const std::array<double, 2>& xu) const {
        return ga * (xu[0] - xv[0]) + gb * (xu[1] - xv[1]) + gc;
    }
};

// Steps 1-4 for one feature point at a time. They only read the triangulation, so any
// number of threads may fit points side by side.
class CreaseFitter {
public:
    CreaseFitter(const EditableTriangulation& tri, const Adjacency& adj,
                 const CreaseRefineOptions& opt, const RefineScales& k)
        : tri_(tri), adj_(adj), opt_(opt), k_(k) {}

    // Kept out of fit_all's pass loop: inlined there, the gather's loops came out 1.4 % slower
    // (callgrind instruction counts of feature-graph on a 200k-point scan, GCC 12, -O3).
    [[gnu::noinline]] void fit(std::uint32_t v, Neighbourhood& L, Outcome& O) const {
        const PathPoint& pv = tri_.point(v);
        const auto& xv = tri_.xy(v);
        // 1. neighbourhood
        const std::uint32_t seed[1] = {v};
        gather(tri_, &adj_, seed, xv, pv.z, k_.Rg, k_.chord, k_.chord_min, L);
        // 2.-3. fit and verdict
        const Crease cr =
            find_crease_scales(L.pts, L.dist2, pv.feature, opt_, k_.cos_bend, L.sub, L.kept);
        if (!cr.ok) {
            O.smooth = cr.smooth;
            return;
        }
        O.fitted = true;
        O.nearer = cr.nearer;
        O.dir = cr.dir;
        if (!opt_.relocate)
            return;
        // 4. where the crease line crosses v's path
        const CreaseLine line{cr.ga, cr.gb, cr.gc, xv};
        const double fv = line.at(xv);
        if (fv == 0)
            return; // on the line already
        Target tg;
        if (path_crossing(v, line, fv, tg))
            place_target(v, cr, tg, O);
    }

private:
    // Vertices adjacent to u (each once per incident triangle side; duplicates harmless).
    template <class F> void for_neighbours(std::uint32_t u, F&& f) const {
        tri_.for_each_star(u, [&](std::uint32_t t) {
            for (std::uint32_t w : tri_.tri(t))
                if (w != u)
                    f(w);
        });
    }

    // The nearest crossing of the line within max_shift along v's path, either way: the
    // path edge tg.a → tg.b and tg.lam. False when v lacks a path neighbour on either side
    // or no crossing is within reach.
    bool path_crossing(std::uint32_t v, const CreaseLine& line, double fv, Target& tg) const {
        std::uint32_t starts[2] = {kNone, kNone};
        for_neighbours(v, [&](std::uint32_t w) {
            if (w == starts[0] || w == starts[1] || tri_.kind(v, w) != EdgeKind::Path ||
                !is_surface(tri_, w))
                return;
            (starts[0] == kNone ? starts[0] : starts[1]) = w;
        });
        bool found = false;
        double best_arc = 0;
        for (std::uint32_t first : starts) {
            if (first == kNone)
                return false;
            walk_to_line(v, first, line, fv, found, best_arc, tg);
        }
        return found;
    }

    // Follow the path from v through `first` until the line's sign changes (or max_shift);
    // a crossing nearer than best_arc becomes the target.
    void walk_to_line(std::uint32_t v, std::uint32_t first, const CreaseLine& line, double fv,
                      bool& found, double& best_arc, Target& tg) const {
        std::uint32_t prev = v, cur = first;
        double arc = dist_xy(tri_.xy(v), tri_.xy(first));
        double fp = fv;
        for (;;) {
            const double fc = line.at(tri_.xy(cur));
            if ((fp < 0) != (fc < 0) || fc == 0) {
                const double len = dist_xy(tri_.xy(prev), tri_.xy(cur));
                const double lam = fp / (fp - fc);
                const double at = arc - len + lam * len;
                if (at <= k_.max_shift && (!found || at < best_arc)) {
                    found = true;
                    best_arc = at;
                    tg.a = prev;
                    tg.b = cur;
                    tg.lam = lam;
                }
                return;
            }
            if (arc > k_.max_shift)
                return;
            std::uint32_t next = kNone;
            for_neighbours(cur, [&](std::uint32_t w) {
                if (next == kNone && w != prev && tri_.kind(cur, w) == EdgeKind::Path &&
                    is_surface(tri_, w))
                    next = w;
            });
            if (next == kNone)
                return;
            arc += dist_xy(tri_.xy(cur), tri_.xy(next));
            prev = cur;
            cur = next;
            fp = fc;
        }
    }

    // Orient the target edge (a < b), snap it onto a vertex or give it the apex z (capped by
    // max_dz against the path, and never on the inner side of the path's chord), and record it
    // unless it is v itself.
    void place_target(std::uint32_t v, const Crease& cr, Target& tg, Outcome& O) const {
        const PathPoint& pv = tri_.point(v);
        const auto& xv = tri_.xy(v);
        if (tg.a > tg.b) {
            std::swap(tg.a, tg.b);
            tg.lam = 1 - tg.lam;
        }
        const PathPoint &pa = tri_.point(tg.a), &pb = tri_.point(tg.b);
        const double len = dist_xy(tri_.xy(tg.a), tri_.xy(tg.b));
        if (tg.lam * len <= k_.snap) {
            tg.b = tg.a;
        } else if ((1 - tg.lam) * len <= k_.snap) {
            tg.a = tg.b;
        } else {
            const auto &xa = tri_.xy(tg.a), &xb = tri_.xy(tg.b);
            const double x = xa[0] + tg.lam * (xb[0] - xa[0]) - xv[0];
            const double y = xa[1] + tg.lam * (xb[1] - xa[1]) - xv[1];
            const double z_apex = pv.z + cr.A.a * x + cr.A.b * y + cr.A.c;
            const double z_path = pa.z + tg.lam * (pb.z - pa.z);
            // a ridge's apex lies above the chord of the samples bracketing it, a valley's
            // below: an apex on the other side is the fit's bias (a curved wall fitted by a
            // plane), and the chord is the better guess there
            const bool upper = pv.feature == FeatureKind::Upper;
            const bool lower = pv.feature == FeatureKind::Lower;
            // on a reduced chord the removed points vouch for the chord to within its bound
            const bool chord = opt_.chord_max_dz > 0 && opt_.chord_min_length > 0 &&
                               len > opt_.chord_min_length;
            const double cap = chord ? std::min(k_.max_dz, opt_.chord_max_dz) : k_.max_dz;
            tg.z = std::clamp(z_apex, upper ? z_path : z_path - cap, lower ? z_path : z_path + cap);
            O.capped = tg.z != z_apex;
        }
        if (tg.a == tg.b && tg.a == v)
            return; // snapped back onto itself
        tg.src = v;
        tg.dir = cr.dir;
        tg.kind = pv.feature;
        tg.value = pv.value;
        O.tg = tg;
        O.target = true;
    }

    const EditableTriangulation& tri_;
    const Adjacency& adj_;
    const CreaseRefineOptions& opt_;
    const RefineScales& k_;
};

// The feature points on the surface, in vertex order.
std::vector<std::uint32_t> surface_features(const EditableTriangulation& tri) {
    std::vector<std::uint32_t> feats;
    const auto nv = static_cast<std::uint32_t>(tri.vertex_count());
    for (std::uint32_t v = 0; v < nv; ++v)
        if (tri.point(v).feature != FeatureKind::None && is_surface(tri, v))
            feats.push_back(v);
    return feats;
}

// Shared smoothness: a feature point within Rg / 2 of a representative whose Rg disc is
// smooth to within the noise has no crease within Rg / 2 of itself either (any crease
// lies at least Rg from the representative), and a crease the fit accepts lies within
// half the radius: so it is smooth too, without a neighbourhood of its own. On noisy data
// bend-detect marks clusters of points on smooth ground; about one in ten is looked at.
// Representatives are picked in vertex order (a point is one unless an earlier one lies
// within `share`; else it refers to the nearest, the lower index on ties): deterministic.
// Returns per feature point the index (into feats) of its representative, kNone for itself.
std::vector<std::uint32_t> pick_representatives(const EditableTriangulation& tri,
                                                const std::vector<std::uint32_t>& feats,
                                                double share) {
    std::vector<std::uint32_t> rep(feats.size(), kNone);
    if (!(share > 0))
        return rep;
    // cells of side share (lookups only: no iteration order matters)
    struct CellHash {
        std::size_t operator()(const std::pair<long long, long long>& c) const {
            return static_cast<std::size_t>(
                (static_cast<std::uint64_t>(c.first) * 0x9E3779B97F4A7C15ull) ^
                static_cast<std::uint64_t>(c.second));
        }
    };
    std::unordered_map<std::pair<long long, long long>, std::vector<std::uint32_t>, CellHash> grid;
    grid.reserve(feats.size() / 4 + 16);
    auto key = [&](const std::array<double, 2>& q) {
        return std::make_pair(static_cast<long long>(std::floor(q[0] / share)),
                              static_cast<long long>(std::floor(q[1] / share)));
    };
    const double share2 = share * share;
    for (std::uint32_t k = 0; k < feats.size(); ++k) {
        const auto& q = tri.xy(feats[k]);
        const auto c = key(q);
        double best = share2; // squared distances
        for (long long dx = -1; dx <= 1; ++dx)
            for (long long dy = -1; dy <= 1; ++dy) {
                auto it = grid.find({c.first + dx, c.second + dy});
                if (it == grid.end())
                    continue;
                for (std::uint32_t r : it->second) {
                    const auto& xr = tri.xy(feats[r]);
                    const double ex = xr[0] - q[0], ey = xr[1] - q[1];
                    const double d = ex * ex + ey * ey;
                    if (d < best || (d == best && rep[k] != kNone && r < rep[k])) {
                        best = d;
                        rep[k] = r;
                    }
                }
            }
        if (rep[k] == kNone)
            grid[c].push_back(k);
    }
    return rep;
}

// Steps 1-4 for every feature point on nthreads threads (the results do not depend on their
// number). Pass 0: the representatives; pass 1: the others, unless their representative is
// smooth.
std::vector<Outcome> fit_all(const CreaseFitter& fitter, const std::vector<std::uint32_t>& feats,
                             const std::vector<std::uint32_t>& rep, unsigned nthreads) {
    std::vector<Outcome> outcome(feats.size());
    auto run = [&](unsigned id, int pass) {
        Neighbourhood L;
        for (std::size_t k = id; k < feats.size(); k += nthreads) {
            if ((rep[k] == kNone) != (pass == 0))
                continue;
            if (pass == 1 && outcome[rep[k]].smooth) {
                outcome[k].smooth = true;
                ++outcome[k].shared;
                continue;
            }
            fitter.fit(feats[k], L, outcome[k]);
        }
    };
    for (int pass = 0; pass < 2; ++pass) {
        run_threads(nthreads, [&](unsigned id) { run(id, pass); });
    }
    return outcome;
}

// The counts and directions of the outcomes, in feature order; the targets and the points
// found smooth.
void collect_outcomes(const std::vector<std::uint32_t>& feats, const std::vector<Outcome>& outcome,
                      bool drop_smooth, CreaseRefineResult& res, std::vector<Target>& targets,
                      std::vector<std::uint32_t>& smooth) {
    for (std::size_t k = 0; k < feats.size(); ++k) {
        const Outcome& O = outcome[k];
        if (O.fitted) {
            ++res.fitted;
            res.nearer += O.nearer;
            res.dir[feats[k]] = O.dir;
        }
        res.capped += O.capped;
        if (O.smooth && drop_smooth)
            smooth.push_back(feats[k]);
        res.shared += O.shared;
        if (O.target)
            targets.push_back(O.tg);
    }
}

// Step 5: clear the smooth points and the sources, then mark the targets in (edge,
// position) order, inserting Steiner vertices on the path edges.
class TargetPlacer {
public:
    TargetPlacer(EditableTriangulation& tri, double snap, CreaseRefineResult& res)
        : tri_(tri), snap_(snap), res_(res) {}

    void apply(const std::vector<std::uint32_t>& smooth, std::vector<Target>& targets) {
        for (std::uint32_t v : smooth) {
            tri_.point(v).feature = FeatureKind::None;
            tri_.point(v).value = 0;
        }
        res_.dropped = smooth.size();
        for (const auto& t : targets) {
            tri_.point(t.src).feature = FeatureKind::None;
            tri_.point(t.src).value = 0;
            res_.dir[t.src] = {0.0, 0.0};
        }
        std::sort(targets.begin(), targets.end(), [](const Target& x, const Target& y) {
            return std::tie(x.a, x.b, x.lam, x.src) < std::tie(y.a, y.b, y.lam, y.src);
        });
        for (std::size_t i = 0; i < targets.size();) {
            const Target& t = targets[i];
            if (t.a == t.b) {
                mark(t.a, t);
                ++res_.moved;
                ++i;
                continue;
            }
            // all targets on edge a–b, in position order
            std::size_t j = i;
            while (j < targets.size() && targets[j].a == t.a && targets[j].b == t.b)
                ++j;
            place_on_edge(targets, i, j);
            i = j;
        }
    }

private:
    // Give the feature back to its source (its target could not take it).
    void restore(const Target& t) {
        tri_.point(t.src).feature = t.kind;
        tri_.point(t.src).value = t.value;
        res_.dir[t.src] = t.dir;
    }

    void mark(std::uint32_t u, const Target& t) {
        PathPoint& p = tri_.point(u);
        if (p.feature == t.kind) {
            ++res_.merged;
            p.value = std::max(p.value, t.value);
            return;
        }
        if (p.feature != FeatureKind::None) { // the other kind is there: leave it
            restore(t);
            return;
        }
        p.feature = t.kind;
        p.value = t.value;
        if (res_.dir.size() <= u)
            res_.dir.resize(u + 1, {0.0, 0.0});
        res_.dir[u] = t.dir;
    }

    // targets [i, j) on one path edge a–b: split it at each (targets within snap of the
    // previous one join it).
    void place_on_edge(const std::vector<Target>& targets, std::size_t i, std::size_t j) {
        const Target& t = targets[i];
        const PathPoint pa = tri_.point(t.a), pb = tri_.point(t.b);
        const double len = std::hypot(pb.x - pa.x, pb.y - pa.y);
        std::uint32_t from = t.a;
        double last = -1;
        std::uint32_t last_v = kNone;
        for (std::size_t k = i; k < j; ++k) {
            const Target& tk = targets[k];
            if (last_v != kNone && (tk.lam - last) * len <= snap_) {
                mark(last_v, tk);
                continue;
            }
            PathPoint p;
            p.x = pa.x + tk.lam * (pb.x - pa.x);
            p.y = pa.y + tk.lam * (pb.y - pa.y);
            p.z = tk.z;
            p.steiner = true;
            const std::uint32_t sv = tri_.split_edge(from, t.b, p);
            if (sv == kNone) {
                restore(tk);
                continue;
            }
            ++res_.inserted;
            mark(sv, tk);
            from = sv;
            last = tk.lam;
            last_v = sv;
        }
    }

    EditableTriangulation& tri_;
    const double snap_;
    CreaseRefineResult& res_;
};

} // namespace

CreaseRefineResult refine_creases(EditableTriangulation& tri, const CreaseRefineOptions& opt) {
    CreaseRefineResult res;
    res.dir.assign(tri.vertex_count(), {0.0, 0.0});
    if (!(opt.radius > 0))
        return res;
    const RefineScales k = refine_scales(opt);
    const std::vector<std::uint32_t> feats = surface_features(tri);
    res.features = feats.size();
    // (few feature points: one thread, which then takes every one of them)
    const unsigned nthreads =
        feats.size() < 256 ? 1u
                           : static_cast<unsigned>(std::clamp<std::size_t>(opt.threads, 1, 64));
    Adjacency adj; // steps 1-4 only read the triangulation
    if (!feats.empty())
        adj = surface_adjacency(tri, nthreads, k.chord > 0 ? k.chord_min : 0);
    const std::vector<std::uint32_t> rep =
        pick_representatives(tri, feats, opt.drop_smooth ? k.Rg / 2 : 0);
    const std::vector<Outcome> outcome =
        fit_all(CreaseFitter(tri, adj, opt, k), feats, rep, nthreads);
    std::vector<Target> targets;
    std::vector<std::uint32_t> smooth;
    collect_outcomes(feats, outcome, opt.drop_smooth, res, targets, smooth);
    TargetPlacer(tri, k.snap, res).apply(smooth, targets);
    res.dir.resize(tri.vertex_count(), {0.0, 0.0});
    if (opt.trace_step > 0)
        trace(tri, opt, k.R, k.cos_bend, k.snap, k.chord, k.chord_min, res);
    return res;
}

} // namespace scanpath::features
