#include "scanpath/mesh/segment_eval.hpp"

#include <catch2/catch.hpp>

using namespace scanpath;

namespace {

// A 4 × 2 strip of unit squares in the x-z plane (z 0..2), split along z = 1: faces below
// are lower (2), above upper (1).
MeshData strip(std::vector<std::uint8_t>& truth) {
    MeshData m;
    for (int j = 0; j <= 2; ++j)
        for (int i = 0; i <= 4; ++i) {
            PathPoint p;
            p.x = i;
            p.z = j;
            m.vertices.push_back(p);
        }
    auto id = [](int i, int j) { return static_cast<std::uint32_t>(j * 5 + i); };
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 4; ++i) {
            m.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
            m.faces.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
            truth.push_back(j == 1 ? 1 : 2);
            truth.push_back(j == 1 ? 1 : 2);
        }
    return m;
}

} // namespace

TEST_CASE("evaluate_segmentation: right, wrong and near the interface", "[mesh][segment]") {
    std::vector<std::uint8_t> truth;
    const MeshData m = strip(truth);
    const std::vector<std::array<double, 3>> iface{{0, 0, 1}, {4, 0, 1}};
    SECTION("all right, path on the interface") {
        const auto r = mesh::evaluate_segmentation(m, truth, truth, iface, iface, 0.5, 1);
        CHECK(r.right_fraction() == Approx(1));
        CHECK(r.area == Approx(8));
        CHECK(r.path_deviation == Approx(0).margin(1e-12));
        // centroids at z = 1/3, 2/3 (below) and 4/3, 5/3: those at 2/3 and 4/3 are near
        CHECK(r.near_faces == 8);
        CHECK(r.near_right_fraction() == Approx(1));
    }
    SECTION("one column swapped, a path 0.25 off") {
        auto part = truth;
        std::swap(part[0], part[8]); // x in [0, 1]: lower face 0 and upper face 8 swapped
        std::swap(part[1], part[9]);
        const std::vector<std::array<double, 3>> path{{0, 0, 1.25}, {4, 0, 1.25}};
        const auto r = mesh::evaluate_segmentation(m, part, truth, path, iface, 0.5, 0.5);
        CHECK(r.right_fraction() == Approx(6.0 / 8.0));
        CHECK(r.path_deviation == Approx(0.25));
        CHECK(r.path_deviation_edges == Approx(0.5));
        CHECK(r.near_right_fraction() < 1);
    }
    SECTION("faces without truth are left out") {
        auto t = truth;
        t[0] = 0;
        auto part = truth;
        part[0] = 1; // wrong, but not counted
        const auto r = mesh::evaluate_segmentation(m, part, t, iface, iface, 0.5, 1);
        CHECK(r.faces == 15);
        CHECK(r.right_fraction() == Approx(1));
    }
}

TEST_CASE("best_plane_cut: the plane between the parts", "[mesh][segment]") {
    std::vector<std::uint8_t> truth;
    const MeshData m = strip(truth);
    const std::vector<std::array<double, 3>> iface{{0, 0, 1}, {4, 0, 1}};
    const auto p = mesh::best_plane_cut(m, truth, {0, 0, 2}, iface, 0.5, 1);
    CHECK(p.height == Approx(1)); // between the centroid rows at 2/3 and 4/3
    CHECK(p.ev.right_fraction() == Approx(1));
    // Upside down: the best plane can only get half right.
    const auto q = mesh::best_plane_cut(m, truth, {0, 0, -1}, iface, 0.5, 1);
    CHECK(q.ev.right_fraction() == Approx(0.5));
}
