// cgal_cdt: the CGAL peer of path-triangulate for the benchmark (scripts/bench.d/tri.sh).
//
//   cgal_cdt [FILE|-] [--dt]
//
// Reads the same path stream text with the same reader (io::PathReader), applies the same
// ∞ rule (a run of inf points keeps its first and last point), and builds CGAL's
// Constrained_Delaunay_triangulation_2 (Epick, Exact_predicates_tag: crossing constraints get
// approximate intersection points) with every path edge as a constraint, inserted by
// insert_constraints(points, index pairs) — CGAL's fastest bulk route (spatial sort).
// --dt: plain Delaunay_triangulation_2 of the same points (no constraints), for reference.
// Prints one line: vertices, finite faces, constrained edges, seconds read / build.
#include "scanpath/io/line_reader.hpp"
#include "scanpath/io/path_stream.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_2;
using Tds = CGAL::Triangulation_data_structure_2<CGAL::Triangulation_vertex_base_2<K>,
                                                 CGAL::Constrained_triangulation_face_base_2<K>>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;
using DT = CGAL::Delaunay_triangulation_2<K>;

static double now_s() {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}

int main(int argc, char** argv) {
    std::string file = "-";
    bool dt_only = false;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--dt"))
            dt_only = true;
        else
            file = argv[i];
    }
    const double t0 = now_s();
    std::vector<Point> pts;
    std::vector<std::pair<std::size_t, std::size_t>> segs;
    {
        scanpath::io::LineReader lr(file);
        scanpath::io::PathReader in(lr);
        scanpath::Path p;
        while (in.next(p)) {
            const auto& q = p.points;
            const std::size_t n = q.size();
            bool have_prev = false;
            for (std::size_t i = 0; i < n; ++i) {
                if (q[i].inf && i > 0 && i + 1 < n && q[i - 1].inf && q[i + 1].inf)
                    continue;
                pts.emplace_back(q[i].x, q[i].y);
                if (have_prev && !dt_only)
                    segs.emplace_back(pts.size() - 2, pts.size() - 1);
                have_prev = true;
            }
        }
    }
    const double t1 = now_s();
    std::size_t nv = 0, nf = 0, nc = 0;
    if (dt_only) {
        DT dt;
        dt.insert(pts.begin(), pts.end());
        nv = dt.number_of_vertices();
        nf = dt.number_of_faces();
    } else {
        CDT cdt;
        cdt.insert_constraints(pts.begin(), pts.end(), segs.begin(), segs.end());
        nv = cdt.number_of_vertices();
        nf = cdt.number_of_faces();
        for (auto e = cdt.finite_edges_begin(); e != cdt.finite_edges_end(); ++e)
            nc += cdt.is_constrained(*e);
    }
    const double t2 = now_s();
    std::printf("%s vertices=%zu faces=%zu constrained=%zu read_s=%.3f build_s=%.3f\n",
                dt_only ? "cgal-dt" : "cgal-cdt", nv, nf, nc, t1 - t0, t2 - t1);
    return 0;
}
