#include "scanpath/geom/segment_crossings.hpp"

#include "scanpath/geom/predicates.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace scanpath::geom {

namespace {

bool on_segment(const std::array<double, 2>& a, const std::array<double, 2>& b,
                const std::array<double, 2>& p) {
    // p collinear with a, b: inside the closed bounding box?
    return std::min(a[0], b[0]) <= p[0] && p[0] <= std::max(a[0], b[0]) &&
           std::min(a[1], b[1]) <= p[1] && p[1] <= std::max(a[1], b[1]);
}

} // namespace

bool segments_intersect(const std::array<double, 2>& a, const std::array<double, 2>& b,
                        const std::array<double, 2>& c, const std::array<double, 2>& d,
                        CrossingKind& kind) {
    // Quick bounding-box rejection.
    if (std::max(a[0], b[0]) < std::min(c[0], d[0]) ||
        std::max(c[0], d[0]) < std::min(a[0], b[0]) ||
        std::max(a[1], b[1]) < std::min(c[1], d[1]) || std::max(c[1], d[1]) < std::min(a[1], b[1]))
        return false;
    const int o1 = orient2d(a[0], a[1], b[0], b[1], c[0], c[1]);
    const int o2 = orient2d(a[0], a[1], b[0], b[1], d[0], d[1]);
    const int o3 = orient2d(c[0], c[1], d[0], d[1], a[0], a[1]);
    const int o4 = orient2d(c[0], c[1], d[0], d[1], b[0], b[1]);
    if (o1 * o2 < 0 && o3 * o4 < 0) {
        kind = CrossingKind::Proper;
        return true;
    }
    if ((o1 == 0 && on_segment(a, b, c)) || (o2 == 0 && on_segment(a, b, d)) ||
        (o3 == 0 && on_segment(c, d, a)) || (o4 == 0 && on_segment(c, d, b))) {
        kind = CrossingKind::Touch;
        return true;
    }
    return false;
}

