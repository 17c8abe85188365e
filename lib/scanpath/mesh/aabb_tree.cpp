#include "scanpath/mesh/aabb_tree.hpp"

#include "scanpath/core/errors.hpp"

#include <algorithm>
#include <cmath>

namespace scanpath::mesh {

namespace {

constexpr std::uint32_t kLeafSize = 4;
constexpr int kMaxDepth = 100;

double box_dist2(V3 q, V3 lo, V3 hi) {
    double d = 0, t;
    t = q.x < lo.x ? lo.x - q.x : q.x > hi.x ? q.x - hi.x : 0;
    d += t * t;
    t = q.y < lo.y ? lo.y - q.y : q.y > hi.y ? q.y - hi.y : 0;
    d += t * t;
    t = q.z < lo.z ? lo.z - q.z : q.z > hi.z ? q.z - hi.z : 0;
    d += t * t;
    return d;
}

} // namespace

TriangleTree::TriangleTree(std::vector<V3> points, std::vector<std::array<std::uint32_t, 3>> faces)
    : points_(std::move(points)), faces_(std::move(faces)) {
    const std::size_t n = faces_.size();
    SCANPATH_ASSERT(n < 0x7fffffffu, "too many triangles for the index");
    for (const auto& f : faces_)
        for (auto v : f)
            SCANPATH_ASSERT(v < points_.size(), "face index out of range");
    if (n == 0)
        return;
    // Sort the faces along a Morton (Z-order) curve of their centroids, then split the
    // sorted range in halves: a balanced tree built in O(F log F) by one sort.
    std::vector<V3> cen(n);
    V3 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
          std::numeric_limits<double>::infinity()};
    V3 hi{-lo.x, -lo.y, -lo.z};
    for (std::size_t i = 0; i < n; ++i) {
        const auto& f = faces_[i];
        const V3 c = (1.0 / 3.0) * (points_[f[0]] + points_[f[1]] + points_[f[2]]);
        cen[i] = c;
        lo = {std::min(lo.x, c.x), std::min(lo.y, c.y), std::min(lo.z, c.z)};
        hi = {std::max(hi.x, c.x), std::max(hi.y, c.y), std::max(hi.z, c.z)};
    }
    auto spread = [](std::uint64_t v) { // 21 bits → every third bit
        v &= 0x1fffff;
        v = (v | v << 32) & 0x1f00000000ffffULL;
        v = (v | v << 16) & 0x1f0000ff0000ffULL;
        v = (v | v << 8) & 0x100f00f00f00f00fULL;
        v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
        v = (v | v << 2) & 0x1249249249249249ULL;
        return v;
    };
    auto quant = [](double x, double l, double h) {
        if (!(h > l))
            return std::uint64_t{0};
        const double t = (x - l) / (h - l) * 2097151.0;
        return static_cast<std::uint64_t>(t < 0 ? 0 : t > 2097151.0 ? 2097151.0 : t);
    };
    std::vector<std::pair<std::uint64_t, std::uint32_t>> keys(n);
    for (std::size_t i = 0; i < n; ++i) {
        const V3& c = cen[i];
        keys[i] = {spread(quant(c.x, lo.x, hi.x)) | spread(quant(c.y, lo.y, hi.y)) << 1 |
                       spread(quant(c.z, lo.z, hi.z)) << 2,
                   static_cast<std::uint32_t>(i)};
    }
    std::sort(keys.begin(), keys.end());
    order_.resize(n);
    codes_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        order_[i] = keys[i].second;
        codes_[i] = keys[i].first;
    }
    nodes_.reserve(2 * (n / 2 + 1));
    nodes_.emplace_back();
    build(0, 0, static_cast<std::uint32_t>(n), 0);
    codes_.clear();
    codes_.shrink_to_fit();
}

