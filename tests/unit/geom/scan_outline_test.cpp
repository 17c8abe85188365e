#include "scanpath/geom/scan_outline.hpp"

#include <catch2/catch.hpp>

using namespace scanpath;
using P3 = std::array<double, 3>;

TEST_CASE("mark_outline: path ends get a virtual ∞-point one spacing out", "[geom]") {
    std::vector<P3> pts;
    for (int i = 0; i < 10; ++i)
        pts.push_back({1.0 * i, 0, 0.01 * i});
    std::vector<std::uint8_t> inf(pts.size(), 0);
    const auto m = geom::mark_outline(pts, {0}, inf, 1.0, 0.001);
    REQUIRE(m.points.size() == 2);
    CHECK((m.points[0].at == 0 && m.points[0].before));
    CHECK(m.points[0].p == P3{-1, 0, 0});
    CHECK((m.points[1].at == 9 && !m.points[1].before));
    CHECK(m.points[1].p[0] == Approx(10));
    CHECK(m.points[1].p[2] == pts[9][2]);
    CHECK(m.jumps + m.gaps + m.isolated == 0);
    CHECK(m.ends == 2);
}

TEST_CASE("mark_outline: a depth jump cuts the path, a mixed pixel becomes ∞", "[geom]") {
    // near surface at h = 20 (points 0..4), a mixed pixel at h = 10 (5), far surface h = 0
    // (6..9); steps of 1, so each jump is steeper than 80° (10 > tan 80° = 5.67)
    std::vector<P3> pts;
    for (int i = 0; i < 10; ++i)
        pts.push_back({1.0 * i, 0, i < 5 ? 20.0 : i == 5 ? 10.0 : 0.0});
    std::vector<std::uint8_t> inf(pts.size(), 0);
    const auto m = geom::mark_outline(pts, {0}, inf, 1.0, 0.01);
    CHECK(m.jumps == 2);
    CHECK(m.isolated == 1);
    CHECK(inf[5] == 1);
    // start, after 4 (towards the jump past the mixed pixel), before 6, end
    REQUIRE(m.points.size() == 4);
    CHECK((m.points[1].at == 4 && !m.points[1].before));
    CHECK(m.points[1].p[0] == Approx(4 + 2.0 / 3)); // a third of the cut 4 -> 6
    CHECK(m.points[1].p[2] == 20.0);
    CHECK((m.points[2].at == 6 && m.points[2].before));
    CHECK(m.points[2].p[0] == Approx(6 - 2.0 / 3));
    CHECK(m.points[2].p[2] == 0.0);
}

TEST_CASE("mark_outline: slopes below the limit and noise are no jumps; gaps are", "[geom]") {
    // a 70° slope (tan 70° = 2.75 < tan 80°), steps of 1, noise-sized wiggles, then a gap of 6
    std::vector<P3> pts;
    for (int i = 0; i < 8; ++i)
        pts.push_back({1.0 * i, 0, 2.75 * i + (i % 2 ? 0.005 : 0)});
    for (int i = 0; i < 5; ++i)
        pts.push_back({13.0 + i, 0, 30});
    std::vector<std::uint8_t> inf(pts.size(), 0);
    const auto m = geom::mark_outline(pts, {0}, inf, 1.0, 0.01);
    CHECK(m.jumps == 0);
    CHECK(m.gaps == 1);
    CHECK(m.points.size() == 4);
    CHECK(m.points[1].p[0] == Approx(8)); // one spacing beyond point 7 (gap 6: a third is 2)
    bool jump = true;
    CHECK(!geom::is_outline_cut(pts[0], pts[1], 1.0, 0.01, {}, &jump));
    CHECK(!jump);
}

TEST_CASE("mark_outline: paths are separate, one-point paths become ∞", "[geom]") {
    std::vector<P3> pts{{0, 0, 0}, {1, 0, 0}, {5, 5, 0}, {0, 1, 0}, {1, 1, 0}};
    std::vector<std::uint8_t> inf(pts.size(), 0);
    const auto m = geom::mark_outline(pts, {0, 2, 3}, inf, 1.0, 0.01);
    CHECK(inf == std::vector<std::uint8_t>{0, 0, 1, 0, 0});
    CHECK(m.points.size() == 4);
    CHECK(m.ends == 6);
}

TEST_CASE("mark_outline: an outlier between two returns of one surface leaves no cut", "[geom]") {
    // ground at h = 0 with one canopy return at h = 30 in between (a LiDAR first return)
    std::vector<P3> pts;
    for (int i = 0; i < 9; ++i)
        pts.push_back({1.0 * i, 0, i == 4 ? 30.0 : 0.0});
    std::vector<std::uint8_t> inf(pts.size(), 0);
    const auto m = geom::mark_outline(pts, {0}, inf, 1.0, 0.01);
    CHECK(inf[4] == 1);
    CHECK(m.isolated == 1);
    CHECK(m.points.size() == 2); // the path's two ends only
}

TEST_CASE("mark_outline: a path end covered by another path's returns gets no virtual point",
          "[geom]") {
    // two collinear paths on one surface, the second starting one spacing after the first
    std::vector<P3> pts;
    for (int i = 0; i < 10; ++i)
        pts.push_back({1.0 * i, 0, 0});
    const auto m = [&] {
        std::vector<std::uint8_t> inf(pts.size(), 0);
        return geom::mark_outline(pts, {0, 5}, inf, 1.0, 0.01);
    }();
    CHECK(m.covered == 2); // after 4 (point 5 is there) and before 5 (point 4)
    CHECK(m.points.size() == 2);
}

TEST_CASE("mark_outline: with jump_local, a grazing surface is no jump, an occlusion is",
          "[geom]") {
    // a face-on part (h = 0), then a surface at 84° (tan = 9.5) going away, then an occlusion
    // down to a far, face-on surface
    std::vector<P3> pts;
    for (int i = 0; i < 5; ++i)
        pts.push_back({1.0 * i, 0, 0});
    for (int i = 1; i <= 5; ++i)
        pts.push_back({4.0 + i, 0, -9.5 * i});
    for (int i = 1; i <= 5; ++i)
        pts.push_back({9.0 + i, 0, -200});
    geom::OutlineOptions opt;
    opt.jump_local = 3;
    std::vector<std::uint8_t> inf(pts.size(), 0);
    const auto m = geom::mark_outline(pts, {0}, inf, 1.0, 0.01, opt);
    // the step down to h = -200, and at most the grazing step just before it (its far side's
    // three steps hold the jump and the flat far surface)
    CHECK(m.jumps >= 1);
    CHECK(m.jumps <= 2);
    bool before_far = false;
    for (const auto& v : m.points)
        before_far = before_far || (v.at == 10 && v.before);
    CHECK(before_far);
    std::vector<std::uint8_t> inf0(pts.size(), 0);
    CHECK(geom::mark_outline(pts, {0}, inf0, 1.0, 0.01).jumps == 6); // without: every step
}
