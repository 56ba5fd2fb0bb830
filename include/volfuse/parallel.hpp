// Work split over threads, for the CPU paths (reference renderer, cell image,
// pre-integration, procedural volumes).
#pragma once

#include <algorithm>
#include <cstddef>
#include <functional>
#include <thread>
#include <vector>

namespace volfuse {

// Threads to use for `jobs` independent jobs: `requested`, or one per hardware thread when
// it is 0, at least 1 and at most `jobs`.
inline unsigned worker_count(unsigned requested, std::size_t jobs) {
    const unsigned want = requested ? requested : std::thread::hardware_concurrency();
    return unsigned(std::clamp<std::size_t>(want, 1, std::max<std::size_t>(jobs, 1)));
}

// Runs work(i) for every i in [0, count): i = 0 on the calling thread, the others on new
// threads; returns when all have finished. `work` must not throw.
inline void run_on_threads(unsigned count, const std::function<void(unsigned)>& work) {
    std::vector<std::thread> threads;
    for (unsigned i = 1; i < count; ++i)
        threads.emplace_back(work, i);
    work(0);
    for (std::thread& t : threads)
        t.join();
}

} // namespace volfuse