namespace {

// A uniform grid over [minx, minx + w] x [miny, miny + h] with cells of about `cell`.
struct Grid {
    double minx, miny, sx, sy;
    std::int64_t nx, ny;
    double maxx = 0, maxy = 0; // the box's far corner as given (grid_for)
    Grid(double minx_, double miny_, double w, double h, double cell, double max_side)
        : minx(minx_), miny(miny_) {
        nx = static_cast<std::int64_t>(std::min(w / cell + 1.0, max_side));
        ny = static_cast<std::int64_t>(std::min(h / cell + 1.0, max_side));
        sx = static_cast<double>(nx) / w;
        sy = static_cast<double>(ny) / h;
    }
    std::size_t cells() const { return static_cast<std::size_t>(nx * ny); }
    std::int64_t cx(double x) const {
        return std::clamp<std::int64_t>(static_cast<std::int64_t>((x - minx) * sx), 0, nx - 1);
    }
    std::int64_t cy(double y) const {
        return std::clamp<std::int64_t>(static_cast<std::int64_t>((y - miny) * sy), 0, ny - 1);
    }
    // The cells of segment A–B: for each cell row it spans, the x-range of the segment in that
    // row (widened by one cell for rounding safety at row boundaries).
    template <class F>
    void for_cells(const std::array<double, 2>& A, const std::array<double, 2>& B, F&& fn) const {
        const std::int64_t r0 = cy(std::min(A[1], B[1])), r1 = cy(std::max(A[1], B[1]));
        const std::int64_t c0 = cx(std::min(A[0], B[0])), c1 = cx(std::max(A[0], B[0]));
        if (r0 == r1 || c0 == c1 || (r1 - r0 + 1) * (c1 - c0 + 1) <= 4) {
            for (std::int64_t r = r0; r <= r1; ++r)
                for (std::int64_t c = c0; c <= c1; ++c)
                    fn(static_cast<std::size_t>(r * nx + c));
            return;
        }
        const double dy = B[1] - A[1], dx = B[0] - A[0];
        for (std::int64_t r = r0; r <= r1; ++r) {
            const double ylo = miny + static_cast<double>(r) / sy;
            const double yhi = miny + static_cast<double>(r + 1) / sy;
            double t0 = (ylo - A[1]) / dy, t1 = (yhi - A[1]) / dy;
            if (t0 > t1)
                std::swap(t0, t1);
            t0 = std::clamp(t0, 0.0, 1.0);
            t1 = std::clamp(t1, 0.0, 1.0);
            const double xa = A[0] + t0 * dx, xb = A[0] + t1 * dx;
            std::int64_t ca = cx(std::min(xa, xb)) - 1, cb = cx(std::max(xa, xb)) + 1;
            ca = std::max(ca, c0);
            cb = std::min(cb, c1);
            for (std::int64_t c = ca; c <= cb; ++c)
                fn(static_cast<std::size_t>(r * nx + c));
        }
    }
};

// The grid for segments segs[i], i from `ids` (all of them when null): over their bounding
// box, cells about twice their mean length but at least (box area / (per * count)) in area.
Grid grid_for(const std::vector<std::array<double, 2>>& xy, const std::vector<Seg>& segs,
              const std::vector<std::uint32_t>* ids, double per, double max_side) {
    double minx = std::numeric_limits<double>::infinity(), miny = minx;
    double maxx = -minx, maxy = -minx, total_len = 0;
    auto add = [&](const Seg& sg) {
        const auto &A = xy[sg[0]], &B = xy[sg[1]];
        minx = std::min({minx, A[0], B[0]});
        maxx = std::max({maxx, A[0], B[0]});
        miny = std::min({miny, A[1], B[1]});
        maxy = std::max({maxy, A[1], B[1]});
        total_len += std::hypot(B[0] - A[0], B[1] - A[1]);
    };
    if (ids)
        for (std::uint32_t i : *ids)
            add(segs[i]);
    else
        for (const auto& sg : segs)
            add(sg);
    const double count = static_cast<double>(ids ? ids->size() : segs.size());
    const double w = std::max(maxx - minx, 1e-300), h = std::max(maxy - miny, 1e-300);
    double cell = 2.0 * total_len / count;
    const double min_cell = std::sqrt(w * h / (per * count));
    if (!(cell >= min_cell))
        cell = min_cell;
    if (!(cell > 0))
        cell = std::max(w, h);
    Grid g(minx, miny, w, h, cell, max_side);
    g.maxx = maxx;
    g.maxy = maxy;
    return g;
}

// Few query segments among many: a grid over the query segments only (cells about twice their
// mean length, at least a quarter of the area per query), each query in the cells it passes
// through, every segment looked up in the cells it passes through; the pairs whose bounding
// boxes overlap are tested exactly in (query, segment) order: the visits of the full grid,
// without a grid over every segment.
void crossings_of_few(
    const std::vector<std::array<double, 2>>& xy, const std::vector<Seg>& segs,
    const std::vector<std::uint32_t>& query,
    const std::function<void(std::uint32_t, std::uint32_t, CrossingKind)>& visit) {
    const std::size_t q = query.size();
    // cells about twice the queries' mean length, at least a quarter of the area per query
    const Grid g = grid_for(xy, segs, &query, 4.0, 4096.0);
    // each query segment in the cells it passes through
    const std::size_t ncell = g.cells();
    std::vector<std::uint32_t> start(ncell + 1, 0);
    for (std::uint32_t k = 0; k < q; ++k)
        g.for_cells(xy[segs[query[k]][0]], xy[segs[query[k]][1]],
                    [&](std::size_t c) { ++start[c + 1]; });
    for (std::size_t c = 0; c < ncell; ++c)
        start[c + 1] += start[c];
    std::vector<std::uint32_t> items(start[ncell]);
    {
        std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
        for (std::uint32_t k = 0; k < q; ++k)
            g.for_cells(xy[segs[query[k]][0]], xy[segs[query[k]][1]],
                        [&](std::size_t c) { items[fill[c]++] = k; });
    }
    // (query position, segment) pairs with overlapping boxes
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    for (std::uint32_t j = 0; j < segs.size(); ++j) {
        const auto &A = xy[segs[j][0]], &B = xy[segs[j][1]];
        const double lx = std::min(A[0], B[0]), hx = std::max(A[0], B[0]);
        const double ly = std::min(A[1], B[1]), hy = std::max(A[1], B[1]);
        if (hx < g.minx || lx > g.maxx || hy < g.miny || ly > g.maxy)
            continue;
        g.for_cells(A, B, [&](std::size_t c) {
            for (std::uint32_t t = start[c]; t < start[c + 1]; ++t) {
                const std::uint32_t i = query[items[t]];
                if (i == j)
                    continue;
                const auto &C = xy[segs[i][0]], &D = xy[segs[i][1]];
                if (std::max(C[0], D[0]) < lx || std::min(C[0], D[0]) > hx ||
                    std::max(C[1], D[1]) < ly || std::min(C[1], D[1]) > hy)
                    continue;
                pairs.emplace_back(items[t], j);
            }
        });
    }
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    for (const auto& [k, j] : pairs) {
        const std::uint32_t i = query[k];
        const auto &s = segs[i], &t = segs[j];
        if (s[0] == t[0] || s[0] == t[1] || s[1] == t[0] || s[1] == t[1])
            continue;
        CrossingKind kind{};
        if (segments_intersect(xy[s[0]], xy[s[1]], xy[t[0]], xy[t[1]], kind))
            visit(i, j, kind);
    }
}

} // namespace

