#include "scanpath/fit/evolution.hpp"
#include "scanpath/fit/project.hpp"

#include <catch2/catch.hpp>

#include <cmath>

#include "unit/fit/fit_test_util.hpp"

using namespace scanpath::fit;

namespace {

// Points of s at a k × k parameter grid.
std::vector<Vec3> sample(const Surface& s, int k) {
    std::vector<Vec3> pts;
    for (int a = 0; a < k; ++a)
        for (int b = 0; b < k; ++b)
            pts.push_back(evaluate(s, (a + 0.5) / k, (b + 0.5) / k));
    return pts;
}

double max_distance(const Surface& s, const Domain& dom, const std::vector<Vec3>& pts) {
    double m = 0;
    for (const auto& p : pts)
        m = std::max(m, std::abs(project_point(s, p, dom.u(p.x), dom.v(p.y)).distance));
    return m;
}

} // namespace

TEST_CASE("refit: the true weights give the true surface back (parameters by invert_xy)", "[fit]") {
    const Domain dom{0, 0, 40, 40};
    const Surface truth = testing::random_surface(6, 6, 3, 3, dom, 12, true);
    const auto pts = sample(truth, 25);
    double f = -1;
    const Surface s = refit(truth, dom, pts, 0.0, &f);
    CHECK(f < 1e-18);
    for (std::size_t k = 0; k < s.ctrl.size(); ++k)
        CHECK(s.ctrl[k].z == Approx(truth.ctrl[k].z).margin(1e-8));
}

TEST_CASE("evolve_surface: a rational surface is recovered from unit weights to 1e-4 of its size",
          "[fit]") {
    const Domain dom{0, 0, 40, 40};
    // a bicubic rational patch (4 x 4, no inner knots): weights in [0.7, 1.4]
    Surface truth = testing::random_surface(4, 4, 3, 3, dom, 6, false);
    std::mt19937_64 g(17);
    for (auto& w : truth.w)
        w = 0.7 + 0.7 * testing::unit(g);
    const auto pts = sample(truth, 10);
    Surface start = truth;
    std::fill(start.w.begin(), start.w.end(), 1.0);
    double f0 = 0;
    start = refit(start, dom, pts, 0.0, &f0);
    EsOptions opt;
    opt.mu = 10;
    opt.lambda = 40;
    opt.generations = 100;
    opt.time_limit = 1e9;
    opt.smooth = 0;
    const EsResult r = evolve_surface(start, dom, pts, opt);
    CHECK(r.fitness <= r.start_fitness);
    const double size = 40;
    INFO("start max distance " << max_distance(start, dom, pts) << ", after "
                               << max_distance(r.best, dom, pts));
    CHECK(max_distance(start, dom, pts) > 5e-4 * size);
    CHECK(max_distance(r.best, dom, pts) < 1e-4 * size);
}

TEST_CASE("evolve_surface: same seed same result on any thread count; elitist", "[fit]") {
    const Domain dom{0, 0, 40, 40};
    const Surface truth = testing::random_surface(6, 6, 3, 3, dom, 3, true);
    const auto pts = sample(truth, 12);
    Surface start = truth;
    std::fill(start.w.begin(), start.w.end(), 1.0);
    start = refit(start, dom, pts, 1e-6);
    EsOptions opt;
    opt.mu = 5;
    opt.lambda = 20;
    opt.generations = 6;
    opt.time_limit = 1e9;
    opt.smooth = 1e-6;
    std::vector<double> best;
    opt.progress = [&](int, double b) { best.push_back(b); };
    opt.threads = 1;
    const EsResult a = evolve_surface(start, dom, pts, opt);
    opt.threads = 3;
    opt.progress = nullptr;
    const EsResult b = evolve_surface(start, dom, pts, opt);
    CHECK(a.fitness == b.fitness);
    CHECK(a.best.w == b.best.w);
    CHECK(a.best.U == b.best.U);
    for (std::size_t k = 0; k < a.best.ctrl.size(); ++k)
        CHECK(a.best.ctrl[k].z == b.best.ctrl[k].z);
    REQUIRE(best.size() == 6);
    for (std::size_t k = 1; k < best.size(); ++k)
        CHECK(best[k] <= best[k - 1]);
    CHECK(a.fitness <= a.start_fitness);
    for (double w : a.best.w)
        CHECK(w > 0);
    opt.seed = 2;
    CHECK(evolve_surface(start, dom, pts, opt).fitness != a.fitness);
}
