#include "scanpath/cli/phase_progress.hpp"

#include <chrono>
#include <cstdio>

namespace scanpath::cli {

namespace {

double seconds_now() {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}

} // namespace

PhaseProgress::PhaseProgress(bool enabled, std::string tool)
    : enabled_(enabled), tool_(std::move(tool)) {
    if (enabled_)
        thread_ = std::thread([this] { display_loop(); });
}

PhaseProgress::~PhaseProgress() {
    if (!thread_.joinable())
        return;
    {
        std::lock_guard<std::mutex> lk(m_);
        stop_ = true;
    }
    cv_.notify_all();
    thread_.join();
    if (drawn_)
        std::fprintf(stderr, "\r\033[K");
}

ProgressFn PhaseProgress::callback() {
    if (!enabled_)
        return {};
    return [this](const char* phase, std::uint64_t done, std::uint64_t total) {
        set(phase, done, total);
    };
}

void PhaseProgress::set(const char* phase, std::uint64_t done, std::uint64_t total) {
    if (phase != phase_.load(std::memory_order_relaxed)) {
        std::lock_guard<std::mutex> lk(m_);
        phase_start_ = seconds_now();
        phase_.store(phase, std::memory_order_relaxed);
    }
    done_.store(done, std::memory_order_relaxed);
    total_.store(total, std::memory_order_relaxed);
}

void PhaseProgress::display_loop() {
    std::unique_lock<std::mutex> lk(m_);
    while (!cv_.wait_for(lk, std::chrono::milliseconds(500), [this] { return stop_; }))
        draw_line();
}

// Called with m_ held.
void PhaseProgress::draw_line() {
    const char* phase = phase_.load(std::memory_order_relaxed);
    if (!phase)
        return;
    const std::uint64_t done = done_.load(std::memory_order_relaxed);
    const std::uint64_t total = total_.load(std::memory_order_relaxed);
    // "\r\033[K": back to the line start and clear it (a longer earlier line, the input
    // reader's progress).
    if (total)
        std::fprintf(stderr, "\r\033[K%s: %s %3.0f%%", tool_.c_str(), phase,
                     100.0 * static_cast<double>(done) / static_cast<double>(total));
    else
        std::fprintf(stderr, "\r\033[K%s: %s %.0f s", tool_.c_str(), phase,
                     seconds_now() - phase_start_);
    std::fflush(stderr);
    drawn_ = true;
}

} // namespace scanpath::cli
