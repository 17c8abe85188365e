// phase_progress.hpp: a progress line on stderr for the compute phases of a tool
// ("trim-boundary: classifying faces 12 s", "mesh-compare: distances A→B 42%").
//
// A display thread redraws the line every 0.5 s while a phase runs, so a phase without inner
// progress calls still shows that it is working (its elapsed time); the line is cleared when
// the object is destroyed. Disabled (no thread, the
// callback does nothing) unless `enabled` (Context::progress_enabled: a terminal or --progress,
// and not -q).
// Determinism: writes only to stderr; the computation does not depend on it.
#pragma once

#include "scanpath/core/progress.hpp"

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <string>
#include <thread>

namespace scanpath::cli {

class PhaseProgress {
public:
    PhaseProgress(bool enabled, std::string tool);
    ~PhaseProgress();
    PhaseProgress(const PhaseProgress&) = delete;
    PhaseProgress& operator=(const PhaseProgress&) = delete;

    // The callback to hand to the computation (valid while this object lives); empty when
    // disabled.
    ProgressFn callback();

private:
    void set(const char* phase, std::uint64_t done, std::uint64_t total);
    void display_loop();
    void draw_line();

    bool enabled_;
    std::string tool_;
    std::mutex m_;
    std::condition_variable cv_;
    bool stop_ = false;
    std::atomic<const char*> phase_{nullptr};
    std::atomic<std::uint64_t> done_{0}, total_{0};
    double phase_start_ = 0; // under m_
    bool drawn_ = false;
    std::thread thread_;
};

} // namespace scanpath::cli
