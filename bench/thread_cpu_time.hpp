#pragma once
// The CPU time of the calling thread, in seconds: a loaded machine lengthens wall-clock time, not
// this, so the benchmarks measure with it.
#include <ctime>

namespace propload::bench {

inline double thread_cpu_seconds() {
    timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

} // namespace propload::bench
