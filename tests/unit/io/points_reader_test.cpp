#include "scanpath/core/errors.hpp"
#include "scanpath/io/points_reader.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>

#include "support/temp_file.hpp"

using namespace scanpath;
using namespace scanpath::io;

namespace {
using scanpath::testing::temp_file;
PointsReadResult read_str(const std::string& s, PointsReadOptions o = {}) {
    const auto f = temp_file(s);
    LineReader r(f);
    auto res = read_points(r, o);
    std::remove(f.c_str());
    return res;
}
std::string error_of(const std::string& s) {
    try {
        read_str(s);
    } catch (const InputError& e) {
        return e.where() + ": " + e.what();
    }
    return "";
}
} // namespace

TEST_CASE("read_points: separators, comments, CRLF, title line, extra columns", "[io]") {
    auto r = read_str("X;Y;Z\r\n# c\n1;2;3\r\n\n4,5,6,7\n% x\n7\t8 9 # tail\n");
    REQUIRE(r.points.size() == 3);
    CHECK(r.points[1][2] == 6);
    CHECK(r.title_lines == 1);
    CHECK(r.comment_lines == 2);
    CHECK(r.extra_column_rows == 1);
    CHECK(r.points[2][0] == 7);
}

TEST_CASE("read_points: named columns", "[io]") {
    PointsReadOptions o;
    o.columns = {"id", "z", "x", "y"};
    auto r = read_str("1 10 20 30\n", o);
    REQUIRE(r.points.size() == 1);
    CHECK(r.points[0][0] == 20);
    CHECK(r.points[0][2] == 10);
    o.columns = {"x", "x", "z"};
    CHECK_THROWS_AS(read_str("1 2 3\n", o), UsageError);
}

TEST_CASE("read_points: located errors", "[io]") {
    const auto e1 = error_of("1 2 3\n1 2\n");
    CHECK(e1.find(":2: expected 3 columns (x y z), found 2") != std::string::npos);
    const auto e2 = error_of("1 2 3\n1 b 3\n");
    CHECK(e2.find(":2: column 2 (y): not a number: 'b'") != std::string::npos);
    CHECK(error_of("1 2 nan\n").find("not a finite number") != std::string::npos);
    CHECK(error_of("1 2 inf\n").find("not a finite number") != std::string::npos);
    CHECK(error_of("1 2 3\n4 5 1e999\n").find(":2:") != std::string::npos);
    CHECK(error_of("1 2 3\n1e200 0 0\n").find(":2: column 1 (x): value out of range") !=
          std::string::npos);
    // subnormal and other tiny magnitudes: products in the predicates would underflow
    CHECK(error_of("1 2 3\n1 5e-324 0\n").find(":2: column 2 (y): value out of range") !=
          std::string::npos);
    CHECK(error_of("1 2 3\n0 -0 1e-100\n").empty());
    CHECK(error_of("").empty());
    CHECK(read_str("").points.empty());
}

namespace {
// read_points and read_points_parallel (forced: min_bytes 1) on the same text: the points,
// the counts, or the error with its file:line.
std::string outcome(const std::string& s, bool parallel) {
    const auto f = temp_file(s);
    std::string out;
    try {
        LineReader r(f);
        const auto res = parallel ? read_points_parallel(r, {}, 1) : read_points(r, {});
        out = std::to_string(res.lines) + " " + std::to_string(res.comment_lines) + " " +
              std::to_string(res.blank_lines) + " " + std::to_string(res.title_lines) + " " +
              std::to_string(res.segment_lines) + " " + std::to_string(res.extra_column_rows);
        for (const auto& p : res.points)
            out += "|" + std::to_string(p[0]) + "," + std::to_string(p[1]) + "," +
                   std::to_string(p[2]);
    } catch (const InputError& e) {
        out = e.where() + ": " + e.what();
        const auto at = out.find(f);
        if (at != std::string::npos)
            out.replace(at, f.size(), "F");
    }
    std::remove(f.c_str());
    return out;
}
} // namespace

TEST_CASE("read_points_parallel: the same points, counts and errors as read_points", "[io]") {
    std::string body;
    for (int i = 0; i < 200; ++i)
        body += std::to_string(i) + " " + std::to_string(2 * i) + " 0.5\n";
    const std::vector<std::string> cases = {
        body,
        "x y z\n" + body + "# c\n\n> seg\n" + body + "1 2 3 4\r\n7 8 9", // title, CRLF, no \n
        body + "oops 1 2\n" + body,                                      // error in the 1st half
        body + body + "1 2\n" + body,                                    // error in the 2nd half
        "1 2\n" + body + body + "a b c\n",                               // errors in both halves
        std::string(6000, '#') + "\n" + "x y z\n" + body, // head all comment: title in the tail
        "x y z\n" + std::string(6000, '#') + "\nx y z\n" + body, // a title line only once
        "\n\n\n",
        "",
    };
    for (const auto& c : cases) {
        INFO(c.substr(0, 60));
        const std::string seq = outcome(c, false);
        CHECK(outcome(c, true) == seq);
    }
    CHECK(outcome(body + body + "1 2\n" + body, true) ==
          "F:401: expected 3 columns (x y z), found 2");
}
