// Issue 3 acceptance 2: the reduction curve of [W] Fig. 2 on the generated piston top
// (synth::piston_wfig2: raster over the crown, diameter 79.9 mm, about 11,314 points, 5 um
// noise in z, exact x-y as a tactile digitizer commands them), split with the default
// scanpath-split options as scripts/reduction-curve does.
//
// [W]: "The increased reduction factor of the ATDSZ and ATDSO compared to the TDS can be seen"
// and "On the average, the ATDSO is a little more efficient than the ATDSZ". Asserted for every
// eps of [W]'s list: ATDSO < ATDSZ < TDS.
//
// A second case documents what happens when the scan also runs down the piston's 84-degree
// flanks to a plate (clip_radius = 0): below the noise level (eps = 0.001, 0.0001 against
// sigma_z = 5 um) ATDSZ keeps MORE points than TDS, all of the difference on the steep walls:
// there the vertical distance is ~9.5x the orthogonal one. docs/reduction.md explains both.
#include "scanpath/stages/scanpath_split.hpp"
#include "scanpath/stages/tds_reduce.hpp"
#include "scanpath/synth/synth.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <vector>

using namespace scanpath;

namespace {

struct PistonPaths {
    std::vector<std::vector<PathPoint>> paths;
    std::vector<std::vector<bool>> wall; // local slope |dz|/|dxy| > 3 (the 84° walls)
    std::size_t points = 0;
};

PistonPaths make_piston(bool crown_only) {
    PistonPaths r;
    synth::ScanSpec spec = synth::piston_wfig2();
    if (!crown_only) {
        spec.clip_radius = 0; // the whole scan region: crown, flanks and plate
    }
    {
        const auto scan = synth::generate_scan(spec);
        const auto split = split_paths(scan.points, SplitOptions{});
        r.points = scan.points.size();
        for (std::size_t p = 0; p < split.path_start.size(); ++p) {
            const std::size_t b = split.path_start[p];
            const std::size_t e =
                p + 1 < split.path_start.size() ? split.path_start[p + 1] : scan.points.size();
            std::vector<PathPoint> v;
            for (std::size_t i = b; i < e; ++i) {
                PathPoint q;
                q.x = scan.points[i][0];
                q.y = scan.points[i][1];
                q.z = scan.points[i][2];
                v.push_back(q);
            }
            std::vector<bool> w(v.size());
            for (std::size_t i = 0; i < v.size(); ++i) {
                const auto& a = v[i > 0 ? i - 1 : i];
                const auto& c = v[i + 1 < v.size() ? i + 1 : i];
                const double dxy = std::hypot(c.x - a.x, c.y - a.y);
                w[i] = std::fabs(c.z - a.z) > 3 * dxy;
            }
            r.paths.push_back(std::move(v));
            r.wall.push_back(std::move(w));
        }
    }
    return r;
}

const PistonPaths& piston() {
    static const PistonPaths P = make_piston(true);
    return P;
}

struct Count {
    std::size_t all = 0, off_wall = 0;
};

Count kept(ReduceMethod m, double eps, const PistonPaths& P = piston()) {
    ReduceOptions opt;
    opt.method = m;
    opt.epsilon = eps;
    Count c;
    for (std::size_t p = 0; p < P.paths.size(); ++p) {
        const auto keep = reduce_indices(P.paths[p], opt);
        c.all += keep.size();
        for (auto k : keep)
            c.off_wall += !P.wall[p][k];
    }
    return c;
}

} // namespace

TEST_CASE("tds-reduce: ATDSO and ATDSZ keep fewer points than TDS on the piston scan",
          "[property][reduce]") {
    const auto& P = piston();
    REQUIRE(P.points > 11000);
    REQUIRE(P.points < 11700);
    for (double eps : {0.0001, 0.001, 0.01, 0.05, 0.1, 0.2, 0.3}) {
        const Count tds = kept(ReduceMethod::Tds, eps);
        const Count ao = kept(ReduceMethod::Atdso, eps);
        const Count az = kept(ReduceMethod::Atdsz, eps);
        INFO("eps " << eps << ": tds " << tds.all << " atdso " << ao.all << " atdsz " << az.all
                    << " (off the walls: " << tds.off_wall << " " << ao.off_wall << " "
                    << az.off_wall << ")");
        CHECK(ao.all < az.all);
        CHECK(az.all < tds.all);
    }
    // The curve falls: more tolerance, fewer points, for every method.
    for (auto m : {ReduceMethod::Tds, ReduceMethod::Atdso, ReduceMethod::Atdsz})
        CHECK(kept(m, 0.3).all < kept(m, 0.01).all);
    // ATDSO's advantage is large where the tolerance is above the noise ([W]: 4,728 vs 4,116
    // at eps = 0.01 on the real piston).
    CHECK(kept(ReduceMethod::Atdso, 0.01).all * 10 < kept(ReduceMethod::Tds, 0.01).all * 8);
}

TEST_CASE("tds-reduce: on the piston with its steep flanks ATDSZ flips below the noise",
          "[property][reduce]") {
    const PistonPaths P = make_piston(false);
    for (double eps : {0.0001, 0.001, 0.01, 0.05, 0.1, 0.2, 0.3}) {
        const Count tds = kept(ReduceMethod::Tds, eps, P);
        const Count ao = kept(ReduceMethod::Atdso, eps, P);
        const Count az = kept(ReduceMethod::Atdsz, eps, P);
        INFO("eps " << eps << ": tds " << tds.all << " atdso " << ao.all << " atdsz " << az.all
                    << " (off the walls: " << tds.off_wall << " " << ao.off_wall << " "
                    << az.off_wall << ")");
        CHECK(ao.all < tds.all);
        CHECK(az.off_wall < tds.off_wall);
        if (eps >= 0.01) {
            CHECK(az.all < tds.all);
        } else {
            // below the noise: the order flips, and only on the steep walls
            CHECK(az.all > tds.all);
            CHECK(az.all - az.off_wall > tds.all - tds.off_wall);
        }
    }
}
