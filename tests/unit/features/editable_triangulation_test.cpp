#include "scanpath/features/editable_triangulation.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <set>

#include "fixtures.hpp"

using namespace scanpath;
using features::EditableTriangulation;
using features::kNone;
using features::WalkEvent;

namespace {

// Unit square split by the diagonal 0-2: faces (0,1,2), (0,2,3).
MeshData square() {
    MeshData m;
    for (auto [x, y] : {std::pair{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}}) {
        PathPoint p;
        p.x = x;
        p.y = y;
        m.vertices.push_back(p);
    }
    m.faces = {{0, 1, 2}, {0, 2, 3}};
    m.edges = {{0, 1, EdgeKind::Path}, {2, 3, EdgeKind::Path}};
    return m;
}

std::vector<std::vector<PathPoint>> random_points(std::uint64_t seed, int n) {
    std::mt19937_64 rng(seed);
    auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
    std::vector<std::vector<PathPoint>> out;
    for (int i = 0; i < n; ++i) {
        PathPoint p;
        p.x = u() * 10;
        p.y = u() * 10;
        p.z = std::sin(p.x) + p.y;
        out.push_back({p});
    }
    return out;
}

} // namespace

TEST_CASE("EditableTriangulation: round trip of a square", "[features]") {
    const MeshData m = square();
    EditableTriangulation t(m);
    t.check();
    REQUIRE(t.has_edge(0, 2));
    REQUIRE(t.has_edge(2, 0));
    REQUIRE_FALSE(t.has_edge(1, 3));
    REQUIRE(t.find_halfedge(0, 2).valid());
    REQUIRE_FALSE(t.find_halfedge(1, 0).valid()); // hull edge seen from outside
    REQUIRE(t.kind(1, 0) == EdgeKind::Path);
    const MeshData back = t.to_mesh();
    REQUIRE(back.faces == m.faces);
    REQUIRE(back.edges.size() == 2);
}

TEST_CASE("EditableTriangulation: flip and split keep the structure", "[features]") {
    EditableTriangulation t(square());
    REQUIRE(t.flip(t.find_halfedge(0, 2)));
    t.check();
    REQUIRE(t.has_edge(1, 3));
    REQUIRE_FALSE(t.has_edge(0, 2));
    REQUIRE(t.kind(0, 1) == EdgeKind::Path);
    REQUIRE(t.kind(3, 2) == EdgeKind::Path);
    PathPoint s;
    s.x = 0.5;
    s.y = 0;
    s.z = 7;
    const auto v = t.split_edge(0, 1, s);
    REQUIRE(v == 4);
    t.check();
    REQUIRE(t.triangle_count() == 3);
    REQUIRE(t.kind(0, 4) == EdgeKind::Path);
    REQUIRE(t.kind(4, 1) == EdgeKind::Path);
    REQUIRE(t.kind(4, 3) == EdgeKind::Other);
    // Interior split: both sides.
    PathPoint c;
    c.x = 0.5;
    c.y = 0.5;
    REQUIRE(t.split_edge(1, 3, c) == 5);
    t.check();
    REQUIRE(t.triangle_count() == 5);
    // Not strictly between: refused, nothing changed.
    PathPoint off;
    off.x = 2;
    off.y = 2;
    REQUIRE(t.split_edge(2, 3, off) == kNone);
    t.check();
}

TEST_CASE("EditableTriangulation: rejects a clockwise face and a non-manifold edge", "[features]") {
    MeshData m = square();
    m.faces[0] = {0, 2, 1};
    REQUIRE_THROWS(EditableTriangulation(m));
    m = square();
    m.faces.push_back({0, 1, 2});
    REQUIRE_THROWS(EditableTriangulation(m));
}

TEST_CASE("EditableTriangulation: walk counts the crossed path edges", "[features]") {
    auto paths = testing::raster_paths(5, 0, 1, 0, 4, 0.5, [](double, double) { return 0.0; });
    EditableTriangulation t(testing::cdt_mesh(paths));
    // From (0.25?) vertex 0 at (0,0) to the last vertex of row 4 at (4,4): crosses rows 1..3.
    const std::uint32_t a = 0, b = static_cast<std::uint32_t>(t.vertex_count() - 1);
    int path_crossings = 0, vertices = 0;
    bool reached = false;
    t.walk(a, b, {}, [&](const WalkEvent& e) {
        if (e.type == WalkEvent::CrossEdge && e.kind == EdgeKind::Path)
            ++path_crossings;
        if (e.type == WalkEvent::HitVertex) {
            ++vertices;
            reached = e.c == b;
        }
        return true;
    });
    // The diagonal passes exactly through (1,1), (2,2), (3,3): vertices, not crossings.
    REQUIRE(reached);
    REQUIRE(vertices == 4);
    REQUIRE(path_crossings == 0);
    // Point location and height.
    double z = -1;
    REQUIRE(t.height_at(0, t.to_local(1.3, 2.6), z));
    REQUIRE(z == Approx(0));
    REQUIRE_FALSE(t.height_at(0, t.to_local(-1, 2), z));
}

