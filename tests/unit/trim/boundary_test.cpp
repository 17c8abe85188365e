#include "scanpath/core/errors.hpp"
#include "scanpath/features/editable_triangulation.hpp"
#include "scanpath/features/mesh_accuracy.hpp"
#include "scanpath/io/line_reader.hpp"
#include "scanpath/stages/path_triangulate.hpp"
#include "scanpath/stages/trim_boundary.hpp"
#include "scanpath/trim/boundary.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

#include "support/temp_file.hpp"
#include "unit/features/fixtures.hpp"

using namespace scanpath;
using namespace scanpath::features;
using namespace scanpath::trim;

namespace {

// Rows across a disk of radius 4 (paths along x, 0.6 apart, samples 0.25 apart) standing
// h above the plate; outside the disk ∞-points on the plate.
MeshData disk_mesh(double h) {
    auto paths = testing::raster_paths(17, -4.8, 0.6, -6, 6, 0.25, [&](double x, double y) {
        return std::hypot(x, y) <= 4 ? h : 0.0;
    });
    for (auto& p : paths)
        for (auto& q : p)
            q.inf = std::hypot(q.x, q.y) > 4;
    return testing::cdt_mesh(paths);
}

// The boundary error of m against the circle of radius R about the origin (the outline of
// disk_mesh and the frustum below), x–y, spacing 0.6.
BoundaryError disk_boundary_error(const MeshData& m, double R) {
    TruthCurve circle;
    circle.closed = true;
    for (int k = 0; k < 720; ++k)
        circle.pts.push_back({R * std::cos(k * M_PI / 360), R * std::sin(k * M_PI / 360), 0});
    auto inside = [&](double x, double y) { return std::hypot(x, y) <= R; };
    return boundary_error(m, {circle}, inside, 0.6, 0.02);
}

double signed_area(const MeshData& m, const std::vector<std::uint32_t>& loop) {
    double a = 0;
    for (std::size_t i = 0; i < loop.size(); ++i) {
        const auto &p = m.vertices[loop[i]], &q = m.vertices[loop[(i + 1) % loop.size()]];
        a += p.x * q.y - q.x * p.y;
    }
    return a / 2;
}

// 11 × 9 raster, spacing 1; points with 3 < x < 7 on rows 3..5 are ∞-points.
MeshData holed() {
    auto paths = testing::raster_paths(9, 0, 1, 0, 10, 1, [](double, double) { return 1.0; });
    for (int r = 3; r <= 5; ++r)
        for (auto& q : paths[static_cast<std::size_t>(r)])
            if (q.x > 3 && q.x < 7) {
                q.inf = true;
                q.z = 0;
            }
    return testing::cdt_mesh(paths);
}

} // namespace

TEST_CASE("classify_faces: triangles at ∞-points and ∞-edges go", "[features]") {
    const MeshData m = holed();
    const auto cls = classify_faces(m, true, 0);
    std::size_t removed = 0;
    for (std::size_t f = 0; f < cls.size(); ++f) {
        bool inf = false;
        for (auto v : m.faces[f])
            inf = inf || m.vertices[v].inf;
        REQUIRE((cls[f] != kKeep) == inf); // here every ∞-edge has ∞ ends
        removed += cls[f] != kKeep;
    }
    REQUIRE(removed > 0);
    // Length rule alone: raster diagonals are √2 long.
    const auto by_len = classify_faces(m, false, 1.2);
    for (auto c : by_len)
        REQUIRE(c == kLongEdge);
    for (auto c : classify_faces(m, false, 1.5))
        REQUIRE(c == kKeep);
}

TEST_CASE("trim: a hole gives an outer ccw loop and an inner cw loop", "[features]") {
    const MeshData m = holed();
    io::Json rep;
    TrimOptions plain;
    plain.half_way = false;
    const auto res = run_trim_boundary(m, plain, rep);
    const MeshData& t = res.mesh;
    for (const auto& v : t.vertices)
        REQUIRE_FALSE(v.inf);
    REQUIRE(t.vertices.size() == m.vertices.size() - 9);
    const auto loops = boundary_loops(t);
    REQUIRE(loops.size() == 2);
    int ccw = 0, cw = 0;
    for (const auto& l : loops)
        (signed_area(t, l) > 0 ? ccw : cw)++;
    REQUIRE(ccw == 1);
    REQUIRE(cw == 1);
    // The hole's loop runs through the surface points around the ∞ region: x in {3, 7} or
    // rows 2 and 6.
    std::size_t boundary_edges = 0;
    for (const auto& e : t.edges)
        boundary_edges += e.kind == EdgeKind::Boundary;
    REQUIRE(boundary_edges == loops[0].size() + loops[1].size());
    REQUIRE(res.boundary.size() == 2);
    REQUIRE(res.boundary[0].points.front().x == res.boundary[0].points.back().x);
    // Faces canonical: each starts at its smallest index, sorted.
    for (const auto& f : t.faces)
        REQUIRE((f[0] < f[1] && f[0] < f[2]));
    REQUIRE(std::is_sorted(t.faces.begin(), t.faces.end()));
}

