#include "scanpath/features/feature_graph.hpp"
#include "scanpath/synth/rng.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <map>

#include "fixtures.hpp"

using namespace scanpath;
using namespace scanpath::features;

namespace {

double ridge_x(double y) {
    return 3 + 0.4 * y;
}

// Raster over a roof with an oblique ridge; the ridge point of every row is a feature point.
MeshData roof(int rows = 10, bool upper = true) {
    const double s = upper ? 1 : -1;
    auto paths = testing::raster_paths(
        rows, 0, 1, 0, 10, 0.25,
        [&](double x, double y) { return s * (2 - 0.8 * std::fabs(x - ridge_x(y))); },
        [](int r) { return std::vector<double>{ridge_x(r)}; });
    for (auto& p : paths)
        for (auto& q : p)
            if (std::fabs(q.x - ridge_x(q.y)) < 1e-12) {
                q.feature = upper ? FeatureKind::Upper : FeatureKind::Lower;
                q.value = 0.9;
            }
    return testing::cdt_mesh(paths);
}

std::map<std::uint32_t, int> degrees(const FeatureGraphs& g) {
    std::map<std::uint32_t, int> d;
    for (const auto& e : g.edges) {
        ++d[e.a];
        ++d[e.b];
    }
    return d;
}

} // namespace

TEST_CASE("estimate_path_spacing: raster rows one unit apart", "[features]") {
    EditableTriangulation t(roof());
    REQUIRE(estimate_path_spacing(t) == Approx(1).epsilon(0.05));
}

TEST_CASE("estimate_path_spacing: dense rows with x-y jitter", "[features]") {
    // rows 1 apart, samples 0.02 apart along them, each moved across its row by up to +-0.06
    // (as x-y noise does where a dense scan climbs a steep wall): triangles whose far edge
    // lies a few samples along the vertex's own row must not count
    auto paths = testing::raster_paths(8, 0, 1, 0, 6, 0.02, [](double, double) { return 1.0; });
    synth::Rng rng(12345);
    auto jitter = [&] { return 0.12 * (rng.uniform01() - 0.5); };
    for (auto& p : paths)
        for (auto& q : p)
            q.y += jitter();
    EditableTriangulation t(testing::cdt_mesh(paths));
    REQUIRE(estimate_path_spacing(t) == Approx(1).epsilon(0.1));
}

TEST_CASE("build_feature_graphs: an oblique ridge becomes one chain", "[features]") {
    const bool crease = GENERATE(true, false);
    EditableTriangulation t(roof());
    FeatureGraphOptions opt;
    opt.crease_test = crease;
    const auto g = build_feature_graphs(t, opt);
    REQUIRE(g.points[0] == 10);
    REQUIRE(g.points[1] == 0);
    REQUIRE(g.trees[0] == 1);
    REQUIRE(g.graphs[0] == 1);
    REQUIRE(g.edges.size() == 9);
    REQUIRE(g.rejected_crease == 0);
    for (const auto& e : g.edges) {
        // consecutive rows only
        REQUIRE(std::fabs(t.point(e.a).y - t.point(e.b).y) == Approx(1));
        REQUIRE(e.kind == FeatureKind::Upper);
    }
    REQUIRE(g.max_distance == Approx(3 * g.path_spacing));
}

TEST_CASE("build_feature_graphs: leaves close a rim loop", "[features]") {
    // Rows across a circular plateau; the rim points of each row are upper feature points.
    const double cx = 5, cy = 5, R = 3;
    auto rim = [&](int r) {
        const double y = 1.75 + 0.5 * r;
        const double h = R * R - (y - cy) * (y - cy);
        if (h <= 0)
            return std::vector<double>{};
        return std::vector<double>{cx - std::sqrt(h), cx + std::sqrt(h)};
    };
    auto paths = testing::raster_paths(
        14, 1.75, 0.5, 0, 10, 0.25,
        [&](double x, double y) { return std::hypot(x - cx, y - cy) <= R + 1e-9 ? 2.0 : 0.0; },
        rim);
    std::size_t nf = 0;
    for (int r = 0; r < 14; ++r)
        for (auto& q : paths[static_cast<std::size_t>(r)])
            for (double x : rim(r))
                if (std::fabs(q.x - x) < 1e-12) {
                    q.feature = FeatureKind::Upper;
                    ++nf;
                }
    EditableTriangulation t(testing::cdt_mesh(paths));
    FeatureGraphOptions opt;
    opt.crease_test = GENERATE(false, true);
    opt.max_distance = 3; // the rows meet the rim tangentially: 2.4 apart at the poles
    const auto g = build_feature_graphs(t, opt);
    REQUIRE(g.points[0] == nf);
    REQUIRE(g.graphs[0] == 1);
    REQUIRE(g.edges.size() == nf); // a cycle: as many edges as points
    for (const auto& [v, d] : degrees(g))
        REQUIRE(d == 2);
    REQUIRE(g.leaf_edges[0] == 1);
}

