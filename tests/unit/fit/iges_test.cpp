#include "scanpath/fit/iges.hpp"
#include "scanpath/fit/lsq_fit.hpp"
#include "scanpath/io/format_number.hpp"

#include <catch2/catch.hpp>

#include <sstream>

#include "unit/fit/fit_test_util.hpp"

using namespace scanpath::fit;

namespace {

std::vector<std::string> lines_of(const std::string& s) {
    std::vector<std::string> out;
    std::istringstream in(s);
    for (std::string l; std::getline(in, l);)
        out.push_back(l);
    return out;
}

// The fields of the records of one section (columns 1 … width), split at ',' and ';'.
std::vector<std::string> section_fields(const std::vector<std::string>& lines, char section,
                                        std::size_t width) {
    std::string data;
    for (const auto& l : lines)
        if (l[72] == section)
            data += l.substr(0, width);
    std::vector<std::string> f;
    std::string cur;
    for (std::size_t k = 0; k < data.size(); ++k) {
        const char c = data[k];
        if (c == 'H' && !cur.empty() && cur.find_first_not_of("0123456789 ") == std::string::npos) {
            const std::size_t n = std::stoul(cur);
            f.push_back(data.substr(k + 1, n));
            k += n;
            cur.clear();
            while (k + 1 < data.size() && data[k + 1] != ',' && data[k + 1] != ';')
                ++k;
            ++k; // the delimiter
            continue;
        }
        if (c == ',' || c == ';') {
            const auto b = cur.find_first_not_of(' ');
            f.push_back(b == std::string::npos ? ""
                                               : cur.substr(b, cur.find_last_not_of(' ') - b + 1));
            cur.clear();
            if (c == ';')
                break;
            continue;
        }
        cur += c;
    }
    return f;
}

double num(const std::string& s) {
    double v = 0;
    REQUIRE(scanpath::io::parse_double(s, v));
    return v;
}

} // namespace

TEST_CASE("write_iges: 80-column records, sections in order, exact Terminate counts", "[fit]") {
    const Surface s = testing::random_surface(8, 8, 3, 3, Domain{0, 0, 79.9, 79.9}, 3, true);
    const auto lines = lines_of(write_iges(s, cad_unit("mm"), "piston"));
    std::string order;
    int counts[256] = {};
    for (const auto& l : lines) {
        REQUIRE(l.size() == 80);
        const char sec = l[72];
        if (order.empty() || order.back() != sec)
            order += sec;
        ++counts[static_cast<unsigned char>(sec)];
        CHECK(std::stoi(l.substr(73)) == counts[static_cast<unsigned char>(sec)]);
    }
    CHECK(order == "SGDPT");
    CHECK(counts['D'] == 2);
    const std::string& t = lines.back();
    CHECK(t.substr(0, 32) == "S" + std::string(6, ' ') + "1" + "G" +
                                 std::string(7 - std::to_string(counts['G']).size(), ' ') +
                                 std::to_string(counts['G']) + "D      2P" +
                                 std::string(7 - std::to_string(counts['P']).size(), ' ') +
                                 std::to_string(counts['P']));
    // nothing after the terminating ';' of the parameter data (columns 1-64)
    for (const auto& l : lines)
        if (l[72] == 'P') {
            const auto semi = l.find(';');
            if (semi != std::string::npos && semi < 64)
                CHECK(l.substr(semi + 1, 64 - semi - 1).find_first_not_of(' ') ==
                      std::string::npos);
            CHECK(l.substr(64, 8) == "       1");
        }
}

TEST_CASE("write_iges: the Global section's Hollerith strings and units", "[fit]") {
    const Surface s = testing::random_surface(5, 5, 3, 3, Domain{0, 0, 10, 10}, 1);
    for (const auto& [u, flag, name] : {std::tuple{"mm", 2, "MM"}, std::tuple{"in", 1, "IN"},
                                        std::tuple{"m", 6, "M"}, std::tuple{"um", 9, "UM"}}) {
        const auto g = section_fields(lines_of(write_iges(s, cad_unit(u), "part-1")), 'G', 72);
        REQUIRE(g.size() == 25);
        CHECK(g[0] == ",");
        CHECK(g[1] == ";");
        CHECK(g[2] == "part-1");
        CHECK(g[3] == "part-1.igs");
        CHECK(g[13] == std::to_string(flag));
        CHECK(g[14] == name);
        CHECK(g[17] == "19700101.000000");
        CHECK(g[22] == "11"); // IGES 5.3
    }
}

TEST_CASE("write_iges: entity 128 parameters read back to the same surface, bit for bit", "[fit]") {
    const bool rational = GENERATE(false, true);
    const Surface s = testing::random_surface(7, 9, 3, 2, Domain{-12.5, 3, 79.9, 41}, 8, rational);
    const auto f = section_fields(lines_of(write_iges(s, cad_unit("mm"), "x")), 'P', 64);
    REQUIRE(f[0] == "128");
    const int k1 = std::stoi(f[1]), k2 = std::stoi(f[2]), m1 = std::stoi(f[3]),
              m2 = std::stoi(f[4]);
    REQUIRE(k1 == 6);
    REQUIRE(k2 == 8);
    REQUIRE(m1 == 3);
    REQUIRE(m2 == 2);
    CHECK(f[7] == (rational ? "0" : "1"));
    std::size_t at = 10;
    Surface r;
    r.p = m1;
    r.q = m2;
    r.n = k1 + 1;
    r.m = k2 + 1;
    for (int k = 0; k < k1 + m1 + 2; ++k)
        r.U.push_back(num(f[at++]));
    for (int k = 0; k < k2 + m2 + 2; ++k)
        r.V.push_back(num(f[at++]));
    r.w.resize(static_cast<std::size_t>(r.n * r.m));
    r.ctrl.resize(r.w.size());
    for (int j = 0; j < r.m; ++j)
        for (int i = 0; i < r.n; ++i)
            r.w[static_cast<std::size_t>(i * r.m + j)] = num(f[at++]);
    for (int j = 0; j < r.m; ++j)
        for (int i = 0; i < r.n; ++i) {
            auto& c = r.ctrl[static_cast<std::size_t>(i * r.m + j)];
            c.x = num(f[at++]);
            c.y = num(f[at++]);
            c.z = num(f[at++]);
        }
    CHECK(f[at] == "0.0");
    CHECK(f[at + 1] == "1.0");
    CHECK(f.size() == at + 4);
    CHECK(r.U == s.U);
    CHECK(r.V == s.V);
    CHECK(r.w == s.w);
    for (std::size_t k = 0; k < s.ctrl.size(); ++k) {
        CHECK(r.ctrl[k].x == s.ctrl[k].x);
        CHECK(r.ctrl[k].y == s.ctrl[k].y);
        CHECK(r.ctrl[k].z == s.ctrl[k].z);
    }
}

TEST_CASE("cad_real: a decimal point always, upper-case exponent, lossless", "[fit]") {
    CHECK(cad_real(1) == "1.0");
    CHECK(cad_real(0) == "0.0");
    CHECK(cad_real(-0.0) == "0.0");
    CHECK(cad_real(0.25) == "0.25");
    CHECK(cad_real(1e-5) == "1.0E-05");
    CHECK(cad_real(-2.5e300) == "-2.5E+300");
    for (double v : {0.1, 1.0 / 3, 79.9, 1e-300, 123456789012345678.0}) {
        double back = 0;
        REQUIRE(scanpath::io::parse_double(cad_real(v), back));
        CHECK(back == v);
    }
    CHECK_THROWS(cad_unit("furlong"));
}
