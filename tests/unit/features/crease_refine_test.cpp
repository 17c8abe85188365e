#include "scanpath/features/crease_refine.hpp"
#include "scanpath/features/editable_triangulation.hpp"
#include "scanpath/synth/rng.hpp"

#include <catch2/catch.hpp>

#include <cmath>

#include "fixtures.hpp"

using namespace scanpath;
using namespace scanpath::features;

namespace {

constexpr double kPi = 3.14159265358979323846;
double ridge_x(double y) {
    return 3.03 + 0.41 * y;
} // never on a sample
double roof_z(double x, double y) {
    return 2 - 0.8 * std::fabs(x - ridge_x(y));
}

// Marks the sample one step right of the ridge as the (upper) feature, on every row.
template <class Paths> void mark_right_of_ridge(Paths& paths) {
    for (auto& p : paths)
        for (std::size_t i = 0; i + 1 < p.size(); ++i)
            if (p[i].x < ridge_x(p[i].y) && p[i + 1].x > ridge_x(p[i].y) && i + 2 < p.size()) {
                p[i + 2].feature = FeatureKind::Upper;
                p[i + 2].value = 0.8;
            }
}

} // namespace

TEST_CASE("fit_two_planes: a noise-free ridge is found with its direction and offset",
          "[features]") {
    // ridge through (0.1, 0) at 30 degrees; rows 0.5 apart, samples 0.1 apart
    const double tx = std::cos(kPi / 6), ty = std::sin(kPi / 6);
    std::vector<std::array<double, 3>> pts;
    for (double y = -1; y <= 1.001; y += 0.5)
        for (double x = -1; x <= 1.001; x += 0.1) {
            const double d = (x - 0.1) * -ty + y * tx; // signed distance to the ridge
            pts.push_back({x, y, 1 - 0.5 * std::fabs(d)});
        }
    CreaseRefineOptions opt;
    opt.radius = 1.5;
    const auto f = fit_two_planes(pts, opt);
    REQUIRE(f.ok);
    CHECK(f.sse < 1e-3);
    // the split normal is the ridge's normal (up to sign and the angular resolution)
    CHECK(std::fabs(f.nx * -ty + f.ny * tx) > std::cos(3 * kPi / 180));
    // the planes' intersection is the ridge
    const auto &A = f.side[0], &B = f.side[1];
    for (double s : {-0.5, 0.0, 0.5}) {
        const double x = 0.1 + s * tx, y = s * ty;
        CHECK(A.a * x + A.b * y + A.c == Approx(1).margin(1e-9));
        CHECK(B.a * x + B.b * y + B.c == Approx(1).margin(1e-9));
    }
}

TEST_CASE("fit_two_planes: too few or collinear points give no fit", "[features]") {
    CreaseRefineOptions opt;
    opt.radius = 1;
    std::vector<std::array<double, 3>> line;
    for (int i = 0; i < 20; ++i)
        line.push_back({0.1 * i - 1, 0, std::fabs(0.1 * i - 1)});
    CHECK_FALSE(fit_two_planes(line, opt).ok); // one path alone: no plane on either side
    CHECK_FALSE(fit_two_planes({{0, 0, 0}, {1, 0, 0}, {0, 1, 1}}, opt).ok);
    CHECK_FALSE(fit_two_planes({}, opt).ok);
}

TEST_CASE("refine_creases: feature points a sample off the ridge move onto it", "[features]") {
    // raster rows y = 0..9 (path spacing 1), samples every 0.25 in x; the ridge x = 3 + 0.4 y
    // falls between samples. Mark the sample one step right of the ridge as the feature.
    auto paths = testing::raster_paths(10, 0, 1, 0, 10, 0.25, roof_z);
    mark_right_of_ridge(paths);
    EditableTriangulation tri(testing::cdt_mesh(paths));
    const std::size_t n0 = tri.vertex_count();
    CreaseRefineOptions opt;
    opt.radius = 1.5;
    const auto r = refine_creases(tri, opt);
    tri.check();
    CHECK(r.features == 10);
    CHECK(r.fitted == 10);
    // onto a new vertex, or onto a sample within the snap distance (radius / 50) of the ridge
    CHECK(r.inserted + r.moved == 10);
    CHECK(r.inserted >= 5);
    CHECK(tri.vertex_count() == n0 + r.inserted);
    std::size_t on_ridge = 0;
    const double l = std::hypot(0.41, 1);
    for (std::uint32_t v = 0; v < tri.vertex_count(); ++v) {
        const auto& p = tri.point(v);
        if (p.feature == FeatureKind::None)
            continue;
        INFO("feature at " << p.x << " " << p.y << " " << p.z);
        CHECK(p.value == 0.8);
        if (v >= n0) { // a new Steiner vertex: exactly on the ridge, at the apex height
            CHECK(p.steiner);
            CHECK(p.x == Approx(ridge_x(p.y)).margin(1e-9));
            CHECK(p.z == Approx(2).margin(1e-9));
        } else {
            CHECK(std::fabs(p.x - ridge_x(p.y)) <= opt.radius / 50);
        }
        CHECK(std::fabs(r.dir[v][0] * 0.41 / l + r.dir[v][1] / l) == Approx(1).margin(1e-9));
        ++on_ridge;
    }
    CHECK(on_ridge == 10);
}

