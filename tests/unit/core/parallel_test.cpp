// parallel_test.cpp: run_side_by_side and run_threads run everything and carry exceptions back.
#include "scanpath/core/parallel.hpp"

#include <catch2/catch.hpp>

#include <atomic>
#include <stdexcept>
#include <string>
#include <vector>

using namespace scanpath;

TEST_CASE("run_side_by_side: both run; an exception of either reaches the caller", "[core]") {
    int a = 0, b = 0;
    run_side_by_side([&] { a = 1; }, [&] { b = 2; });
    CHECK(a == 1);
    CHECK(b == 2);
    CHECK_THROWS_WITH(run_side_by_side([] {}, [] { throw std::runtime_error("second"); }),
                      "second");
    CHECK_THROWS_WITH(run_side_by_side([] { throw std::runtime_error("first"); }, [] {}), "first");
    // both throw: the first's
    CHECK_THROWS_WITH(run_side_by_side([] { throw std::runtime_error("first"); },
                                       [] { throw std::runtime_error("second"); }),
                      "first");
}

TEST_CASE("run_threads: every id once; the lowest failing id's exception", "[core]") {
    for (unsigned n : {0u, 1u, 2u, 5u}) {
        std::vector<std::atomic<int>> seen(std::max(1u, n));
        run_threads(n, [&](unsigned id) { ++seen[id]; });
        for (auto& s : seen)
            CHECK(s.load() == 1);
    }
    CHECK_THROWS_WITH(run_threads(4,
                                  [](unsigned id) {
                                      if (id >= 2)
                                          throw std::runtime_error(std::to_string(id));
                                  }),
                      "2");
}