TEST_CASE("boundary_loops: a vertex shared by two fans splits into two loops", "[features]") {
    MeshData m;
    for (auto [x, y] : {std::pair{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {2.0, 1.0}, {2.0, 2.0}}) {
        PathPoint p;
        p.x = x;
        p.y = y;
        m.vertices.push_back(p);
    }
    m.faces = {{0, 1, 2}, {2, 3, 4}};
    const auto loops = boundary_loops(m);
    REQUIRE(loops.size() == 2);
    REQUIRE(loops[0] == std::vector<std::uint32_t>{0, 1, 2});
    REQUIRE(loops[1] == std::vector<std::uint32_t>{2, 3, 4});
}

TEST_CASE("trim: --max-edge needs phi", "[features]") {
    MeshData m = holed();
    io::Json rep;
    TrimOptions opt;
    opt.max_edge = 2;
    REQUIRE_THROWS_AS(run_trim_boundary(m, opt, rep), InputError);
    m.header.set_stat("phi", 1.0);
    opt.use_inf = false;
    opt.max_edge = 1.2;
    const auto res = run_trim_boundary(m, opt, rep);
    REQUIRE(res.mesh.faces.empty());
}

TEST_CASE("write_mesh_format: OFF, OBJ and STL", "[features]") {
    MeshData m;
    for (auto [x, y] : {std::pair{0.0, 0.0}, {1.0, 0.0}, {0.0, 1.0}}) {
        PathPoint p;
        p.x = x;
        p.y = y;
        p.z = 0.5;
        m.vertices.push_back(p);
    }
    m.faces = {{0, 1, 2}};
    const std::string name = testing::temp_name("write_mesh_format");
    auto write = [&](MeshFormat f) {
        {
            io::Output out(name);
            write_mesh_format(out, m, f);
            out.commit();
        }
        std::ifstream in(name);
        std::stringstream ss;
        ss << in.rdbuf();
        std::remove(name.c_str());
        return ss.str();
    };
    const auto off = write(MeshFormat::Off);
    REQUIRE(off.rfind("OFF\n", 0) == 0);
    REQUIRE(off.find("3 1 0\n") != std::string::npos);
    REQUIRE(off.find("3 0 1 2\n") != std::string::npos);
    const auto obj = write(MeshFormat::Obj);
    REQUIRE(obj.find("v 1 0 0.5\n") != std::string::npos);
    REQUIRE(obj.find("f 1 2 3\n") != std::string::npos);
    const auto stl = write(MeshFormat::Stl);
    REQUIRE(stl.find("facet normal 0 0 1\n") != std::string::npos);
    REQUIRE(stl.find("endsolid") != std::string::npos);
    REQUIRE_THROWS_AS(parse_mesh_format("vrml"), UsageError);
}

TEST_CASE("fill_notches: the staircase around a disk is filled, nothing crosses the outside",
          "[features]") {
    const double R = 4;
    const MeshData m = disk_mesh(2.0);
    const auto cls = classify_faces(m, true, 0);
    const auto extra = fill_notches(m, cls, 2 * 0.6);
    REQUIRE_FALSE(extra.empty());
    for (const auto& f : extra) {
        for (auto v : f)
            REQUIRE_FALSE(m.vertices[v].inf);
        const auto &a = m.vertices[f[0]], &b = m.vertices[f[1]], &c = m.vertices[f[2]];
        REQUIRE((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x) > 0); // ccw
    }
    io::Json rep;
    TrimOptions with, without;
    with.half_way = without.half_way = false;
    without.fill = false;
    const auto a = run_trim_boundary(m, with, rep), b = run_trim_boundary(m, without, rep);
    REQUIRE(a.mesh.faces.size() == b.mesh.faces.size() + extra.size());
    // Still a valid height-field triangulation (manifold, ccw, one fan per vertex).
    REQUIRE_NOTHROW(EditableTriangulation(a.mesh));
    const auto ea = disk_boundary_error(a.mesh, R);
    const auto eb = disk_boundary_error(b.mesh, R);
    INFO("mean distance with fill " << ea.mean_distance << ", without " << eb.mean_distance);
    REQUIRE(ea.mean_distance < eb.mean_distance);
    REQUIRE(ea.outside_max <= 0.6);
}

namespace {

// Raster rows (spacing 0.64, points 0.22 apart, noise 0.025 in x and y) over a ring with
// vertical walls: outer radius 8, inner 4 (the hole), height 2 on the ring. Each wall crossing
// gets a stack of points down the wall (x-y almost equal, z from 2 to 0.1), as a touch probe
// sampling by arc length records them (noise makes such a path cross itself). Points off the
// ring are ∞-points on the plate; path-triangulate keeps only the end points of each ∞-run.
MeshData noisy_ring(std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    auto u01 = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
    auto noise = [&] { return 0.025 * (u01() + u01() + u01() - 1.5) * 2; };
    const double R = 8, r = 4;
    std::vector<Path> paths;
    for (int row = 0; row < 30; ++row) {
        const double y = -9.3 + 0.64 * row;
        std::vector<std::pair<double, double>> xz; // true x, z
        for (double x = -10; x <= 10; x += 0.22) {
            const double d = std::hypot(x, y);
            xz.emplace_back(x, d >= r && d <= R ? 2.0 : 0.0);
        }
        for (double rad : {r, R}) {
            if (std::fabs(y) >= rad)
                continue;
            const double xw = std::sqrt(rad * rad - y * y);
            for (double s : {-xw, xw})
                for (int k = 0; k < 6; ++k)
                    xz.emplace_back(s, 0.1 + 0.3 * k);
        }
        // along the row: by x, then down/up the wall so the path climbs the wall in order
        std::sort(xz.begin(), xz.end(), [&](const auto& a, const auto& b) {
            if (a.first != b.first)
                return a.first < b.first;
            // entering the ring (coming from the plate on the left): climbing, z ascending
            const double d = std::hypot(a.first - 0.1, y);
            const bool climbing = d < r || d > R;
            return climbing ? a.second < b.second : a.second > b.second;
        });
        std::vector<PathPoint> p;
        for (const auto& [x, z] : xz) {
            PathPoint q;
            q.x = x + noise();
            q.y = y + noise();
            q.z = z + noise();
            q.inf = z == 0.0;
            p.push_back(q);
        }
        Path path;
        path.points = std::move(p);
        paths.push_back(std::move(path));
    }
    // path-triangulate itself: crossings get Steiner points, ∞-runs keep their end points
    return path_triangulate_mesh(paths, StreamHeader{}, PathTriangulateOptions{}, nullptr);
}

// Largest distance into the hole (radius 4) of a kept face's sample points.
double into_hole(const MeshData& m, const std::vector<std::uint8_t>& cls) {
    double worst = 0;
    for (std::size_t f = 0; f < m.faces.size(); ++f) {
        if (cls[f] != kKeep)
            continue;
        const auto &a = m.vertices[m.faces[f][0]], &b = m.vertices[m.faces[f][1]],
                   &c = m.vertices[m.faces[f][2]];
        for (int i = 0; i <= 10; ++i)
            for (int j = 0; i + j <= 10; ++j) {
                const double s = i / 10.0, t = j / 10.0;
                const double x = a.x + s * (b.x - a.x) + t * (c.x - a.x);
                const double y = a.y + s * (b.y - a.y) + t * (c.y - a.y);
                worst = std::max(worst, 4 - std::hypot(x, y));
            }
    }
    return worst;
}

} // namespace

TEST_CASE("peel_bridges: slivers across a hole's single ∞-edges go, the ring stays", "[features]") {
    const double S = 0.64;
    int bridged = 0;
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
        const MeshData m = noisy_ring(seed);
        auto cls = classify_faces(m, true, 0);
        const double before = into_hole(m, cls);
        bridged += before > S;
        std::size_t kept_before = 0;
        for (auto c : cls)
            kept_before += c == kKeep;
        const auto peeled = peel_bridges(m, cls, 4 * S);
        const double after = into_hole(m, cls);
        INFO("seed " << seed << ": into the hole " << before << " -> " << after << ", peeled "
                     << peeled << " of " << kept_before);
        REQUIRE(after < S);
        REQUIRE(peeled * 100 < kept_before); // slivers only, not the ring
        // the fixpoint: peeling again removes nothing
        REQUIRE(peel_bridges(m, cls, 4 * S) == 0);
    }
    INFO("seeds whose ∞ rule alone leaves a face across the hole: " << bridged);
    REQUIRE(bridged > 0); // the failure the rule is for occurs here
}

