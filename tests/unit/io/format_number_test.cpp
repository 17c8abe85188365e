#include "scanpath/io/format_number.hpp"

#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <random>

using namespace scanpath::io;

TEST_CASE("append_number: shortest round trip", "[io]") {
    CHECK(format_number(0.1) == "0.1");
    CHECK(format_number(-0.0) == "0");
    CHECK(format_number(1e20) == "1e+20");
    CHECK(format_number(1234567.25) == "1234567.25");
    CHECK(format_number(3) == "3");
    std::mt19937_64 rng(7);
    for (int i = 0; i < 100000; ++i) {
        std::uint64_t bits = rng();
        double v;
        std::memcpy(&v, &bits, sizeof v);
        if (!std::isfinite(v))
            continue;
        double back = 0;
        const auto s = format_number(v);
        REQUIRE(parse_double(s, back));
        REQUIRE(std::memcmp(&back, &v, sizeof v) == 0);
    }
}

TEST_CASE("parse_double: rejects garbage, accepts plus", "[io]") {
    double v = 0;
    CHECK(parse_double("+1.5", v));
    CHECK(v == 1.5);
    CHECK(parse_double("-2e-3", v));
    CHECK(v == -2e-3);
    CHECK_FALSE(parse_double("", v));
    CHECK_FALSE(parse_double("1.5x", v));
    CHECK_FALSE(parse_double("abc", v));
    CHECK_FALSE(parse_double("1,5", v));
    CHECK_FALSE(parse_double("+", v));
}
