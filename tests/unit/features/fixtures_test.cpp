#include <catch2/catch.hpp>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <algorithm>
#include <cmath>
#include <map>

#include "fixtures.hpp"

namespace scanpath::testing {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;
} // namespace

MeshData cdt_mesh(const std::vector<std::vector<PathPoint>>& paths) {
    MeshData m;
    m.header.kind = "mesh";
    CDT cdt;
    std::vector<CDT::Vertex_handle> vh;
    for (const auto& p : paths) {
        for (std::size_t i = 0; i < p.size(); ++i) {
            auto v = cdt.insert(K::Point_2(p[i].x, p[i].y));
            v->info() = static_cast<std::uint32_t>(m.vertices.size());
            vh.push_back(v);
            m.vertices.push_back(p[i]);
        }
    }
    std::size_t base = 0;
    for (const auto& p : paths) {
        for (std::size_t i = 0; i + 1 < p.size(); ++i) {
            cdt.insert_constraint(vh[base + i], vh[base + i + 1]);
            MeshEdge e;
            e.a = static_cast<std::uint32_t>(std::min(base + i, base + i + 1));
            e.b = static_cast<std::uint32_t>(std::max(base + i, base + i + 1));
            e.kind = (p[i].inf || p[i + 1].inf) ? EdgeKind::Inf : EdgeKind::Path;
            m.edges.push_back(e);
        }
        base += p.size();
    }
    for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
        std::array<std::uint32_t, 3> t{f->vertex(0)->info(), f->vertex(1)->info(),
                                       f->vertex(2)->info()};
        const auto k = static_cast<std::size_t>(std::min_element(t.begin(), t.end()) - t.begin());
        m.faces.push_back({t[k], t[(k + 1) % 3], t[(k + 2) % 3]});
    }
    std::sort(m.faces.begin(), m.faces.end());
    std::sort(m.edges.begin(), m.edges.end(), [](const MeshEdge& x, const MeshEdge& y) {
        return std::make_pair(x.a, x.b) < std::make_pair(y.a, y.b);
    });
    return m;
}

std::vector<std::vector<PathPoint>>
raster_paths(int rows, double y0, double dy, double x0, double x1, double dx,
             const std::function<double(double, double)>& height,
             const std::function<std::vector<double>(int)>& extra) {
    std::vector<std::vector<PathPoint>> out;
    for (int r = 0; r < rows; ++r) {
        const double y = y0 + r * dy;
        std::vector<double> xs;
        for (int k = 0;; ++k) {
            const double x = x0 + k * dx;
            if (x > x1 + 1e-12)
                break;
            xs.push_back(x);
        }
        if (extra)
            for (double x : extra(r))
                xs.push_back(x);
        std::sort(xs.begin(), xs.end());
        xs.erase(std::unique(xs.begin(), xs.end(),
                             [](double a, double b) { return std::fabs(a - b) < 1e-9; }),
                 xs.end());
        std::vector<PathPoint> p;
        for (double x : xs) {
            PathPoint q;
            q.x = x;
            q.y = y;
            q.z = height(x, y);
            p.push_back(q);
        }
        out.push_back(p);
    }
    return out;
}

} // namespace scanpath::testing

using namespace scanpath;

TEST_CASE("cdt_mesh: raster paths give a triangulation with tagged path edges", "[features]") {
    auto paths = testing::raster_paths(3, 0, 1, 0, 2, 0.5, [](double, double) { return 0.0; });
    const MeshData m = testing::cdt_mesh(paths);
    REQUIRE(m.vertices.size() == 15);
    REQUIRE(m.faces.size() == 16); // 2n - 2 - h = 30 - 2 - 12
    REQUIRE(m.edges.size() == 12);
}
