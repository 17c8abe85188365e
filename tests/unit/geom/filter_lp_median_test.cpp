#include "scanpath/geom/filter_lp_median.hpp"

#include <catch2/catch.hpp>

using namespace scanpath;
using namespace scanpath::geom;

namespace {
std::vector<PathPoint> profile(const std::vector<double>& z, double dx = 0.1) {
    std::vector<PathPoint> p(z.size());
    for (std::size_t i = 0; i < z.size(); ++i) {
        p[i].x = static_cast<double>(i) * dx;
        p[i].z = z[i];
    }
    return p;
}
std::vector<double> run(const std::vector<double>& z, double phi_z, bool plain = false,
                        double dx = 0.1) {
    auto in = profile(z, dx);
    auto out = in;
    LpMedianParams prm;
    prm.half_window = 1.5 * dx;
    prm.phi_z = phi_z;
    prm.plain = plain;
    LpMedianScratch s;
    filter_lp_median_z(in, 0, in.size(), prm, out, s);
    std::vector<double> r;
    for (const auto& p : out)
        r.push_back(p.z);
    return r;
}
} // namespace

TEST_CASE("weighted_median: rectangles of different widths", "[geom]") {
    std::vector<std::pair<double, double>> v = {{3, 1}, {1, 1}, {2, 1}};
    CHECK(weighted_median(v) == 2);
    v = {{1, 3}, {2, 1}, {3, 1}};
    CHECK(weighted_median(v) == 1);
    v = {{1, 1}, {2, 1}}; // half falls between the two
    CHECK(weighted_median(v) == 1.5);
    v = {{5, 0.5}, {1, 0.25}, {9, 0.25}};
    CHECK(weighted_median(v) == 5);
}

TEST_CASE("phi_dz: 1 below 0.1 phi_z, 0 above phi_z", "[geom]") {
    CHECK(phi_dz(0.0, 0.1, 1.0) == 1);
    CHECK(phi_dz(0.1, 0.1, 1.0) == 1);
    CHECK(phi_dz(0.55, 0.1, 1.0) == Approx(0.5));
    CHECK(phi_dz(1.0, 0.1, 1.0) == 0);
}

TEST_CASE("filter_lp_median_z: a linear ramp is unchanged", "[geom]") {
    std::vector<double> z;
    for (int i = 0; i < 12; ++i)
        z.push_back(0.3 * i);
    const auto r = run(z, 0.3);
    for (std::size_t i = 0; i < z.size(); ++i)
        CHECK(r[i] == Approx(z[i]).margin(1e-12));
}

TEST_CASE("filter_lp_median_z: a step stays sharp, the plain low-pass smears it", "[geom]") {
    const std::vector<double> z = {0, 0, 0, 0, 1, 1, 1, 1};
    const auto r = run(z, 0.1);
    for (std::size_t i = 0; i < z.size(); ++i)
        CHECK(r[i] == Approx(z[i]).margin(1e-12));
    const auto p = run(z, 0.1, true);
    CHECK(p[3] == Approx(1.0 / 3));
    CHECK(p[4] == Approx(2.0 / 3));
}

TEST_CASE("filter_lp_median_z: a spike is removed by the median", "[geom]") {
    const std::vector<double> z = {0, 0, 0, 1, 0, 0, 0};
    const auto r = run(z, 0.1);
    CHECK(r[3] == Approx(0).margin(1e-12));
    CHECK(r[2] == Approx(0).margin(1e-12));
}

TEST_CASE("filter_lp_median_z: small noise gets the low-pass", "[geom]") {
    const std::vector<double> z = {0, 0.001, -0.001, 0.002, 0, 0};
    const auto r = run(z, 1.0); // |lp − med| ≪ 0.1 φ_z: pure low-pass
    // p_1's window shrinks to ±0.1 at the path start: [0, 0.2] holds ½, 1, ½ rectangles
    CHECK(r[1] == Approx((0 * 0.05 + 0.001 * 0.1 - 0.001 * 0.05) / 0.2));
    CHECK(r[2] == Approx((0.001 - 0.001 + 0.002) / 3));
    CHECK(r.front() == 0);
    CHECK(r.back() == 0);
}

TEST_CASE("filter_lp_median_z: uneven spacing weights by rectangle width", "[geom]") {
    // samples at w = 0, 0.1, 0.15, 0.3, 0.4; window ±0.15 around 0.15 covers [0, 0.3]
    auto in = profile({0, 0, 0, 0, 0});
    in[1].x = 0.1;
    in[2].x = 0.15;
    in[3].x = 0.3;
    in[4].x = 0.4;
    in[1].z = 1;
    in[2].z = 2;
    in[3].z = 3;
    auto out = in;
    LpMedianParams prm;
    prm.half_window = 0.15;
    prm.phi_z = 100; // pure low-pass
    LpMedianScratch s;
    filter_lp_median_z(in, 0, in.size(), prm, out, s);
    // rectangles: 0:[0,0.05] 1:[0.05,0.125] 2:[0.125,0.225] 3:[0.225,0.35] ∩ [0,0.3]
    const double lp = (0 * 0.05 + 1 * 0.075 + 2 * 0.1 + 3 * 0.075) / 0.3;
    CHECK(out[2].z == Approx(lp));
}
