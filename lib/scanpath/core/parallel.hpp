// parallel.hpp: the ways the stages use more than one core, with a worker's exception
// carried back to the caller instead of ending the process.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <mutex>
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

// A stream of items: read(item) -> bool on this thread, work(item, worker) on `workers`
// threads of their own (worker = 0 .. workers - 1, for per-thread scratch), write(item) on
// this thread in reading order; at most `depth` items in flight. workers == 0: read, work,
// write one item at a time on this thread. The output does not depend on the number of
// workers. An exception stops the stream: read's or write's at once, else the first worker
// exception in item order (the items before it are written).
template <class T, class Read, class Work, class Write>
void ordered_pipeline(unsigned workers, std::size_t depth, Read&& read, Work&& work,
                      Write&& write) {
    if (workers == 0) {
        T item;
        while (read(item)) {
            work(item, 0u);
            write(item);
        }
        return;
    }
    struct Slot {
        T item;
        bool taken = false, done = false;
        std::exception_ptr error;
    };
    std::deque<Slot> q;   // in reading order; a slot stays put until written
    std::size_t next = 0; // the first slot not taken by a worker
    bool closing = false;
    std::mutex mu;
    std::condition_variable to_work, to_write;
    auto worker = [&](unsigned id) {
        std::unique_lock<std::mutex> lock(mu);
        for (;;) {
            to_work.wait(lock, [&] { return closing || next < q.size(); });
            if (next >= q.size())
                return; // closing, nothing left
            Slot& s = q[next++];
            s.taken = true;
            lock.unlock();
            try {
                work(s.item, id);
            } catch (...) {
                s.error = std::current_exception();
            }
            lock.lock();
            s.done = true;
            to_write.notify_one();
        }
    };
    std::vector<std::thread> pool;
    auto stop = [&] {
        {
            std::lock_guard<std::mutex> lock(mu);
            closing = true;
        }
        to_work.notify_all();
        for (auto& t : pool)
            t.join();
    };
    try {
        for (unsigned id = 0; id < workers; ++id)
            pool.emplace_back(worker, id);
        bool eof = false;
        std::unique_lock<std::mutex> lock(mu);
        for (;;) {
            while (!q.empty() && q.front().done) {
                if (q.front().error)
                    std::rethrow_exception(q.front().error);
                lock.unlock();
                write(q.front().item);
                lock.lock();
                q.pop_front();
                --next;
            }
            if (eof && q.empty())
                break;
            if (!eof && q.size() < depth) {
                lock.unlock();
                T item;
                const bool got = read(item);
                lock.lock();
                if (got) {
                    q.emplace_back();
                    q.back().item = std::move(item);
                    to_work.notify_one();
                } else {
                    eof = true;
                }
                continue;
            }
            to_write.wait(lock, [&] { return q.front().done; });
        }
    } catch (...) {
        stop();
        throw;
    }
    stop();
}

} // namespace scanpath