TEST_CASE("refine_creases: a valley is not taken for a ridge", "[features]") {
    auto paths = testing::raster_paths(10, 0, 1, 0, 10, 0.25,
                                       [](double x, double y) { return -roof_z(x, y); });
    for (auto& p : paths)
        for (auto& q : p)
            if (std::fabs(q.x - ridge_x(q.y)) < 0.13)
                q.feature = FeatureKind::Upper; // wrong kind
    EditableTriangulation tri(testing::cdt_mesh(paths));
    CreaseRefineOptions opt;
    opt.radius = 1.5;
    const auto r = refine_creases(tri, opt);
    CHECK(r.features > 0);
    CHECK(r.fitted == 0);
    CHECK(r.inserted + r.moved == 0);
}

TEST_CASE("refine_creases: a crown edge beside a narrow chamfer stays on the crown edge",
          "[features]") {
    // Rows along x, 0.8 apart: a crown (z = 10, x <= 3), a 0.6 wide 45 degree chamfer, a steep
    // wall (slope 9.5, sampled densely as a probe climbing it is) and the plate. Feature points
    // on the sample at the crown edge x = 3. The disc around the crown edge reaches the wall,
    // whose points misfit any plane through the chamfer, so the best split of the whole disc is
    // the chamfer edge x = 3.6; the nearer crease found inside its crown side must win.
    auto z = [](double x, double) {
        if (x <= 3)
            return 10.0;
        if (x <= 3 + 0.6)
            return 10 - (x - 3);
        return std::max(0.0, 10 - 0.6 - 9.5 * (x - 3 - 0.6));
    };
    std::vector<double> wall;
    for (double x = 3.01 + 0.6; x < 3.95 + 0.6; x += 0.02)
        wall.push_back(x);
    auto paths = testing::raster_paths(10, 0, 0.8, 0, 8, 0.2, z, [&](int) { return wall; });
    // noise 0.025 in z and in x-y; x-y noise shows in z times the slope
    synth::Rng rng(777);
    auto gauss = [&] { return rng.gaussian(); };
    for (auto& p : paths)
        for (auto& q : p) {
            const double slope = q.x <= 3 ? 0 : q.x <= 3 + 0.6 ? 1 : q.z > 0 ? 9.5 : 0;
            q.z += 0.025 * std::sqrt(1 + slope * slope) * gauss();
            if (std::fabs(q.x - 3) < 1e-9)
                q.feature = FeatureKind::Upper;
        }
    EditableTriangulation tri(testing::cdt_mesh(paths));
    CreaseRefineOptions opt;
    opt.radius = 1.2;
    opt.radius_max = 2.0;
    opt.noise = 0.025;
    opt.noise_xy = 0.025;
    const auto r = refine_creases(tri, opt);
    tri.check();
    REQUIRE(r.features == 10);
    CHECK(r.fitted >= 8);
    CHECK(r.nearer >= 1);
    std::size_t on_crown = 0, on_chamfer = 0;
    for (std::uint32_t v = 0; v < tri.vertex_count(); ++v) {
        const auto& p = tri.point(v);
        if (p.feature == FeatureKind::None)
            continue;
        on_crown += std::fabs(p.x - 3) < 0.1;
        on_chamfer += std::fabs(p.x - 3 - 0.6) < 0.3;
    }
    CHECK(on_crown >= 8);
    CHECK(on_chamfer == 0);
}

