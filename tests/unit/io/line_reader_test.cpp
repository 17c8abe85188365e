#include "scanpath/core/errors.hpp"
#include "scanpath/io/line_reader.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "support/temp_file.hpp"

using namespace scanpath;
using namespace scanpath::io;

namespace {
using scanpath::testing::temp_file;
} // namespace

TEST_CASE("LineReader: CRLF, final line without newline, line numbers", "[io]") {
    const auto f = temp_file("a b\r\n\r\nc\nlast");
    LineReader r(f);
    std::string_view l;
    REQUIRE(r.next(l));
    CHECK(l == "a b");
    CHECK(r.line_number() == 1);
    REQUIRE(r.next(l));
    CHECK(l.empty());
    REQUIRE(r.next(l));
    CHECK(l == "c");
    REQUIRE(r.next(l));
    CHECK(l == "last");
    CHECK(r.line_number() == 4);
    CHECK_FALSE(r.next(l));
    std::remove(f.c_str());
}

TEST_CASE("LineReader: lines spanning buffer refills and an over-long line", "[io]") {
    std::string big(3u << 20, 'x');
    const auto f = temp_file("short\n" + std::string(1500000, 'y') + "\nend\n");
    {
        LineReader r(f, 2u << 20);
        std::string_view l;
        REQUIRE(r.next(l));
        REQUIRE(r.next(l));
        CHECK(l.size() == 1500000);
        REQUIRE(r.next(l));
        CHECK(l == "end");
    }
    const auto g = temp_file("ok\n" + big + "\n");
    LineReader r(g);
    std::string_view l;
    REQUIRE(r.next(l));
    try {
        r.next(l);
        FAIL("no error for a 3 MB line");
    } catch (const InputError& e) {
        CHECK(e.line() == 2);
        CHECK(std::string(e.what()).find("longer than") != std::string::npos);
    }
    std::remove(f.c_str());
    std::remove(g.c_str());
}

TEST_CASE("LineReader: missing file is an InputError", "[io]") {
    CHECK_THROWS_AS(LineReader("/nonexistent/file.xyz"), InputError);
}

TEST_CASE("split_fields: separators", "[io]") {
    std::vector<std::string_view> f;
    CHECK(split_fields("1 2\t3", f) == 3);
    CHECK(split_fields("1,2,3", f) == 3);
    CHECK(split_fields("1 ; 2 ;3", f) == 3);
    CHECK(f[1] == "2");
    CHECK(split_fields("  1   2  ", f) == 2);
    CHECK(split_fields("", f) == 0);
    CHECK(split_fields("1,,3", f) == 3);
    CHECK(f[1].empty());
    CHECK(strip_comment("  1 2 3 # note") == "1 2 3");
}

TEST_CASE("parse_plain_fields: same values as the general path, or refuses", "[io]") {
    // The general path: strip_comment, split_fields, parse_number_field, finite values.
    auto general = [](std::string_view line, std::size_t n, std::vector<double>& v) {
        std::vector<std::string_view> f;
        if (split_fields(strip_comment(line), f) != n)
            return false;
        v.assign(n, 0.0);
        for (std::size_t c = 0; c < n; ++c)
            if (!parse_number_field(f[c], v[c]) || !std::isfinite(v[c]))
                return false;
        return true;
    };
    const std::string line =
        GENERATE(as<std::string>{}, "1 2 3", "  -0.5\t2e-3 7  ", "-0 0 1", "0.1 0.2 1e+20",
                 "123456789012345 1 2", "1234567890123456 -1234567890123456 3", "1 2", "1 2 3 4",
                 "1,2,3", "1 2 3 # c", "+1 2 3", "1 2 3e", "1 2 nan", "1 2 inf", "1 2 1e400",
                 "1 2 x", "- 1 2", "1 2 3;", "0x1 2 3", "", "1.5 .5 5.");
    std::vector<double> g;
    double v[3] = {};
    const bool fast = parse_plain_fields(line, 3, v);
    if (fast) { // every line it accepts, the general path reads the same
        REQUIRE(general(line, 3, g));
        for (int c = 0; c < 3; ++c) {
            CHECK(v[c] == g[static_cast<std::size_t>(c)]);
            CHECK(std::signbit(v[c]) == std::signbit(g[static_cast<std::size_t>(c)]));
        }
    }
    const bool plain = line.find_first_of(",;#%+") == std::string::npos;
    if (plain && general(line, 3, g)) // plain lines the general path accepts are fast
        CHECK(fast);
}