void find_segment_crossings(
    const std::vector<std::array<double, 2>>& xy, const std::vector<Seg>& segs,
    const std::vector<std::uint32_t>& query,
    const std::function<void(std::uint32_t, std::uint32_t, CrossingKind)>& visit) {
    const std::size_t m = segs.size();
    if (m < 2)
        return;
    if (!query.empty() && query.size() * 16 < m) {
        crossings_of_few(xy, segs, query, visit);
        return;
    }
    // Cell about twice the mean segment length, but not more cells than ~2 per segment.
    const Grid g = grid_for(xy, segs, nullptr, 2.0, 65535.0);
    auto for_cells = [&](std::uint32_t si, auto&& fn) {
        g.for_cells(xy[segs[si][0]], xy[segs[si][1]], fn);
    };
    const std::size_t ncell = g.cells();
    std::vector<std::uint32_t> start(ncell + 1, 0);
    for (std::uint32_t i = 0; i < m; ++i)
        for_cells(i, [&](std::size_t c) { ++start[c + 1]; });
    for (std::size_t c = 0; c < ncell; ++c)
        start[c + 1] += start[c];
    std::vector<std::uint32_t> items(start[ncell]);
    {
        std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
        for (std::uint32_t i = 0; i < m; ++i)
            for_cells(i, [&](std::size_t c) { items[fill[c]++] = i; });
    }
    std::vector<std::uint32_t> cand;
    auto test_one = [&](std::uint32_t i, bool only_greater) {
        cand.clear();
        for_cells(i, [&](std::size_t c) {
            for (std::uint32_t k = start[c]; k < start[c + 1]; ++k) {
                const std::uint32_t j = items[k];
                if (j == i || (only_greater && j < i))
                    continue;
                cand.push_back(j);
            }
        });
        std::sort(cand.begin(), cand.end());
        cand.erase(std::unique(cand.begin(), cand.end()), cand.end());
        const auto& s = segs[i];
        for (std::uint32_t j : cand) {
            const auto& t = segs[j];
            if (s[0] == t[0] || s[0] == t[1] || s[1] == t[0] || s[1] == t[1])
                continue;
            CrossingKind kind{};
            if (segments_intersect(xy[s[0]], xy[s[1]], xy[t[0]], xy[t[1]], kind))
                visit(i, j, kind);
        }
    };
    if (query.empty()) {
        for (std::uint32_t i = 0; i < m; ++i)
            test_one(i, true);
    } else {
        for (std::uint32_t i : query)
            test_one(i, false);
    }
}

} // namespace scanpath::geom