TEST_CASE("split_half_way: the boundary moves half-way to the ∞-points, still a triangulation",
          "[features]") {
    const double R = 4;
    const MeshData m = disk_mesh(2.0);
    auto cls = classify_faces(m, true, 0);
    std::uint64_t split = 0;
    const MeshData r = split_half_way(m, cls, 2 * 0.6, &split);
    REQUIRE(split > 0);
    REQUIRE(cls.size() == r.faces.size());
    REQUIRE(r.vertices.size() > m.vertices.size());
    for (std::size_t v = m.vertices.size(); v < r.vertices.size(); ++v) {
        REQUIRE(r.vertices[v].steiner);
        REQUIRE_FALSE(r.vertices[v].inf);
        REQUIRE(r.vertices[v].z == 1.0); // half-way between the disk (2) and the plate (0)
    }
    for (const auto& f : r.faces) {
        const auto &a = r.vertices[f[0]], &b = r.vertices[f[1]], &c = r.vertices[f[2]];
        REQUIRE((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x) > 0); // ccw
    }
    io::Json rep;
    TrimOptions with, without, steep;
    with.fill = without.fill = steep.fill = false;
    with.half_way_slope = 0; // split at any slope (this disk is a vertical step)
    without.half_way = false;
    const auto a = run_trim_boundary(m, with, rep), b = run_trim_boundary(m, without, rep);
    // the default slope limit (3) leaves the faces of a steep wall whole: Alberts' boundary
    const auto c = run_trim_boundary(m, steep, rep);
    REQUIRE(c.mesh.vertices.size() == b.mesh.vertices.size());
    REQUIRE(c.mesh.faces == b.mesh.faces);
    REQUIRE_NOTHROW(EditableTriangulation(a.mesh));
    const auto ea = disk_boundary_error(a.mesh, R);
    const auto eb = disk_boundary_error(b.mesh, R);
    INFO("mean distance half-way " << ea.mean_distance << ", plain " << eb.mean_distance);
    REQUIRE(ea.mean_distance < 0.8 * eb.mean_distance);
    REQUIRE(ea.outside_max <= 0.6);
}

