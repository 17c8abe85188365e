// aabb_cgal: our triangle tree (mesh::TriangleTree, closest_point_on_triangle) next to CGAL's
// AABB_tree on the same mesh and the same queries, for the benchmark (scripts/bench.d/aabb.sh).
//
//   aabb_cgal MESH ours|cgal [QUERIES]
//
// Reads MESH (our PLY or any format read_mesh_any reads), builds one tree (ours: the linear
// BVH of aabb_tree.hpp; cgal: AABB_tree of Triangle_3 primitives over Simple_cartesian<double>,
// with accelerate_distance_queries, CGAL's recommended setup for many distance queries), and
// asks QUERIES (default 200000) nearest-point queries: every k-th vertex lifted off the surface
// by a fixed, deterministic offset of up to about one mean edge length. Prints one line: faces,
// queries, seconds to build, seconds for the queries, the sum of the distances (the two trees
// must agree to rounding) and the largest distance. Peak memory comes from /usr/bin/time.
#include "scanpath/mesh/aabb_tree.hpp"
#include "scanpath/mesh/openmesh_io.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

using K = CGAL::Simple_cartesian<double>;
using Triangles = std::vector<K::Triangle_3>;
using Primitive = CGAL::AABB_triangle_primitive<K, Triangles::const_iterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Mean edge length of the first faces (the offset scale of the queries).
double mean_edge(const scanpath::MeshData& m) {
    double sum = 0;
    std::size_t n = 0;
    for (std::size_t f = 0; f < m.faces.size() && f < 10000; ++f)
        for (int k = 0; k < 3; ++k) {
            const auto& a = m.vertices[m.faces[f][k]];
            const auto& b = m.vertices[m.faces[f][(k + 1) % 3]];
            sum += std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) +
                             (a.z - b.z) * (a.z - b.z));
            ++n;
        }
    return n ? sum / static_cast<double>(n) : 1.0;
}

// Every k-th vertex, moved by (s·sin i, s·cos 1.3i, s·(0.5 + 0.5 sin 0.7i)) with s = mean edge.
std::vector<scanpath::mesh::V3> make_queries(const scanpath::MeshData& m, std::size_t count) {
    std::vector<scanpath::mesh::V3> q;
    if (m.vertices.empty() || count == 0)
        return q;
    const double s = mean_edge(m);
    const std::size_t step = std::max<std::size_t>(1, m.vertices.size() / count);
    for (std::size_t i = 0; i < m.vertices.size() && q.size() < count; i += step) {
        const auto& v = m.vertices[i];
        const double t = static_cast<double>(i);
        q.push_back({v.x + s * std::sin(t), v.y + s * std::cos(1.3 * t),
                     v.z + s * (0.5 + 0.5 * std::sin(0.7 * t))});
    }
    return q;
}

struct Sums {
    double sum = 0, max = 0;
    void add(double d2) {
        const double d = std::sqrt(d2);
        sum += d;
        max = std::max(max, d);
    }
};

Sums run_ours(const scanpath::MeshData& m, const std::vector<scanpath::mesh::V3>& q, double& build,
              double& query) {
    auto t0 = std::chrono::steady_clock::now();
    std::vector<scanpath::mesh::V3> pts;
    pts.reserve(m.vertices.size());
    for (const auto& v : m.vertices)
        pts.push_back({v.x, v.y, v.z});
    const scanpath::mesh::TriangleTree tree(std::move(pts), m.faces);
    build = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    Sums s;
    for (const auto& p : q)
        s.add(tree.nearest(p).dist2);
    query = seconds_since(t0);
    return s;
}

Sums run_cgal(const scanpath::MeshData& m, const std::vector<scanpath::mesh::V3>& q, double& build,
              double& query) {
    auto t0 = std::chrono::steady_clock::now();
    Triangles tris;
    tris.reserve(m.faces.size());
    for (const auto& f : m.faces) {
        const auto &a = m.vertices[f[0]], &b = m.vertices[f[1]], &c = m.vertices[f[2]];
        tris.emplace_back(K::Point_3(a.x, a.y, a.z), K::Point_3(b.x, b.y, b.z),
                          K::Point_3(c.x, c.y, c.z));
    }
    Tree tree(tris.cbegin(), tris.cend());
    tree.build();
    tree.accelerate_distance_queries();
    build = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    Sums s;
    for (const auto& p : q)
        s.add(CGAL::to_double(tree.squared_distance(K::Point_3(p.x, p.y, p.z))));
    query = seconds_since(t0);
    return s;
}

} // namespace

int main(int argc, char** argv) {
    if (argc < 3 || (std::strcmp(argv[2], "ours") != 0 && std::strcmp(argv[2], "cgal") != 0)) {
        std::fprintf(stderr, "usage: aabb_cgal MESH ours|cgal [QUERIES]\n");
        return 2;
    }
    try {
        const scanpath::MeshData m = scanpath::mesh::read_mesh_any(argv[1]);
        const std::size_t count = argc > 3 ? std::strtoul(argv[3], nullptr, 10) : 200000;
        const auto q = make_queries(m, count);
        double build = 0, query = 0;
        const bool ours = std::strcmp(argv[2], "ours") == 0;
        const Sums s = ours ? run_ours(m, q, build, query) : run_cgal(m, q, build, query);
        std::printf("%s: %zu faces, %zu queries, build %.3f s, queries %.3f s (%.2f us each), "
                    "sum of distances %.9g, max %.9g\n",
                    argv[2], m.faces.size(), q.size(), build, query,
                    q.empty() ? 0.0 : 1e6 * query / static_cast<double>(q.size()), s.sum, s.max);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "aabb_cgal: %s\n", e.what());
        return 1;
    }
    return 0;
}
