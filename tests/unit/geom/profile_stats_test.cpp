#include "scanpath/geom/profile_stats.hpp"

#include <catch2/catch.hpp>

using namespace scanpath;
using namespace scanpath::geom;

namespace {
PathPoint pt(double x, double y, double z) {
    PathPoint p;
    p.x = x;
    p.y = y;
    p.z = z;
    return p;
}
} // namespace

TEST_CASE("profile_arclength: accumulates projected steps", "[geom]") {
    std::vector<PathPoint> p = {pt(0, 0, 0), pt(3, 4, 10), pt(3, 4, 20), pt(3, 5, 0)};
    std::vector<double> w;
    profile_arclength(p, 0, p.size(), w);
    REQUIRE(w == std::vector<double>{0, 5, 5, 6});
    profile_arclength(p, 1, 3, w);
    REQUIRE(w == std::vector<double>{0, 0});
}

TEST_CASE("ProfileStatsAccumulator: within-path steps only", "[geom]") {
    ProfileStatsAccumulator acc;
    acc.add_path({pt(0, 0, 0), pt(1, 0, 1), pt(3, 0, 0)});
    acc.add_path({pt(100, 0, 50)}); // one point: no step, no jump counted
    acc.add_path({pt(0, 1, 0), pt(1, 1, 0)});
    REQUIRE(acc.pairs() == 3);
    const auto s = acc.result();
    CHECK(s.phi == Approx(4.0 / 3));
    CHECK(s.sigma == Approx(std::sqrt(6.0 / 3 - 16.0 / 9)));
    CHECK(s.phi_z == Approx(2.0 / 3));
    CHECK(s.sigma_z == Approx(std::sqrt(2.0 / 3 - 4.0 / 9)));
}

TEST_CASE("profile_stats_from_header: all four or nothing", "[geom]") {
    StreamHeader h;
    REQUIRE_FALSE(profile_stats_from_header(h));
    set_profile_stats(h, ProfileStats{0.2, 0.01, 0.03, 0.02});
    auto s = profile_stats_from_header(h);
    REQUIRE(s);
    CHECK(s->phi == 0.2);
    CHECK(s->sigma_z == 0.02);
    h.erase_stat("phi_z");
    CHECK_FALSE(profile_stats_from_header(h));
    h.set_stat("phi_z", "abc");
    CHECK_FALSE(profile_stats_from_header(h));
}
