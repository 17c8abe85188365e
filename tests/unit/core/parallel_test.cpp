// parallel_test.cpp: run_side_by_side and run_threads run everything and carry exceptions back.
#include "scanpath/core/parallel.hpp"

#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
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

TEST_CASE("ordered_pipeline: every item worked once, written in reading order", "[core]") {
    for (unsigned workers : {0u, 1u, 3u})
        for (std::size_t depth : {std::size_t{1}, std::size_t{4}}) {
            int next = 0;
            std::vector<int> written;
            std::atomic<int> worked{0}, bad_id{0};
            ordered_pipeline<int>(
                workers, depth,
                [&](int& v) {
                    if (next == 200)
                        return false;
                    v = next++;
                    return true;
                },
                [&](int& v, unsigned id) {
                    if (id >= std::max(1u, workers)) // (no Catch2 assertions on other threads)
                        ++bad_id;
                    if (v % 7 == 0) // uneven work: later items finish first
                        std::this_thread::sleep_for(std::chrono::microseconds(200));
                    v = v * 3;
                    ++worked;
                },
                [&](int& v) { written.push_back(v); });
            REQUIRE(written.size() == 200);
            CHECK(worked == 200);
            CHECK(bad_id == 0);
            for (int k = 0; k < 200; ++k)
                CHECK(written[static_cast<std::size_t>(k)] == 3 * k);
        }
}

TEST_CASE("ordered_pipeline: a worker's exception stops the stream after the items before it",
          "[core]") {
    for (unsigned workers : {0u, 1u, 2u}) {
        int next = 0;
        std::vector<int> written;
        CHECK_THROWS_WITH(ordered_pipeline<int>(
                              workers, 3,
                              [&](int& v) {
                                  if (next == 50)
                                      return false;
                                  v = next++;
                                  return true;
                              },
                              [&](int& v, unsigned) {
                                  if (v == 17)
                                      throw std::runtime_error("item 17");
                              },
                              [&](int& v) { written.push_back(v); }),
                          "item 17");
        REQUIRE(written.size() == 17);
        CHECK(written.back() == 16);
    }
    // read's and write's exceptions too
    int n = 0;
    CHECK_THROWS_WITH(ordered_pipeline<int>(
                          2, 4,
                          [&](int& v) {
                              if (n == 5)
                                  throw std::runtime_error("read");
                              v = n++;
                              return true;
                          },
                          [](int&, unsigned) {}, [](int&) {}),
                      "read");
    n = 0;
    CHECK_THROWS_WITH(ordered_pipeline<int>(
                          2, 4,
                          [&](int& v) {
                              v = n++;
                              return n <= 100;
                          },
                          [](int&, unsigned) {},
                          [](int& v) {
                              if (v == 3)
                                  throw std::runtime_error("write");
                          }),
                      "write");
}