TEST_CASE("connection_allowed: no connection across an outside region", "[features]") {
    // Rows 0..6; points with 4 < x < 6 on rows 2..4 are ∞-points (a hole to the plate).
    auto paths = testing::raster_paths(7, 0, 1, 0, 10, 0.5, [](double, double) { return 1.0; });
    std::map<std::pair<int, int>, std::uint32_t> id;
    std::uint32_t k = 0;
    for (int r = 0; r < 7; ++r)
        for (auto& q : paths[static_cast<std::size_t>(r)]) {
            if (r >= 2 && r <= 4 && q.x > 4 && q.x < 6) {
                q.inf = true;
                q.z = 0;
            }
            id[{r, static_cast<int>(std::lround(q.x * 2))}] = k++;
        }
    EditableTriangulation t(testing::cdt_mesh(paths));
    REQUIRE(connection_allowed(t, id[{3, 6}], id[{3, 7}]));        // (3,3)-(3.5,3) left of the hole
    REQUIRE_FALSE(connection_allowed(t, id[{3, 7}], id[{3, 13}])); // across the hole
    REQUIRE_FALSE(connection_allowed(t, id[{1, 10}], id[{5, 10}])); // through it vertically
    REQUIRE(connection_allowed(t, id[{0, 2}], id[{6, 4}]));
}

TEST_CASE("crease_test: ridges pass, flat ground and the wrong kind fail", "[features]") {
    EditableTriangulation ridge(roof());
    // ridge points of rows 2 and 3
    std::uint32_t a = kNone, b = kNone;
    for (std::uint32_t v = 0; v < ridge.vertex_count(); ++v)
        if (ridge.point(v).feature == FeatureKind::Upper) {
            if (ridge.point(v).y == 2)
                a = v;
            if (ridge.point(v).y == 3)
                b = v;
        }
    REQUIRE(a != kNone);
    REQUIRE(b != kNone);
    REQUIRE(crease_test(ridge, a, b, FeatureKind::Upper, 1, 10) == CreaseVerdict::Crease);
    REQUIRE(crease_test(ridge, a, b, FeatureKind::Lower, 1, 10) == CreaseVerdict::NoCrease);
    EditableTriangulation valley(roof(10, false));
    REQUIRE(crease_test(valley, a, b, FeatureKind::Lower, 1, 10) == CreaseVerdict::Crease);
    // Two ridge points on one flank of a plane: no crease between them.
    auto flat = testing::raster_paths(6, 0, 1, 0, 10, 0.5,
                                      [](double x, double y) { return 0.1 * x + 0.2 * y; });
    EditableTriangulation plane(testing::cdt_mesh(flat));
    REQUIRE(crease_test(plane, 2 * 21 + 4, 3 * 21 + 8, FeatureKind::Upper, 1, 10) ==
            CreaseVerdict::NoCrease);
}

