// Independent cross-check of the path triangulation against CGAL's
// Constrained_Delaunay_triangulation_2 (the only test file that includes CGAL).
#include "scanpath/tri/path_triangulation.hpp"

#include <catch2/catch.hpp>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <algorithm>
#include <array>
#include <vector>

#include "unit/tri/tri_check.hpp"
#include "unit/tri/tri_gen.hpp"

using namespace scanpath;
using namespace scanpath::tri;

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT =
    CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::No_constraint_intersection_tag>;

using EdgeSet = std::vector<std::array<std::uint32_t, 2>>;

struct Edges {
    EdgeSet all, constrained;
};

// Our edges in triangulation vertex ids.
Edges ours(const Triangulation& t) {
    Edges r;
    for (std::uint32_t e = 0; e < t.halfedge_count(); ++e) {
        const std::uint32_t a = t.origin(e), b = t.dest(e);
        if (a == kInfinite || b == kInfinite || a > b)
            continue;
        r.all.push_back({a, b});
        if (t.constraint(e))
            r.constrained.push_back({a, b});
    }
    std::sort(r.all.begin(), r.all.end());
    std::sort(r.constrained.begin(), r.constrained.end());
    return r;
}

// CGAL's CDT of the same points (our local coordinates, bit for bit) and segments.
Edges cgal(const Triangulation& t, const std::vector<std::uint32_t>& vertices,
           const EdgeSet& segments) {
    CDT cdt;
    std::vector<CDT::Vertex_handle> vh(t.vertex_count());
    for (std::uint32_t v : vertices) {
        vh[v] = cdt.insert(K::Point_2(t.x(v), t.y(v)));
        vh[v]->info() = v;
    }
    for (const auto& s : segments)
        cdt.insert_constraint(vh[s[0]], vh[s[1]]);
    Edges r;
    for (auto e = cdt.finite_edges_begin(); e != cdt.finite_edges_end(); ++e) {
        std::uint32_t a = e->first->vertex(CDT::cw(e->second))->info();
        std::uint32_t b = e->first->vertex(CDT::ccw(e->second))->info();
        if (a > b)
            std::swap(a, b);
        r.all.push_back({a, b});
        if (cdt.is_constrained(*e))
            r.constrained.push_back({a, b});
    }
    std::sort(r.all.begin(), r.all.end());
    std::sort(r.constrained.begin(), r.constrained.end());
    return r;
}

std::vector<std::uint32_t> used_vertices(const Triangulation& t) {
    std::vector<std::uint32_t> v;
    for (std::uint32_t i = 0; i < t.vertex_count(); ++i)
        if (t.edge_of(i) != kNone)
            v.push_back(i);
    return v;
}

void cross_check(const std::vector<Path>& paths, bool original_segments) {
    PathTriangulator b;
    for (const auto& p : paths)
        b.add_path(p);
    TriangulationWork w;
    const auto res = b.finish(&w);
    REQUIRE_FALSE(res.degenerate);
    REQUIRE(check_triangulation(w.t, true).empty());
    const Edges mine = ours(w.t);
    EdgeSet segs;
    if (original_segments) {
        // the input path edges themselves (no crossings: the CDT must contain them as given)
        std::uint32_t k = 0;
        for (const auto& p : testgen::kept_points(paths)) {
            for (std::uint32_t i = 0; i + 1 < p.size(); ++i) {
                const std::uint32_t a = w.t.rep(k + i), c = w.t.rep(k + i + 1);
                if (a != c)
                    segs.push_back({std::min(a, c), std::max(a, c)});
            }
            k += static_cast<std::uint32_t>(p.size());
        }
        std::sort(segs.begin(), segs.end());
        segs.erase(std::unique(segs.begin(), segs.end()), segs.end());
    } else {
        segs = mine.constrained; // split at Steiner points: our own sub-segments
    }
    const Edges theirs = cgal(w.t, used_vertices(w.t), segs);
    REQUIRE(theirs.all.size() == mine.all.size());
    CHECK(theirs.all == mine.all);
    CHECK(theirs.constrained == mine.constrained);
    if (original_segments)
        CHECK(mine.constrained == segs);
}

} // namespace

TEST_CASE("path triangulation: equals CGAL's CDT on raster scans", "[tri][cgal]") {
    const auto seed = GENERATE(range(1, 7));
    testgen::RasterSpec s;
    s.lines = 40;
    s.points_per_line = 120;
    s.noise = 0.4;
    s.angle = 0.1 * seed;
    s.seed = static_cast<std::uint64_t>(seed);
    cross_check(testgen::raster(s), true);
}

TEST_CASE("path triangulation: equals CGAL's CDT on random walks with Steiner points",
          "[tri][cgal]") {
    const auto seed = GENERATE(range(1, 7));
    const auto paths = testgen::random_walks(40, 60, static_cast<std::uint64_t>(seed));
    cross_check(paths, false);
}

TEST_CASE("path triangulation: equals CGAL's CDT on crossing rasters", "[tri][cgal]") {
    const auto seed = GENERATE(range(1, 4));
    testgen::RasterSpec s;
    s.lines = 30;
    s.points_per_line = 90;
    s.noise = 0.4;
    s.cross = true;
    s.seed = static_cast<std::uint64_t>(seed);
    cross_check(testgen::raster(s), false);
}

TEST_CASE("path triangulation: equals CGAL's CDT on a 100k-point scan", "[tri][cgal][slow]") {
    testgen::RasterSpec s;
    s.lines = 200;
    s.points_per_line = 500;
    s.noise = 0.4;
    s.seed = 7;
    cross_check(testgen::raster(s), true);
    s.cross = true;
    s.lines = 100;
    cross_check(testgen::raster(s), false);
}
