// Property tests of the whole-set reduction schemes 2DTDS and DTPSS (SPEC §2) on generated
// scans (small: 1,500–3,000 points, so `make test` stays fast):
//   * output ⊆ input, in order, per path; every path keeps its first and last point; ∞-runs
//     collapse to their ends and the surface points next to them stay;
//   * 2dtds: every removed point — and each of its Delaunay neighbours — lies within ε
//     (orthogonal, 3D) of its slab's plane;
//   * dtpss: every removed point had TAC < ε when it was removed, and the final triangulation
//     is the Delaunay triangulation of the survivors;
//   * deterministic; independent of the order of the paths (points in general position).
#include "scanpath/geom/reduce_2dtds.hpp"
#include "scanpath/geom/reduce_delaunay.hpp"
#include "scanpath/geom/reduce_dtpss.hpp"
#include "scanpath/stages/tds_reduce.hpp"
#include "scanpath/synth/synth.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace scanpath;

namespace {

std::vector<Path> scan_paths(synth::Object obj, synth::Strategy strat, std::size_t n,
                             std::uint64_t seed, bool with_inf) {
    synth::ScanSpec sp;
    sp.object = obj;
    sp.strategy = strat;
    sp.target_points = n;
    sp.noise_xy = 0.002;
    sp.noise_z = 0.005;
    sp.seed = seed;
    const synth::Scan s = synth::generate_scan(sp);
    std::vector<Path> paths;
    for (std::size_t i = 0; i < s.points.size(); ++i) {
        if (i == 0 || s.path_id[i] != s.path_id[i - 1])
            paths.emplace_back();
        PathPoint p;
        p.x = s.points[i][0];
        p.y = s.points[i][1];
        p.z = s.points[i][2];
        p.inf = with_inf && s.inf[i];
        paths.back().points.push_back(p);
    }
    return paths;
}

struct Case {
    const char* name;
    std::vector<Path> paths;
};

const std::vector<Case>& cases() {
    static const std::vector<Case> C = [] {
        using synth::Object;
        using synth::Strategy;
        std::vector<Case> c;
        c.push_back({"cylinders raster, inf",
                     scan_paths(Object::Cylinders, Strategy::Raster, 2500, 1, true)});
        c.push_back({"roof oblique", scan_paths(Object::Roof, Strategy::Oblique, 2000, 2, false)});
        c.push_back(
            {"piston zigzag, inf", scan_paths(Object::Piston, Strategy::ZigZag, 3000, 3, true)});
        c.push_back({"steps cross-raster",
                     scan_paths(Object::Steps, Strategy::CrossRaster, 2000, 4, false)});
        return c;
    }();
    return C;
}

// The surface points as select_whole_set pools them, with the pinned run ends.
void pool(const std::vector<Path>& paths, std::vector<PathPoint>& pts,
          std::vector<std::uint8_t>& pinned) {
    pts.clear();
    pinned.clear();
    for (const auto& p : paths) {
        const auto& v = p.points;
        for (std::size_t i = 0; i < v.size(); ++i) {
            if (v[i].inf)
                continue;
            pts.push_back(v[i]);
            pinned.push_back(i == 0 || i + 1 == v.size() || v[i - 1].inf || v[i + 1].inf);
        }
    }
}

void check_structure(const std::vector<Path>& paths,
                     const std::vector<std::vector<std::size_t>>& keep) {
    REQUIRE(keep.size() == paths.size());
    for (std::size_t p = 0; p < paths.size(); ++p) {
        const auto& v = paths[p].points;
        const auto& k = keep[p];
        REQUIRE(!k.empty());
        CHECK(k.front() == 0);
        CHECK(k.back() == v.size() - 1);
        CHECK(std::is_sorted(k.begin(), k.end()));
        CHECK(std::adjacent_find(k.begin(), k.end()) == k.end());
        std::vector<std::uint8_t> kept(v.size(), 0);
        for (auto i : k)
            kept[i] = 1;
        for (std::size_t i = 0; i < v.size(); ++i) {
            const bool prev_inf = i > 0 && v[i - 1].inf,
                       next_inf = i + 1 < v.size() && v[i + 1].inf;
            if (v[i].inf && (i == 0 || !prev_inf || i + 1 == v.size() || !next_inf))
                CHECK(kept[i]); // ∞-run ends
            if (v[i].inf && prev_inf && next_inf)
                CHECK(!kept[i]); // ∞-run interior
            if (!v[i].inf && (prev_inf || next_inf))
                CHECK(kept[i]); // the surface points next to every ∞-run
        }
    }
}

std::size_t total(const std::vector<std::vector<std::size_t>>& k) {
    std::size_t n = 0;
    for (const auto& v : k)
        n += v.size();
    return n;
}

} // namespace

