// progress.hpp: how a long computation tells its tool where it is (for a progress display on
// stderr; never in data or reports).
//
// A ProgressFn is called with a phase name (a string literal: its address identifies the
// phase), the work done and the total (0 when unknown). It must be cheap: the caller may call
// it in a loop, from the thread that runs the computation only. An empty ProgressFn is a no-op.
#pragma once

#include <cstdint>
#include <functional>

namespace scanpath {

using ProgressFn = std::function<void(const char* phase, std::uint64_t done, std::uint64_t total)>;

// Calls `fn` when set.
inline void report_progress(const ProgressFn& fn, const char* phase, std::uint64_t done = 0,
                            std::uint64_t total = 0) {
    if (fn)
        fn(phase, done, total);
}

} // namespace scanpath
