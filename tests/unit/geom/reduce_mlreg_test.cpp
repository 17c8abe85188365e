#include "scanpath/geom/reduce_mlreg.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numeric>
#include <vector>

using scanpath::PathPoint;
using namespace scanpath::geom;

namespace {

PathPoint P(double x, double y, double z) {
    PathPoint p;
    p.x = x;
    p.y = y;
    p.z = z;
    return p;
}

std::vector<PathPoint> grid(int n, double (*h)(double, double)) {
    std::vector<PathPoint> v;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const double x = i * 0.5, y = j * 0.5;
            v.push_back(P(x, y, h(x, y)));
        }
    return v;
}

} // namespace

TEST_CASE("fit_plane: exact plane, collinear x-y, constant z", "[geom][reduce]") {
    auto pts = grid(5, [](double x, double y) { return 1 + 0.5 * x - 0.25 * y; });
    std::vector<std::size_t> idx(pts.size());
    std::iota(idx.begin(), idx.end(), 0);
    auto f = fit_plane(pts, idx.data(), idx.size(), 0);
    CHECK(f.bx == Approx(0.5));
    CHECK(f.by == Approx(-0.25));
    CHECK(f.r == Approx(1));
    CHECK(f.sse == Approx(0).margin(1e-12));

    std::vector<PathPoint> line; // x-y collinear: regression along the line
    for (int i = 0; i < 10; ++i)
        line.push_back(P(i, 2 * i, 0.1 * i * i));
    std::vector<std::size_t> li(line.size());
    std::iota(li.begin(), li.end(), 0);
    auto g = fit_plane(line, li.data(), li.size(), 0);
    CHECK(std::isfinite(g.bx));
    CHECK(g.r > 0.9);
    CHECK(g.r < 1);

    std::vector<PathPoint> flat = {P(0, 0, 2), P(1, 0, 2), P(0, 1, 2)};
    std::vector<std::size_t> fi = {0, 1, 2};
    CHECK(fit_plane(flat, fi.data(), 3, 0).r == 1); // SST = 0
}

TEST_CASE("reduce_mlreg: a plane gives one centroid", "[geom][reduce]") {
    auto pts = grid(20, [](double x, double y) { return 3 + 0.1 * x + 0.2 * y; });
    MlregStats st;
    auto cells = reduce_mlreg(pts, {}, 0, 0.001, 0, &st);
    REQUIRE(cells.size() == 1);
    CHECK(cells[0].count == pts.size());
    CHECK(cells[0].centroid.x == Approx(4.75));
    CHECK(cells[0].centroid.z == Approx(3 + 0.1 * 4.75 + 0.2 * 4.75));
    CHECK(cells[0].max_residual < 1e-9);
    CHECK(st.squares == 1);
}

TEST_CASE("reduce_mlreg: a roof subdivides; smaller gamma, more points", "[geom][reduce]") {
    auto roof = grid(40, [](double x, double) { return 5 - std::fabs(x - 7.3); });
    CHECK(reduce_mlreg(roof, {}, 0, 0.05, 0).size() > 4);
    auto pts = grid(40, [](double x, double y) {
        return std::sqrt(900 - (x - 10) * (x - 10) - (y - 10) * (y - 10)); // a dome
    });
    const auto coarse = reduce_mlreg(pts, {}, 0, 0.05, 0);
    const auto fine = reduce_mlreg(pts, {}, 0, 0.0001, 0);
    CHECK(coarse.size() > 1);
    CHECK(fine.size() > coarse.size());
    std::size_t total = 0;
    for (const auto& c : fine)
        total += c.count;
    CHECK(total == pts.size()); // every point in exactly one square
}

TEST_CASE("reduce_mlreg: coincident x-y points stop the recursion", "[geom][reduce]") {
    std::vector<PathPoint> pts;
    for (int i = 0; i < 50; ++i)
        pts.push_back(P(1, 1, i * 0.1)); // a vertical column: never a plane
    pts.push_back(P(2, 2, 0));
    const auto cells = reduce_mlreg(pts, {}, 0, 0.001, 0);
    REQUIRE(!cells.empty());
    std::size_t total = 0;
    for (const auto& c : cells)
        total += c.count;
    CHECK(total == pts.size());
}

TEST_CASE("reduce_mlreg: extras are averaged, noise floor merges noise", "[geom][reduce]") {
    std::vector<PathPoint> pts;
    std::vector<double> extra;
    for (int i = 0; i < 16; ++i)
        for (int j = 0; j < 16; ++j) {
            pts.push_back(P(i, j, ((i * 31 + j * 17) % 7) * 1e-4));
            extra.push_back(i + j);
        }
    const auto noisy = reduce_mlreg(pts, extra, 1, 0.01, 0);
    CHECK(noisy.size() > 4);
    const auto floor = reduce_mlreg(pts, extra, 1, 0.01, 0.001);
    REQUIRE(floor.size() == 1);
    CHECK(floor[0].extra.at(0) == Approx(15));
}