TEST_CASE("2dtds: paths kept, removed points within eps of their slab plane",
          "[property][reduce]") {
    for (const auto& c : cases()) {
        for (double eps : {0.0, 0.01, 0.05, 0.3}) {
            INFO(c.name << ", eps " << eps);
            ReduceOptions opt;
            opt.method = ReduceMethod::Tds2d;
            opt.epsilon = eps;
            ReduceSummary s;
            const auto keep = select_whole_set(c.paths, opt, &s);
            check_structure(c.paths, keep);
            CHECK(select_whole_set(c.paths, opt) == keep);
            CHECK(s.max_plane_distance <= eps);
            // the bound, recomputed from the planes
            std::vector<PathPoint> pts;
            std::vector<std::uint8_t> pinned;
            pool(c.paths, pts, pinned);
            std::vector<std::uint32_t> slab;
            std::vector<geom::SlabPlane> planes;
            const auto sel = geom::select_2dtds(pts, pinned, eps, nullptr, &slab, &planes);
            const geom::DelaunayGraph g = geom::delaunay_graph(pts);
            auto dist = [&](const geom::SlabPlane& pl, const PathPoint& q) {
                return std::fabs((q.x - pl.origin[0]) * pl.normal[0] +
                                 (q.y - pl.origin[1]) * pl.normal[1] +
                                 (q.z - pl.origin[2]) * pl.normal[2]);
            };
            std::size_t removed = 0, bad = 0;
            for (std::uint32_t i = 0; i < pts.size(); ++i) {
                if (sel[i])
                    continue;
                ++removed;
                REQUIRE(slab[i] < planes.size());
                const auto& pl = planes[slab[i]];
                const double tol = eps + 1e-9 * (1 + std::fabs(pts[i].x) + std::fabs(pts[i].y) +
                                                 std::fabs(pts[i].z));
                bad += dist(pl, pts[i]) > tol;
                for (std::size_t k = 0; k < g.degree(i); ++k)
                    bad += dist(pl, pts[g.neighbours(i)[k]]) > tol;
                CHECK(!pinned[i]);
            }
            CHECK(bad == 0);
            // the stage's selection is this one
            std::size_t kept_surface = 0;
            for (auto v : sel)
                kept_surface += v;
            CHECK(kept_surface == pts.size() - removed);
            if (eps >= 0.05)
                CHECK(removed > 0);
            if (eps >= 0.3)
                CHECK(removed > pts.size() / 10);
        }
    }
}

TEST_CASE("dtpss: paths kept, removed points flat, Delaunay result", "[property][reduce]") {
    for (const auto& c : cases()) {
        std::size_t last = 1u << 30;
        for (double eps : {0.0, 0.01, 0.05, 0.3}) {
            INFO(c.name << ", eps " << eps);
            ReduceOptions opt;
            opt.method = ReduceMethod::Dtpss;
            opt.epsilon = eps;
            ReduceSummary s;
            const auto keep = select_whole_set(c.paths, opt, &s);
            check_structure(c.paths, keep);
            CHECK(select_whole_set(c.paths, opt) == keep);
            CHECK(s.max_removed_tac < std::max(eps, 1e-300));
            CHECK(s.fallback_ears == 0);
            CHECK(total(keep) <= last);
            last = total(keep);
            std::vector<PathPoint> pts;
            std::vector<std::uint8_t> pinned;
            pool(c.paths, pts, pinned);
            std::vector<std::array<std::uint32_t, 3>> faces;
            const auto sel = geom::select_dtpss(pts, pinned, eps, nullptr, &faces);
            std::vector<PathPoint> sub;
            std::vector<std::uint32_t> idx;
            for (std::uint32_t i = 0; i < pts.size(); ++i)
                if (sel[i]) {
                    idx.push_back(i);
                    sub.push_back(pts[i]);
                } else {
                    CHECK(!pinned[i]);
                }
            const geom::DelaunayGraph g = geom::delaunay_graph(sub);
            std::vector<std::array<std::uint32_t, 3>> want;
            for (std::uint32_t v = 0; v < sub.size(); ++v) {
                const std::size_t d = g.degree(v);
                for (std::size_t k = 0; k < (g.hull[v] ? d - 1 : d); ++k) {
                    std::array<std::uint32_t, 3> t{idx[v], idx[g.neighbours(v)[k]],
                                                   idx[g.neighbours(v)[(k + 1) % d]]};
                    if (t[0] < t[1] && t[0] < t[2])
                        want.push_back(t);
                }
            }
            std::sort(want.begin(), want.end());
            CHECK(faces == want);
            if (eps == 0)
                CHECK(idx.size() == pts.size());
        }
    }
}

TEST_CASE("2dtds, dtpss: independent of the order of the paths", "[property][reduce]") {
    for (auto m : {ReduceMethod::Tds2d, ReduceMethod::Dtpss}) {
        for (const auto& c : cases()) {
            INFO(c.name << " " << to_string(m));
            ReduceOptions opt;
            opt.method = m;
            opt.epsilon = 0.05;
            const auto keep = select_whole_set(c.paths, opt);
            std::vector<Path> rev(c.paths.rbegin(), c.paths.rend());
            auto keep_rev = select_whole_set(rev, opt);
            std::reverse(keep_rev.begin(), keep_rev.end());
            CHECK(keep_rev == keep);
        }
    }
}
