#include "scanpath/plot/svg.hpp"

#include <catch2/catch.hpp>

using namespace scanpath::plot;

TEST_CASE("append_px: 1/100 px fixed point, no trailing zeros", "[plot]") {
    CHECK(px(0) == "0");
    CHECK(px(-0.0) == "0");
    CHECK(px(-0.001) == "0");
    CHECK(px(12.5) == "12.5");
    CHECK(px(12.504) == "12.5");
    CHECK(px(12.506) == "12.51");
    CHECK(px(-3.07) == "-3.07");
    CHECK(px(100) == "100");
}

TEST_CASE("decimal_label: exact decimal text", "[plot]") {
    CHECK(decimal_label(0, -3) == "0");
    CHECK(decimal_label(25, -2) == "0.25");
    CHECK(decimal_label(-5, -1) == "-0.5");
    CHECK(decimal_label(12, 2) == "1200");
    CHECK(decimal_label(30, -1) == "3");
    CHECK(decimal_label(3, -7) == "0.0000003");
}

TEST_CASE("nice_ticks: 1-2-5 steps, exact labels", "[plot]") {
    const auto t = nice_ticks(0.1, 0.95, 5);
    REQUIRE(t.size() >= 4);
    CHECK(t.front().label == "0.2");
    CHECK(t[1].label == "0.4");
    const auto u = nice_ticks(-7, 13, 4);
    CHECK(u.front().label == "-5");
    CHECK(u.back().label == "10");
    const auto v = nice_ticks(0.3, 0.30000001, 3);
    CHECK_FALSE(v.empty());
    CHECK(nice_length(23).label == "20");
    CHECK(nice_length(0.07).label == "0.05");
}

TEST_CASE("xml_escape: markup characters", "[plot]") {
    CHECK(xml_escape("a<b & \"c\" 'd'>") == "a&lt;b &amp; &quot;c&quot; &apos;d&apos;&gt;");
    CHECK(xml_escape(std::string("x\x01y")) == "x y");
}

TEST_CASE("colours: palette and ramp", "[plot]") {
    CHECK(hex(Rgb{255, 0, 16}) == "#ff0010");
    CHECK(hex(path_colour(0)) == hex(path_colour(8)));
    CHECK(hex(height_ramp(-1)) == hex(height_ramp(0)));
    CHECK(hex(height_ramp(2)) == hex(height_ramp(1)));
    CHECK(hex(height_ramp(0)) != hex(height_ramp(1)));
}
