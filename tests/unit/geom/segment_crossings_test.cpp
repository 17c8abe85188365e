#include "scanpath/geom/segment_crossings.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <set>

using namespace scanpath::geom;

TEST_CASE("find_segment_crossings: equals brute force on random segments", "[geom]") {
    const auto seed = GENERATE(range(1, 21));
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
    auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
    std::vector<std::array<double, 2>> xy;
    std::vector<Seg> segs;
    const int n = 300;
    for (int i = 0; i < n; ++i) {
        const double x = u() * 10, y = u() * 10;
        const double len = (i % 10 == 0) ? 5 : 0.5;
        const double a = u() * 6.283185307179586;
        xy.push_back({x, y});
        xy.push_back({x + len * std::cos(a), y + len * std::sin(a)});
        segs.push_back({static_cast<std::uint32_t>(2 * i), static_cast<std::uint32_t>(2 * i + 1)});
    }
    // a few touching configurations: an endpoint exactly on another segment
    xy.push_back({0, 0});
    xy.push_back({4, 4});
    xy.push_back({2, 2});
    xy.push_back({2, 5});
    segs.push_back({2 * n, 2 * n + 1});
    segs.push_back({2 * n + 2, 2 * n + 3});
    std::set<std::pair<std::uint32_t, std::uint32_t>> got, want;
    find_segment_crossings(xy, segs, {}, [&](std::uint32_t i, std::uint32_t j, CrossingKind) {
        REQUIRE(i < j);
        REQUIRE(got.insert({i, j}).second);
    });
    for (std::uint32_t i = 0; i < segs.size(); ++i)
        for (std::uint32_t j = i + 1; j < segs.size(); ++j) {
            CrossingKind k{};
            if (segments_intersect(xy[segs[i][0]], xy[segs[i][1]], xy[segs[j][0]], xy[segs[j][1]],
                                   k))
                want.insert({i, j});
        }
    CHECK(got == want);
    CHECK(want.count({static_cast<std::uint32_t>(n), static_cast<std::uint32_t>(n + 1)}) == 1);
}

TEST_CASE("segments_intersect: kinds", "[geom]") {
    CrossingKind k{};
    REQUIRE(segments_intersect({0, 0}, {2, 2}, {0, 2}, {2, 0}, k));
    CHECK(k == CrossingKind::Proper);
    REQUIRE(segments_intersect({0, 0}, {2, 0}, {1, 0}, {1, 5}, k));
    CHECK(k == CrossingKind::Touch);
    REQUIRE(segments_intersect({0, 0}, {2, 0}, {1, 0}, {3, 0}, k));
    CHECK(k == CrossingKind::Touch);
    CHECK_FALSE(segments_intersect({0, 0}, {1, 0}, {2, 0}, {3, 0}, k));
    CHECK_FALSE(segments_intersect({0, 0}, {1, 1}, {0, 1}, {0.4, 0.6000001}, k));
}

TEST_CASE("find_segment_crossings: few queries among many segments, brute force order", "[geom]") {
    // polylines (consecutive segments share endpoints: skipped) with long query segments; fewer
    // than one query per 16 segments takes the grid over the queries only
    const auto seed = GENERATE(range(1, 11));
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
    auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
    std::vector<std::array<double, 2>> xy;
    std::vector<Seg> segs;
    for (int line = 0; line < 40; ++line) {
        double x = u() * 2, y = line * 0.25 + u() * 0.1;
        const auto first = static_cast<std::uint32_t>(xy.size());
        xy.push_back({x, y});
        for (int k = 0; k < 60; ++k) {
            x += 0.15 + 0.05 * u();
            y += 0.1 * (u() - 0.5);
            xy.push_back({x, y});
            segs.push_back({first + k, first + k + 1});
        }
    }
    std::vector<std::uint32_t> query;
    for (int k = 0; k < 12; ++k) {
        const auto a = static_cast<std::uint32_t>(xy.size());
        xy.push_back({u() * 10, u() * 10});
        xy.push_back({u() * 10, u() * 10});
        query.push_back(static_cast<std::uint32_t>(segs.size()));
        segs.push_back({a, a + 1});
    }
    query.push_back(segs.size() / 3); // an ordinary segment as a query, and one twice
    query.push_back(query[2]);
    REQUIRE(query.size() * 16 < segs.size());
    std::vector<std::pair<std::uint32_t, std::uint32_t>> got, want;
    find_segment_crossings(xy, segs, query, [&](std::uint32_t i, std::uint32_t j, CrossingKind) {
        got.emplace_back(i, j);
    });
    for (std::uint32_t i : query)
        for (std::uint32_t j = 0; j < segs.size(); ++j) {
            const auto &s = segs[i], &t = segs[j];
            if (i == j || s[0] == t[0] || s[0] == t[1] || s[1] == t[0] || s[1] == t[1])
                continue;
            CrossingKind k{};
            if (segments_intersect(xy[s[0]], xy[s[1]], xy[t[0]], xy[t[1]], k))
                want.emplace_back(i, j);
        }
    CHECK(want.size() > 20);
    CHECK(got == want);
}
