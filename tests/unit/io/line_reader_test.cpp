#include "scanpath/core/errors.hpp"
#include "scanpath/io/line_reader.hpp"

#include <catch2/catch.hpp>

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
