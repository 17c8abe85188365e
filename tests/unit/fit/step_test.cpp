#include "scanpath/fit/step.hpp"

#include <catch2/catch.hpp>

#include "unit/fit/fit_test_util.hpp"

using namespace scanpath::fit;

namespace {

std::size_t count(const std::string& s, const std::string& what) {
    std::size_t n = 0;
    for (auto k = s.find(what); k != std::string::npos; k = s.find(what, k + 1))
        ++n;
    return n;
}

} // namespace

TEST_CASE("write_step: a B-spline surface with knots, rational only where weights differ",
          "[fit]") {
    const Domain dom{0, 0, 79.9, 79.9};
    const Surface plain = testing::random_surface(8, 8, 3, 3, dom, 2, false);
    const Surface rat = testing::random_surface(8, 8, 3, 3, dom, 2, true);
    const std::string a = write_step(plain, cad_unit("mm"), "piston");
    const std::string b = write_step(rat, cad_unit("mm"), "piston");
    CHECK(a.rfind("ISO-10303-21;\nHEADER;\n", 0) == 0);
    CHECK(a.find("END-ISO-10303-21;\n") == a.size() - 18);
    CHECK(count(a, "B_SPLINE_SURFACE_WITH_KNOTS(''") == 1);
    CHECK(count(a, "RATIONAL_B_SPLINE_SURFACE") == 0);
    CHECK(count(b, "RATIONAL_B_SPLINE_SURFACE((") == 1);
    CHECK(count(a, "CARTESIAN_POINT(") == 64);
    CHECK(count(a, "SI_UNIT(.MILLI.,.METRE.)") == 1);
    // multiplicities 4 at the ends, 1 inside
    CHECK(a.find("(4,1,1,1,1,4),(4,1,1,1,1,4)") != std::string::npos);
    // the same input gives the same bytes
    CHECK(write_step(plain, cad_unit("mm"), "piston") == a);
}

TEST_CASE("write_step: inch and foot as conversion-based units", "[fit]") {
    const Surface s = testing::random_surface(4, 4, 3, 3, Domain{0, 0, 1, 1}, 1);
    const std::string in = write_step(s, cad_unit("in"), "p");
    CHECK(in.find("CONVERSION_BASED_UNIT('INCH'") != std::string::npos);
    CHECK(in.find("LENGTH_MEASURE(25.4)") != std::string::npos);
    const std::string m = write_step(s, cad_unit("m"), "p");
    CHECK(m.find("SI_UNIT($,.METRE.)") != std::string::npos);
}
