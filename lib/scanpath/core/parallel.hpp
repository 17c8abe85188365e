// parallel.hpp: the two ways the stages use more than one core, with a worker's exception
// carried back to the caller instead of ending the process.
#pragma once

#include <exception>
#include <thread>
#include <vector>

namespace scanpath {

// first() on this thread while second() runs on another; both have finished when this
// returns. An exception of either is rethrown (first's when both throw).
template <class First, class Second> void run_side_by_side(First&& first, Second&& second) {
    std::exception_ptr error;
    std::thread worker([&] {
        try {
            second();
        } catch (...) {
            error = std::current_exception();
        }
    });
    try {
        first();
    } catch (...) {
        worker.join();
        throw;
    }
    worker.join();
    if (error)
        std::rethrow_exception(error);
}

// body(id) for id = 0 .. n - 1, each on a thread of its own (n <= 1: body(0) on this one);
// all have finished when this returns. The exception of the lowest id that threw is rethrown.
template <class Body> void run_threads(unsigned n, Body&& body) {
    if (n <= 1) {
        body(0u);
        return;
    }
    std::vector<std::exception_ptr> errors(n);
    std::vector<std::thread> pool;
    pool.reserve(n);
    try {
        for (unsigned id = 0; id < n; ++id)
            pool.emplace_back([&errors, &body, id] {
                try {
                    body(id);
                } catch (...) {
                    errors[id] = std::current_exception();
                }
            });
    } catch (...) { // a thread could not be started: finish the others first
        for (auto& t : pool)
            t.join();
        throw;
    }
    for (auto& t : pool)
        t.join();
    for (auto& e : errors)
        if (e)
            std::rethrow_exception(e);
}

} // namespace scanpath