TEST_CASE("refine_creases: feature points on a smooth noisy surface are dropped", "[features]") {
    // a gently curved surface with z noise 0.025; every second sample marked (bend-detect marks
    // noise on noisy data); a quadric explains every neighbourhood to within the noise. The
    // outcome is the same on one thread and on three.
    synth::Rng rng(99);
    auto gauss = [&] { return rng.gaussian(); };
    auto paths = testing::raster_paths(16, 0, 0.8, 0, 10, 0.25,
                                       [](double x, double y) { return 0.02 * x * x + 0.1 * y; });
    int k = 0;
    for (auto& p : paths)
        for (auto& q : p) {
            q.z += 0.025 * gauss();
            if (++k % 2 == 0)
                q.feature = k % 4 == 0 ? FeatureKind::Upper : FeatureKind::Lower;
        }
    const bool drop = GENERATE(true, false);
    EditableTriangulation tri(testing::cdt_mesh(paths)), tri3 = tri;
    CreaseRefineOptions opt;
    opt.radius = 1.2;
    opt.radius_max = 2.0;
    opt.noise = 0.025;
    opt.drop_smooth = drop;
    const auto r = refine_creases(tri, opt);
    opt.threads = 3;
    const auto r3 = refine_creases(tri3, opt);
    REQUIRE(r.features > 256); // more than one thread takes
    CHECK(r3.dropped == r.dropped);
    CHECK(r3.shared == r.shared);
    REQUIRE(tri3.vertex_count() == tri.vertex_count());
    for (std::uint32_t v = 0; v < tri.vertex_count(); ++v)
        REQUIRE(tri3.point(v).feature == tri.point(v).feature);
    CHECK(r.fitted == 0);
    std::size_t left = 0;
    for (std::uint32_t v = 0; v < tri.vertex_count(); ++v)
        left += tri.point(v).feature != FeatureKind::None;
    if (drop) {
        CHECK(r.dropped > r.features * 9 / 10);
        CHECK(r.shared > r.dropped / 2); // most without a fit of their own
        CHECK(left == r.features - r.dropped);
    } else {
        CHECK(r.dropped == 0);
        CHECK(r.shared == 0);
        CHECK(left == r.features);
    }
}

TEST_CASE("refine_creases: on reduced data the points along long path edges carry the plane",
          "[features]") {
    // Rows along x, 0.8 apart, across a flat top (z = 10) that ends at x = 5 in a wall of
    // slope 2. TDS left the top as one chord per row (x = 0 to the edge sample at x = 5); the
    // wall keeps its samples. Around the crease the top has vertices only on the line x = 5:
    // no plane without the points along the chords.
    auto z = [](double x, double) { return x <= 5 ? 10.0 : std::max(0.0, 10 - 2 * (x - 5)); };
    auto paths = testing::raster_paths(10, 0, 0.8, 5, 10, 0.25, z,
                                       [](int) { return std::vector<double>{0.0}; });
    for (auto& p : paths)
        for (auto& q : p)
            if (std::fabs(q.x - 5) < 1e-9)
                q.feature = FeatureKind::Upper;
    const double chord = GENERATE(0.25, 0.0);
    EditableTriangulation tri(testing::cdt_mesh(paths));
    CreaseRefineOptions opt;
    opt.radius = 1.2;
    opt.chord_step = chord;
    const auto r = refine_creases(tri, opt);
    REQUIRE(r.features == 10);
    if (chord > 0) {
        CHECK(r.fitted >= 8);
        for (std::uint32_t v = 0; v < tri.vertex_count(); ++v)
            if (r.dir[v][0] != 0 || r.dir[v][1] != 0)
                CHECK(std::fabs(r.dir[v][1]) > std::cos(5 * kPi / 180)); // along y
    } else {
        CHECK(r.fitted <= 2);
    }
}

