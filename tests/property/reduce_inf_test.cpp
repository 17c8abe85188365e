// Issue 3 acceptance 3: later stages run on reduced data — a generated scan with a base plate,
// split into paths with ∞-points, reduced with TDS∞: every ∞-run keeps its first and last
// point and the surface points next to it.
#include "scanpath/stages/scanpath_split.hpp"
#include "scanpath/stages/tds_reduce.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

using namespace scanpath;

namespace {

double u01(std::mt19937_64& g) {
    return static_cast<double>(g() >> 11) * (1.0 / 9007199254740992.0);
}

// A raster scan of a dome and a cylinder standing on a plate at z = 0 (serpentine order, so the
// splitter has real work), with Gaussian-ish noise (sum of uniforms).
std::vector<std::array<double, 3>> plate_scan(std::uint64_t seed, double noise) {
    std::mt19937_64 g(seed);
    auto nz = [&] { return noise * (u01(g) + u01(g) + u01(g) - 1.5); };
    std::vector<std::array<double, 3>> pts;
    const double s = 0.25, ls = 0.8;
    int line = 0;
    for (double y = 0; y <= 30; y += ls, ++line) {
        for (int k = 0; k <= 160; ++k) {
            const double x = (line % 2 == 0) ? k * s : 40 - k * s;
            double z = 0;
            const double r1 = std::hypot(x - 12, y - 15);
            if (r1 < 8)
                z = std::sqrt(64 - r1 * r1);
            const double r2 = std::hypot(x - 30, y - 12);
            if (r2 < 5)
                z = 6;
            pts.push_back({x + nz(), y + nz(), z + nz()});
        }
    }
    return pts;
}

} // namespace

TEST_CASE("tds-reduce: TDS-inf keeps every inf-run's bounding surface points on a generated scan",
          "[property][reduce]") {
    const auto seed = GENERATE(1u, 2u, 3u);
    const double noise = seed == 1 ? 0.0 : 0.01;
    const auto raw = plate_scan(seed, noise);
    SplitOptions sopt;
    sopt.z_plate = 0.1;
    const auto split = split_paths(raw, sopt);
    REQUIRE(split.path_start.size() > 10);

    std::size_t runs = 0, paths_with_inf = 0;
    for (auto m :
         {ReduceMethod::Tds, ReduceMethod::Atdso, ReduceMethod::Atdsz, ReduceMethod::Ulreg}) {
        ReduceOptions opt;
        opt.method = m;
        opt.epsilon = 0.05;
        opt.gamma = 0.01;
        std::size_t total_in = 0, total_out = 0;
        for (std::size_t p = 0; p < split.path_start.size(); ++p) {
            const std::size_t b = split.path_start[p];
            const std::size_t e =
                p + 1 < split.path_start.size() ? split.path_start[p + 1] : raw.size();
            Path in;
            for (std::size_t i = b; i < e; ++i) {
                PathPoint q;
                q.x = raw[i][0];
                q.y = raw[i][1];
                q.z = raw[i][2];
                q.inf = split.inf[i] != 0;
                in.points.push_back(q);
            }
            Path out;
            PathAudit audit;
            reduce_path(in, opt, out, &audit);
            total_in += in.points.size();
            total_out += out.points.size();
            // map output back to input indices (output ⊆ input, in order)
            std::vector<bool> kept(in.points.size(), false);
            std::size_t k = 0;
            for (const auto& q : out.points) {
                while (k < in.points.size() &&
                       !(in.points[k].x == q.x && in.points[k].y == q.y && in.points[k].z == q.z &&
                         in.points[k].inf == q.inf))
                    ++k;
                REQUIRE(k < in.points.size());
                kept[k++] = true;
            }
            REQUIRE(kept.front());
            REQUIRE(kept.back());
            bool any_inf = false;
            const auto& P = in.points;
            for (std::size_t i = 0; i < P.size(); ++i) {
                if (!P[i].inf)
                    continue;
                any_inf = true;
                const bool run_start = i == 0 || !P[i - 1].inf;
                const bool run_end = i + 1 == P.size() || !P[i + 1].inf;
                if (run_start) {
                    ++runs;
                    REQUIRE(kept[i]);
                    if (i > 0)
                        REQUIRE(kept[i - 1]); // the last surface point before the ∞-run
                }
                if (run_end) {
                    REQUIRE(kept[i]);
                    if (i + 1 < P.size())
                        REQUIRE(kept[i + 1]); // the first surface point after it
                }
                if (!run_start && !run_end)
                    REQUIRE(!kept[i]); // ∞-paths collapse to their start and end point
            }
            paths_with_inf += any_inf;
        }
        CHECK(total_out < total_in / 2); // a real reduction happened
    }
    CHECK(runs > 40);
    CHECK(paths_with_inf > 10);
}
