#include "scanpath/stages/mesh_info.hpp"

#include <catch2/catch.hpp>

#include "mesh_test_util.hpp"

using namespace scanpath;

TEST_CASE("compute_mesh_info: counts, tags, boundary", "[mesh]") {
    auto m = testing::grid_mesh(3, 3.0, [](double x, double) { return x > 1.5 ? 1.0 : 0.0; });
    m.edges.push_back({0, 1, EdgeKind::Path});
    m.edges.push_back({1, 2, EdgeKind::Path});
    m.edges.push_back({5, 6, EdgeKind::Feature});
    m.edges.push_back({0, 15, EdgeKind::Feature}); // not a face edge
    m.vertices[5].feature = FeatureKind::Upper;
    m.vertices[0].inf = true;
    const auto r = compute_mesh_info(m);
    CHECK(r.vertices == 16);
    CHECK(r.faces == 18);
    CHECK(r.edges == 33);
    CHECK(r.edges_path == 2);
    CHECK(r.edges_feature == 1);
    CHECK(r.tagged_not_in_faces == 1);
    CHECK(r.edges_other == 30);
    CHECK(r.inf_vertices == 1);
    CHECK(r.feature_upper == 1);
    CHECK(r.boundary_loops == 1);
    CHECK(r.boundary_edges == 12);
    CHECK(r.tac.interior_vertices == 4);
    CHECK(r.euler == 1);
    const auto text = mesh_info_text(r);
    CHECK(text.find("faces: 18\n") != std::string::npos);
    const auto json = mesh_info_json(r).dump();
    CHECK(json.find("\"interior_vertices\": 4") != std::string::npos);
}

TEST_CASE("compute_mesh_info: TAC equals the sum of star_curvature over interior vertices",
          "[mesh]") {
    auto m = testing::grid_mesh(5, 5.0, [](double x, double y) {
        return 0.3 * std::sin(1.3 * x) * std::cos(0.9 * y) + (x + y > 5 ? 0.4 : 0.0);
    });
    const auto r = compute_mesh_info(m);
    // Recompute by the SPEC formula vertex by vertex.
    const auto et = mesh::build_edge_table(m);
    const auto interior = mesh::interior_vertices(m, et);
    double total = 0;
    std::size_t n = 0;
    for (std::uint32_t v = 0; v < m.vertices.size(); ++v) {
        if (!interior[v])
            continue;
        ++n;
        double angle = 0;
        std::vector<mesh::V3> ring;
        for (const auto& f : m.faces)
            for (int k = 0; k < 3; ++k)
                if (f[static_cast<std::size_t>(k)] == v) {
                    const auto b = f[static_cast<std::size_t>((k + 1) % 3)];
                    const auto c = f[static_cast<std::size_t>((k + 2) % 3)];
                    angle += mesh::angle_between(mesh::v3(m.vertices[b]) - mesh::v3(m.vertices[v]),
                                                 mesh::v3(m.vertices[c]) - mesh::v3(m.vertices[v]));
                    ring.push_back(mesh::v3(m.vertices[b]));
                }
        total += mesh::star_curvature(mesh::v3(m.vertices[v]), ring, angle).tac;
    }
    CHECK(n == 16);
    CHECK(r.tac.interior_vertices == 16);
    CHECK(r.tac.total == Approx(total).epsilon(1e-12));
    CHECK(r.tac.total > 0);
}
