#include "scanpath/cli/phase_progress.hpp"

#include <catch2/catch.hpp>

using namespace scanpath;

TEST_CASE("PhaseProgress: disabled gives no callback, enabled one that takes phases", "[cli]") {
    {
        cli::PhaseProgress off(false, "tool");
        CHECK(!off.callback());
        report_progress(off.callback(), "phase", 1, 2); // a no-op
    }
    {
        cli::PhaseProgress on(true, "tool");
        const ProgressFn fn = on.callback();
        REQUIRE(fn);
        for (std::uint64_t i = 0; i < 1000; ++i)
            fn(i < 500 ? "first" : "second", i, 1000);
    } // the display thread stops and joins here
    SUCCEED();
}
