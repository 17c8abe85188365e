#include "scanpath/fit/lsq_fit.hpp"
#include "scanpath/fit/project.hpp"

#include <catch2/catch.hpp>

#include <cmath>

#include "unit/fit/fit_test_util.hpp"

using namespace scanpath::fit;

TEST_CASE("project_point: a point off a tilted plane projects orthogonally", "[fit]") {
    const Domain dom{0, 0, 10, 10};
    Surface s = make_frame(3, 3, uniform_knots(6, 3), uniform_knots(6, 3), {}, dom);
    for (auto& c : s.ctrl)
        c.z = 0.5 * c.x - 0.25 * c.y; // z = 0.5 x − 0.25 y exactly
    const Vec3 nrm{-0.5, 0.25, 1.0};
    const double len = std::sqrt(dot(nrm, nrm));
    const Vec3 foot{4, 6, 0.5 * 4 - 0.25 * 6};
    for (double d : {0.7, -1.3, 0.0}) {
        const Vec3 p = foot + (d / len) * nrm;
        const Projection pr = project_point(s, p, dom.u(p.x), dom.v(p.y));
        CHECK(pr.converged);
        CHECK(pr.distance == Approx(d).margin(1e-12));
        CHECK(pr.foot.x == Approx(foot.x).margin(1e-10));
        CHECK(pr.foot.y == Approx(foot.y).margin(1e-10));
    }
}

TEST_CASE("project_point: the foot is a local minimum of the distance on a curved surface",
          "[fit]") {
    const Domain dom{0, 0, 50, 50};
    const Surface s = testing::random_surface(8, 8, 3, 3, dom, 21, true);
    std::mt19937_64 g(5);
    for (int t = 0; t < 40; ++t) {
        const double u = 0.1 + 0.8 * testing::unit(g), v = 0.1 + 0.8 * testing::unit(g);
        const auto d = evaluate_derivs(s, u, v);
        Vec3 nrm = cross(d.su, d.sv);
        if (nrm.z < 0)
            nrm = -1.0 * nrm;
        const double off = 0.2 * (testing::unit(g) - 0.5);
        const Vec3 p = d.s + (off / std::sqrt(dot(nrm, nrm))) * nrm;
        const Projection pr = project_point(s, p, dom.u(p.x), dom.v(p.y));
        // orthogonality: S − p is normal to both tangents at the foot
        const auto f = evaluate_derivs(s, pr.u, pr.v);
        const Vec3 r = f.s - p;
        const double rl = std::sqrt(dot(r, r));
        if (rl > 1e-9) {
            CHECK(std::abs(dot(r, f.su)) / (rl * std::sqrt(dot(f.su, f.su))) < 1e-6);
            CHECK(std::abs(dot(r, f.sv)) / (rl * std::sqrt(dot(f.sv, f.sv))) < 1e-6);
        }
        CHECK(std::abs(pr.distance) <= std::abs(off) + 1e-9);
        CHECK(pr.distance * off >= 0);
    }
}