TEST_CASE("build_feature_graphs: the crease test drops a connection across flat ground",
          "[features]") {
    // Two parallel ridges 2 units apart joined by a flat valley floor at the same height as the
    // ridges' feet; a stray upper feature point on the floor sits between them.
    auto h = [](double x, double) {
        const double d1 = std::fabs(x - 3), d2 = std::fabs(x - 7);
        return std::max({0.0, 1 - 2 * d1, 1 - 2 * d2});
    };
    auto paths = testing::raster_paths(6, 0, 1, 0, 10, 0.25, h);
    for (auto& p : paths)
        for (auto& q : p)
            if (q.x == 3 || q.x == 7)
                q.feature = FeatureKind::Upper;
    paths[2][20].feature = FeatureKind::Upper; // x = 5, flat floor
    EditableTriangulation t(testing::cdt_mesh(paths));
    FeatureGraphOptions opt;
    opt.max_distance = 2.5; // reaches from the stray point to both ridges
    const auto with = build_feature_graphs(t, opt);
    opt.crease_test = false;
    const auto without = build_feature_graphs(t, opt);
    auto touches_stray = [&](const FeatureGraphs& g) {
        for (const auto& e : g.edges)
            if (t.point(e.a).x == 5 || t.point(e.b).x == 5)
                return true;
        return false;
    };
    REQUIRE(touches_stray(without));
    REQUIRE_FALSE(touches_stray(with));
    REQUIRE(with.rejected_crease > 0);
    REQUIRE(with.graphs[0] == 2);
}

TEST_CASE("build_feature_graphs: crossing upper and lower edges are removed", "[features]") {
    auto paths = testing::raster_paths(2, 0, 1, 0, 2, 1, [](double, double) { return 0.0; });
    // (0,0) upper, (2,1) upper; (2,0) lower, (0,1) lower: the two diagonals cross.
    paths[0][0].feature = FeatureKind::Upper;
    paths[1][2].feature = FeatureKind::Upper;
    paths[0][2].feature = FeatureKind::Lower;
    paths[1][0].feature = FeatureKind::Lower;
    EditableTriangulation t(testing::cdt_mesh(paths));
    FeatureGraphOptions opt;
    opt.crease_test = false;
    opt.max_distance = 5;
    const auto g = build_feature_graphs(t, opt);
    REQUIRE(g.removed_crossing_kinds == 2);
    REQUIRE(g.edges.empty());
}

TEST_CASE("build_feature_graphs: the same graphs on one thread and on two", "[features]") {
    // A ridge (upper) and a valley (lower) three units apart, both oblique.
    auto height = [](double x, double y) {
        const double r = ridge_x(y);
        return x <= r + 3 ? 2 - 0.8 * std::fabs(x - r) : -0.4 + 0.8 * (x - r - 3);
    };
    auto paths = testing::raster_paths(12, 0, 1, 0, 14, 0.25, height, [](int r) {
        return std::vector<double>{ridge_x(r), ridge_x(r) + 3};
    });
    for (auto& p : paths)
        for (auto& q : p) {
            if (std::fabs(q.x - ridge_x(q.y)) < 1e-12)
                q.feature = FeatureKind::Upper;
            else if (std::fabs(q.x - ridge_x(q.y) - 3) < 1e-12)
                q.feature = FeatureKind::Lower;
        }
    EditableTriangulation t(testing::cdt_mesh(paths));
    FeatureGraphOptions opt;
    opt.crease_test = GENERATE(false, true);
    const auto one = build_feature_graphs(t, opt);
    opt.threads = 2;
    const auto two = build_feature_graphs(t, opt);
    REQUIRE(one.points[0] == 12);
    REQUIRE(one.points[1] == 12);
    REQUIRE(one.edges.size() == two.edges.size());
    for (std::size_t k = 0; k < one.edges.size(); ++k) {
        CHECK(one.edges[k].a == two.edges[k].a);
        CHECK(one.edges[k].b == two.edges[k].b);
        CHECK(one.edges[k].kind == two.edges[k].kind);
        CHECK(one.edges[k].length == two.edges[k].length);
        CHECK(one.edges[k].from_leaves == two.edges[k].from_leaves);
    }
    for (int ki = 0; ki < 2; ++ki) {
        CHECK(one.trees[ki] == two.trees[ki]);
        CHECK(one.singletons[ki] == two.singletons[ki]);
        CHECK(one.leaf_edges[ki] == two.leaf_edges[ki]);
        CHECK(one.graphs[ki] == two.graphs[ki]);
    }
    CHECK(one.rejected_connection == two.rejected_connection);
    CHECK(one.rejected_crease == two.rejected_crease);
    CHECK(one.rejected_direction == two.rejected_direction);
    CHECK(one.crease_undecided == two.crease_undecided);
    CHECK(one.graphs[0] >= 1);
    CHECK(one.graphs[1] >= 1);
}