TEST_CASE("refine_creases: a chord that only crosses the neighbourhood carries the plane too",
          "[features]") {
    // Rows along x, 0.8 apart; a flat top (z = 10) for y <= 4.4 and a wall of slope 2 beyond:
    // a crease parallel to the rows, between the rows y = 4.0 and 4.8. TDS left each flat
    // row as one chord from x = 0 to x = 20, both ends far outside the neighbourhood of a
    // feature point on the row y = 4.8; the chords must still be found (they are edges of the
    // triangles around the points found).
    auto z = [](double, double y) { return y <= 4.4 ? 10.0 : 10 - 2 * (y - 4.4); };
    std::vector<std::vector<PathPoint>> paths;
    for (int r = 0; r < 10; ++r) {
        const double y = 0.8 * r;
        std::vector<PathPoint> row;
        for (double x = 0; x <= 20.001; x += y <= 4.4 ? 20 : 0.25) {
            PathPoint p;
            p.x = x;
            p.y = y;
            p.z = z(x, y);
            row.push_back(p);
        }
        paths.push_back(row);
    }
    for (auto& q : paths[6])
        if (std::fabs(q.x - 10) < 1e-9)
            q.feature = FeatureKind::Upper;
    const double chord = GENERATE(0.25, 0.0);
    EditableTriangulation tri(testing::cdt_mesh(paths));
    CreaseRefineOptions opt;
    opt.radius = 2.0;
    opt.chord_step = chord;
    opt.trace_step = 0;
    const auto r = refine_creases(tri, opt);
    REQUIRE(r.features == 1);
    if (chord > 0) {
        REQUIRE(r.fitted == 1);
        for (std::uint32_t v = 0; v < tri.vertex_count(); ++v)
            if (r.dir[v][0] != 0 || r.dir[v][1] != 0)
                CHECK(std::fabs(r.dir[v][0]) > std::cos(5 * kPi / 180)); // along x
    } else {
        CHECK(r.fitted == 0);
    }
}

TEST_CASE("refine_creases: with few feature points every one is fitted on any thread count",
          "[features]") {
    // 10 feature points (fewer than the parallel threshold): two threads must not leave every
    // other one unlooked-at
    auto paths = testing::raster_paths(10, 0, 1, 0, 10, 0.25, roof_z);
    for (auto& p : paths)
        for (std::size_t i = 0; i + 1 < p.size(); ++i)
            if (p[i].x < ridge_x(p[i].y) && p[i + 1].x > ridge_x(p[i].y) && i + 2 < p.size())
                p[i + 2].feature = FeatureKind::Upper;
    for (unsigned threads : {1u, 2u, 4u}) {
        EditableTriangulation tri(testing::cdt_mesh(paths));
        CreaseRefineOptions opt;
        opt.radius = 1.5;
        opt.threads = threads;
        const auto r = refine_creases(tri, opt);
        INFO("threads " << threads);
        CHECK(r.features == 10);
        CHECK(r.fitted == 10);
    }
}

TEST_CASE("refine_creases: on a reduced chord the apex stays within chord_max_dz of the chord",
          "[features]") {
    // The roof of the test above with every path edge taken for a reduced chord
    // (chord_min_length below the sample step): the removed points vouch for the chord, so a
    // new crease vertex keeps the chord's z to within chord_max_dz instead of the apex z 2.
    auto paths = testing::raster_paths(10, 0, 1, 0, 10, 0.25, roof_z);
    mark_right_of_ridge(paths);
    const double cap = GENERATE(0.0, 0.001);
    EditableTriangulation tri(testing::cdt_mesh(paths));
    const std::size_t n0 = tri.vertex_count();
    CreaseRefineOptions opt;
    opt.radius = 1.5;
    opt.chord_min_length = 0.1;
    opt.chord_max_dz = cap;
    const auto r = refine_creases(tri, opt);
    REQUIRE(r.inserted >= 5);
    for (std::uint32_t v = n0; v < tri.vertex_count(); ++v) {
        const auto& p = tri.point(v);
        if (p.feature == FeatureKind::None)
            continue;
        // the chord's z there: the samples at 0.25 steps bracketing the vertex on its row
        const double x0 = 0.25 * std::floor(p.x / 0.25), x1 = x0 + 0.25;
        const double t = (p.x - x0) / 0.25;
        const double chord_z = (1 - t) * roof_z(x0, p.y) + t * roof_z(x1, p.y);
        INFO("vertex at " << p.x << " " << p.y << " z " << p.z << ", chord " << chord_z);
        REQUIRE(2 - chord_z > 0.01); // the apex is well above the chord here
        if (cap > 0)
            CHECK(p.z - chord_z <= cap + 1e-12);
        else
            CHECK(p.z == Approx(2).margin(1e-9));
    }
}