TEST_CASE("split_half_way: gentle surface-to-plate steps are split by default, steep ones not",
          "[features]") {
    for (double h : {0.2, 2.0}) {
        const MeshData m = disk_mesh(h);
        auto cls = classify_faces(m, true, 0);
        std::uint64_t split = 0;
        split_half_way(m, cls, 2 * 0.6, &split, 3.0);
        INFO("height " << h << ": " << split << " faces split");
        // steps of 0.2 over >= 0.25 (slope <= 0.8) are split; steps of 2 (slope >= 3.3) are not
        CHECK((h < 1 ? split > 0 : split == 0));
    }
}

TEST_CASE("split_half_way with FootSplit: the boundary moves to where a descending wall "
          "reaches the plate; a point at the foot is left alone",
          "[features]") {
    // a cone frustum: flat top r <= 3, a wall descending with slope 1 to the plate at r = 4
    // (the true outline), ∞ where z = 0; raster spacing 0.25 along the paths, 0.6 across
    const double R = 4;
    auto paths = testing::raster_paths(17, -4.8, 0.6, -6, 6, 0.25, [&](double x, double y) {
        return std::clamp(R - std::hypot(x, y), 0.0, 1.0);
    });
    for (auto& p : paths)
        for (auto& q : p)
            q.inf = !(q.z > 0);
    const MeshData m = testing::cdt_mesh(paths);
    auto error_of = [&](const FootSplit& fs) {
        auto cls = classify_faces(m, true, 0);
        std::uint64_t split = 0;
        const MeshData r = split_half_way(m, cls, 2 * 0.6, &split, 3.0, fs);
        for (const auto& f : r.faces) {
            const auto &a = r.vertices[f[0]], &b = r.vertices[f[1]], &c = r.vertices[f[2]];
            REQUIRE((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x) > 0); // ccw
        }
        for (std::size_t v = m.vertices.size(); v < r.vertices.size(); ++v) {
            const auto& q = r.vertices[v];
            REQUIRE(q.steiner);
            REQUIRE(q.z >= 0);
            REQUIRE(q.z <= 1);
        }
        const MeshData kept = keep_faces(r, cls);
        return disk_boundary_error(kept, R).mean_distance;
    };
    FootSplit foot;
    foot.enabled = true;
    const double e_half = error_of(FootSplit{}), e_foot = error_of(foot);
    INFO("mean boundary distance: half-way " << e_half << ", foot " << e_foot);
    CHECK(e_foot < 0.8 * e_half);
    // every point exactly at the foot (height 0 above its ∞ neighbour): nothing is split
    auto flat = testing::raster_paths(9, 0, 1, 0, 10, 1, [](double, double) { return 0.0; });
    for (int r = 3; r <= 5; ++r)
        for (auto& q : flat[static_cast<std::size_t>(r)])
            q.inf = q.x > 3 && q.x < 7;
    const MeshData fm = testing::cdt_mesh(flat);
    auto cls = classify_faces(fm, true, 0);
    std::uint64_t split = 0;
    split_half_way(fm, cls, 2, &split, 3.0, foot);
    CHECK(split == 0);
}
