#pragma once
// body(k) for every k in [0, count) on `threads` threads, k handed out in order (dynamic
// scheduling). The first exception a body throws stops the handing out and is rethrown here
// once every thread has finished; a thread's exception never reaches std::terminate.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace propload {

template <class Body>
void parallel_for(std::size_t count, int threads, Body&& body) {
    std::atomic<std::size_t> next{0};
    std::exception_ptr failure;
    std::mutex failure_lock;
    std::vector<std::thread> pool;
    for (int t = 0; t < std::max(threads, 1); ++t) {
        pool.emplace_back([&] {
            try {
                for (std::size_t k; (k = next++) < count;)
                    body(k);
            } catch (...) {
                std::lock_guard lock(failure_lock);
                if (!failure) failure = std::current_exception();
                next = count;
            }
        });
    }
    for (auto& t : pool)
        t.join();
    if (failure) std::rethrow_exception(failure);
}

} // namespace propload
