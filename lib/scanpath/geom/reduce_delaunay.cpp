#include "scanpath/geom/reduce_delaunay.hpp"

#include "scanpath/core/errors.hpp"
#include "scanpath/tri/path_triangulation.hpp"

#include <algorithm>

namespace scanpath::geom {

DelaunayGraph delaunay_graph(const std::vector<PathPoint>& pts) {
    DelaunayGraph g;
    const std::size_t n = pts.size();
    SCANPATH_ASSERT(n < 0xfff00000u, "too many points for 32-bit indices");
    g.rep.resize(n);
    g.group_size.assign(n, 0);
    g.x.resize(n);
    g.y.resize(n);
    g.z.resize(n);
    g.hull.assign(n, 0);
    g.ring_start.assign(n + 1, 0);
    if (n == 0) {
        g.degenerate = true;
        return g;
    }
    tri::PathTriangulator b;
    b.reserve(n);
    std::vector<PathPoint> one(1);
    for (const auto& p : pts) {
        one[0] = PathPoint{};
        one[0].x = p.x;
        one[0].y = p.y;
        one[0].z = p.z;
        b.add_path(one); // one-point paths: nothing is forced, the plain Delaunay graph
    }
    tri::TriangulationWork w;
    const tri::TriangulationResult r = b.finish(&w);
    const tri::Triangulation& t = w.t;
    g.x0 = w.x0;
    g.y0 = w.y0;
    g.degenerate = r.degenerate;
    for (std::uint32_t i = 0; i < n; ++i) {
        const std::uint32_t v = t.rep(i);
        g.rep[i] = v;
        ++g.group_size[v];
        g.x[i] = t.x(i);
        g.y[i] = t.y(i);
        g.z[i] = i < w.z.size() ? w.z[v] : pts[i].z;
    }
    if (g.degenerate)
        return g;
    // Rings: counter-clockwise around each representative; a hull vertex's ring starts just
    // after the vertex at infinity and ends just before it.
    std::vector<std::uint32_t> tmp;
    g.ring.reserve(6 * n + 16);
    for (std::uint32_t v = 0; v < n; ++v) {
        g.ring_start[v] = static_cast<std::uint32_t>(g.ring.size());
        if (g.rep[v] != v)
            continue;
        const std::uint32_t s = t.edge_of(v);
        SCANPATH_ASSERT(s != tri::kNone, "delaunay_graph: a vertex is not in the triangulation");
        tmp.clear();
        std::size_t inf_at = tmp.size();
        bool on_hull = false;
        std::uint32_t e = s;
        do {
            const std::uint32_t u = t.dest(e);
            if (u == tri::kInfinite) {
                SCANPATH_ASSERT(!on_hull, "delaunay_graph: vertex at infinity twice in a ring");
                on_hull = true;
                inf_at = tmp.size();
            } else {
                tmp.push_back(u);
            }
            e = t.ccw_around(e);
        } while (e != s);
        if (on_hull)
            std::rotate(tmp.begin(), tmp.begin() + static_cast<std::ptrdiff_t>(inf_at), tmp.end());
        g.hull[v] = on_hull;
        g.ring.insert(g.ring.end(), tmp.begin(), tmp.end());
    }
    g.ring_start[n] = static_cast<std::uint32_t>(g.ring.size());
    for (std::uint32_t i = 0; i < n; ++i)
        g.hull[i] = g.hull[g.rep[i]];
    return g;
}

} // namespace scanpath::geom
