#include "scanpath/core/errors.hpp"
#include "scanpath/fit/lsq_fit.hpp"

#include <catch2/catch.hpp>

#include <cmath>

#include "unit/fit/fit_test_util.hpp"

using namespace scanpath::fit;

namespace {

struct Samples {
    std::vector<std::array<double, 2>> uv;
    std::vector<double> z;
};

Samples sample_grid(const Surface& s, int k, double u_max = 1.0, double v_max = 1.0) {
    Samples out;
    for (int a = 0; a < k; ++a)
        for (int b = 0; b < k; ++b) {
            const double u = u_max * a / (k - 1), v = v_max * b / (k - 1);
            out.uv.push_back({u, v});
            out.z.push_back(evaluate(s, u, v).z);
        }
    return out;
}

double max_height_error(const Surface& a, const Surface& b) {
    double e = 0;
    for (std::size_t k = 0; k < a.ctrl.size(); ++k)
        e = std::max(e, std::abs(a.ctrl[k].z - b.ctrl[k].z));
    return e;
}

} // namespace

TEST_CASE("fit_heights: a known 8x8 B-spline with non-uniform knots is recovered to 1e-9",
          "[fit]") {
    const Domain dom{100, -50, 79.9, 79.9};
    const std::uint64_t seed = GENERATE(1, 2, 3, 4, 5);
    const Surface truth = testing::random_surface(8, 8, 3, 3, dom, seed);
    const Samples smp = sample_grid(truth, 40);
    Surface fit = make_frame(3, 3, truth.U, truth.V, {}, dom);
    LsqStats st;
    fit_heights(fit, smp.uv, smp.z, 0.0, {}, &st);
    // relative to the size of the control heights (10)
    CHECK(max_height_error(fit, truth) < 1e-9 * 10);
    CHECK(st.condition >= 1);
    CHECK(st.empty_controls == 0);
}

TEST_CASE("fit_heights: a known rational surface with the true weights is recovered", "[fit]") {
    const Domain dom{0, 0, 1, 1};
    const Surface truth = testing::random_surface(6, 6, 3, 3, dom, 9, true);
    const Samples smp = sample_grid(truth, 30);
    Surface fit = make_frame(3, 3, truth.U, truth.V, truth.w, dom);
    fit_heights(fit, smp.uv, smp.z, 0.0, {});
    CHECK(max_height_error(fit, truth) < 1e-9 * 10);
}

TEST_CASE("fit_heights: spans without points are singular without smoothing, determined with it",
          "[fit]") {
    const Domain dom{0, 0, 1, 1};
    const Surface truth = testing::random_surface(10, 10, 3, 3, dom, 4);
    // points only in the lower-left 40 % of the domain: the far controls see no point
    const Samples smp = sample_grid(truth, 30, 0.4, 0.4);
    Surface fit = make_frame(3, 3, truth.U, truth.V, {}, dom);
    CHECK_THROWS_AS(fit_heights(fit, smp.uv, smp.z, 0.0, {}), scanpath::InputError);
    LsqStats st;
    fit_heights(fit, smp.uv, smp.z, 1e-5, {}, &st);
    CHECK(st.empty_controls > 0);
    CHECK(st.lambda > 0);
    for (const auto& c : fit.ctrl)
        CHECK(std::isfinite(c.z));
    // where there are points the fit still follows them
    double worst = 0;
    for (std::size_t k = 0; k < smp.uv.size(); ++k)
        worst = std::max(worst, std::abs(evaluate(fit, smp.uv[k][0], smp.uv[k][1]).z - smp.z[k]));
    CHECK(worst < 0.05);
}

TEST_CASE("fit_heights: one point and smoothing gives a flat net at its height", "[fit]") {
    const Domain dom{0, 0, 1, 1};
    Surface fit = make_frame(3, 3, uniform_knots(8, 3), uniform_knots(8, 3), {}, dom);
    fit_heights(fit, {{0.3, 0.6}}, {2.5}, 1e-5, {});
    for (const auto& c : fit.ctrl)
        CHECK(c.z == Approx(2.5).epsilon(1e-6));
}

TEST_CASE("fit_heights: row weights scale the squared residuals", "[fit]") {
    // two inconsistent heights at the same parameters: the weighted mean wins
    const Domain dom{0, 0, 1, 1};
    Surface fit = make_frame(1, 1, uniform_knots(2, 1), uniform_knots(2, 1), {}, dom);
    std::vector<std::array<double, 2>> uv;
    std::vector<double> z, w;
    for (double u : {0.0, 1.0})
        for (double v : {0.0, 1.0}) {
            uv.push_back({u, v});
            z.push_back(0.0);
            w.push_back(1.0);
            uv.push_back({u, v});
            z.push_back(4.0);
            w.push_back(3.0);
        }
    fit_heights(fit, uv, z, 0.0, w);
    for (const auto& c : fit.ctrl)
        CHECK(c.z == Approx(3.0).epsilon(1e-12));
}