void TriangleTree::build(std::uint32_t node, std::uint32_t begin, std::uint32_t end, int depth) {
    if (end - begin <= kLeafSize || depth >= kMaxDepth) {
        V3 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
              std::numeric_limits<double>::infinity()};
        V3 hi{-lo.x, -lo.y, -lo.z};
        for (std::uint32_t i = begin; i < end; ++i)
            for (auto v : faces_[order_[i]]) {
                const V3& p = points_[v];
                lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
                hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
            }
        nodes_[node].lo = lo;
        nodes_[node].hi = hi;
        nodes_[node].first = begin;
        nodes_[node].count = end - begin;
        return;
    }
    // Split where the highest differing Morton bit of the range flips (Karras 2012), so each
    // child is a compact cell of the Z-order grid; the median when all codes are equal.
    std::uint32_t mid = begin + (end - begin) / 2;
    const std::uint64_t diff = codes_[begin] ^ codes_[end - 1];
    if (diff != 0) {
        int bit = 63;
        while (!((diff >> bit) & 1u))
            --bit;
        const std::uint64_t mask = ~((std::uint64_t{1} << bit) - 1); // bits ≥ bit
        const std::uint64_t split = (codes_[begin] & mask) | (std::uint64_t{1} << bit);
        mid = static_cast<std::uint32_t>(
            std::lower_bound(codes_.begin() + begin, codes_.begin() + end, split) - codes_.begin());
    }
    const auto left = static_cast<std::uint32_t>(nodes_.size());
    nodes_.emplace_back();
    nodes_.emplace_back();
    nodes_[node].first = left;
    nodes_[node].count = 0;
    build(left, begin, mid, depth + 1);
    build(left + 1, mid, end, depth + 1);
    const Node& a = nodes_[left];
    const Node& b = nodes_[left + 1];
    nodes_[node].lo = {std::min(a.lo.x, b.lo.x), std::min(a.lo.y, b.lo.y),
                       std::min(a.lo.z, b.lo.z)};
    nodes_[node].hi = {std::max(a.hi.x, b.hi.x), std::max(a.hi.y, b.hi.y),
                       std::max(a.hi.z, b.hi.z)};
}

TriangleTree::Hit TriangleTree::nearest(V3 q) const {
    Hit best;
    if (nodes_.empty())
        return best;
    struct Item {
        std::uint32_t node;
        double d2;
    };
    Item stack[2 * kMaxDepth + 8];
    int sp = 0;
    stack[sp++] = {0, box_dist2(q, nodes_[0].lo, nodes_[0].hi)};
    while (sp > 0) {
        const Item it = stack[--sp];
        if (it.d2 > best.dist2)
            continue;
        const Node& n = nodes_[it.node];
        if (n.count > 0) {
            for (std::uint32_t i = n.first; i < n.first + n.count; ++i) {
                const std::uint32_t f = order_[i];
                const auto& t = faces_[f];
                const V3 c =
                    closest_point_on_triangle(q, points_[t[0]], points_[t[1]], points_[t[2]]);
                const V3 d = q - c;
                const double d2 = dot(d, d);
                if (d2 < best.dist2 || (d2 == best.dist2 && f < best.face)) {
                    best.dist2 = d2;
                    best.face = f;
                    best.point = c;
                }
            }
            continue;
        }
        const std::uint32_t a = n.first, b = n.first + 1;
        const double da = box_dist2(q, nodes_[a].lo, nodes_[a].hi);
        const double db = box_dist2(q, nodes_[b].lo, nodes_[b].hi);
        // Push the farther child first so the nearer one is visited next.
        if (da <= db) {
            if (db <= best.dist2)
                stack[sp++] = {b, db};
            if (da <= best.dist2)
                stack[sp++] = {a, da};
        } else {
            if (da <= best.dist2)
                stack[sp++] = {a, da};
            if (db <= best.dist2)
                stack[sp++] = {b, db};
        }
    }
    return best;
}

bool TriangleTree::vertical_offset(V3 q, double& dz) const {
    bool found = false;
    visit_xy(q.x, q.y, [&](std::uint32_t fi) {
        const auto& f = faces_[fi];
        const V3 a = points_[f[0]], b = points_[f[1]], c = points_[f[2]];
        const double det = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
        if (det == 0)
            return; // vertical or degenerate face: no height
        const double l1 = ((q.x - a.x) * (c.y - a.y) - (c.x - a.x) * (q.y - a.y)) / det;
        const double l2 = ((b.x - a.x) * (q.y - a.y) - (q.x - a.x) * (b.y - a.y)) / det;
        const double l0 = 1 - l1 - l2;
        const double tol = -1e-12;
        if (l0 < tol || l1 < tol || l2 < tol)
            return;
        const double d = q.z - (l0 * a.z + l1 * b.z + l2 * c.z);
        if (!found || std::fabs(d) < std::fabs(dz)) {
            dz = d;
            found = true;
        }
    });
    return found;
}

} // namespace scanpath::mesh