TEST_CASE("insert_constraint: a long edge through free edges is forced by flips", "[features]") {
    const auto seed = GENERATE(range(1, 21));
    EditableTriangulation t(
        testing::cdt_mesh(random_points(static_cast<std::uint64_t>(seed), 200)));
    const std::size_t nt = t.triangle_count();
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed) * 7);
    for (int k = 0; k < 10; ++k) {
        const auto a = static_cast<std::uint32_t>(rng() % 200),
                   b = static_cast<std::uint32_t>(rng() % 200);
        if (a == b)
            continue;
        auto r = t.insert_constraint(a, b, EdgeKind::Feature);
        INFO("seed " << seed << " edge " << a << "-" << b << ": " << r.why);
        // Earlier constraints may block a later one; a success must show the edge.
        if (r.ok && r.pieces.size() == 1) {
            REQUIRE(t.has_edge(a, b));
            REQUIRE(t.kind(a, b) == EdgeKind::Feature);
        }
        if (r.ok)
            REQUIRE(r.steiner == 0);
        t.check();
    }
    REQUIRE(t.triangle_count() == nt); // flips only: the count stays
}

TEST_CASE("insert_constraint: crossing a path edge inserts a Steiner point with the path's z",
          "[features]") {
    // Three rows; row 1 has a slope in z so the path edge's z is well defined.
    auto paths = testing::raster_paths(3, 0, 1, 0, 3, 1,
                                       [](double x, double y) { return y == 1 ? x : 0.0; });
    EditableTriangulation t(testing::cdt_mesh(paths));
    // From (0.?) row 0 vertex 0 = (0,0) to row 2 vertex (3,2) (index 11).
    const std::uint32_t a = 0, b = 11;
    REQUIRE(t.point(b).x == 3);
    REQUIRE(t.point(b).y == 2);
    auto r = t.insert_constraint(a, b, EdgeKind::Feature);
    REQUIRE(r.ok);
    REQUIRE(r.steiner == 1);
    t.check();
    const std::uint32_t s = static_cast<std::uint32_t>(t.vertex_count() - 1);
    const auto& p = t.point(s);
    REQUIRE(p.steiner);
    REQUIRE(p.x == Approx(1.5));
    REQUIRE(p.y == Approx(1));
    REQUIRE(p.z == Approx(1.5)); // the path edge's z (row 1: z = x), not the segment's 0
    REQUIRE(t.kind(a, s) == EdgeKind::Feature);
    REQUIRE(t.kind(s, b) == EdgeKind::Feature);
    // Path edge (1,1)-(2,1) = vertices 5-6 is split into two path edges.
    REQUIRE_FALSE(t.has_edge(5, 6));
    REQUIRE(t.kind(5, s) == EdgeKind::Path);
    REQUIRE(t.kind(s, 6) == EdgeKind::Path);
}

TEST_CASE("insert_constraint: an ∞-edge blocks the insertion", "[features]") {
    auto paths = testing::raster_paths(3, 0, 1, 0, 3, 1, [](double, double) { return 0.0; });
    for (auto& q : paths[1])
        q.inf = true;
    EditableTriangulation t(testing::cdt_mesh(paths));
    auto r = t.insert_constraint(0, 11, EdgeKind::Feature);
    REQUIRE_FALSE(r.ok);
    t.check();
}

TEST_CASE("make_delaunay: ignoring constraints gives the Delaunay triangulation", "[features]") {
    // A CDT with long constraints, flipped back: every edge must be locally Delaunay, equal to
    // the CDT without constraints (general position: random points).
    const auto seed = GENERATE(range(1, 6));
    auto pts = random_points(static_cast<std::uint64_t>(seed), 150);
    std::vector<std::vector<PathPoint>> one{{}};
    for (auto& p : pts)
        one[0].push_back(p[0]);
    // Constrained: points as one polyline would cross itself; use short chains instead.
    std::vector<std::vector<PathPoint>> chains;
    for (std::size_t i = 0; i + 1 < pts.size(); i += 2)
        chains.push_back({pts[i][0], pts[i + 1][0]});
    // Drop crossing chains naively: keep only chains not crossing earlier ones is overkill;
    // instead compare against the unconstrained triangulation of the same points.
    EditableTriangulation plain(testing::cdt_mesh(pts));
    EditableTriangulation t(testing::cdt_mesh(pts));
    // Force some random edges (they are feature constraints now), then drop them.
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
    for (int k = 0; k < 5; ++k)
        t.insert_constraint(static_cast<std::uint32_t>(rng() % 150),
                            static_cast<std::uint32_t>(rng() % 150), EdgeKind::Feature, false);
    t.make_delaunay(true);
    t.check();
    const auto a = t.to_mesh(), b = plain.to_mesh();
    REQUIRE(a.faces == b.faces);
}
