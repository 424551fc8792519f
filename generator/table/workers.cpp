#include "workers.hpp"

#include "../io/input_error.hpp"
#include "parallel_for.hpp"
#ifdef PROPLOAD_WITH_MPI
#include "mpi_context.hpp"
#endif

#include <exception>
#include <vector>

namespace propload {

namespace {

void run_on_threads(std::size_t count, std::size_t width, int threads,
                    const std::function<void(std::size_t, double*)>& compute,
                    const std::function<void(std::size_t, const double*)>& deliver) {
    parallel_for(count, threads, [&](std::size_t k) {
        std::vector<double> values(width);
        compute(k, values.data());
        deliver(k, values.data());
    });
}

} // namespace

Workers::Workers(int threads, const TableWriter::Parallel* parallel)
    : threads_(threads), parallel_(parallel) {}

#ifdef PROPLOAD_WITH_MPI

bool Workers::writes_files() const {
    return !parallel_ || parallel_->rank == 0;
}

bool Workers::all(bool ok) const {
    if (!parallel_) return ok;
    int value = ok ? 1 : 0;
    MPI_Allreduce(MPI_IN_PLACE, &value, 1, MPI_INT, MPI_MIN, parallel_->communicator);
    return value == 1;
}

void Workers::run(std::size_t count, std::size_t width,
                  const std::function<void(std::size_t, double*)>& compute,
                  const std::function<void(std::size_t, const double*)>& deliver) const {
    if (!parallel_ || parallel_->size < 2)
        return run_on_threads(count, width, threads_, compute, deliver);
    const auto size = static_cast<std::size_t>(parallel_->size),
               rank = static_cast<std::size_t>(parallel_->rank);
    const std::size_t per_rank = (count + size - 1) / size;
    const std::size_t mine = rank < count ? (count - rank + size - 1) / size : 0;
    std::vector<double> local(per_rank * width, 0.0);
    std::string failure;
    try {
        parallel_for(mine, threads_,
                     [&](std::size_t i) { compute(rank + i * size, local.data() + i * width); });
    } catch (const std::exception& e) {
        failure = e.what();
    }
    if (!all(failure.empty()))
        throw InputError(failure.empty() ? "another MPI rank failed (its message is above)"
                                         : failure);
    std::vector<double> every(per_rank * width * size);
    MPI_Allgather(local.data(), static_cast<int>(per_rank * width), MPI_DOUBLE, every.data(),
                  static_cast<int>(per_rank * width), MPI_DOUBLE, parallel_->communicator);
    for (std::size_t k = 0; k < count; ++k)
        deliver(k, every.data() + ((k % size) * per_rank + k / size) * width);
}

#else

bool Workers::writes_files() const {
    return true;
}

bool Workers::all(bool ok) const {
    return ok;
}

void Workers::run(std::size_t count, std::size_t width,
                  const std::function<void(std::size_t, double*)>& compute,
                  const std::function<void(std::size_t, const double*)>& deliver) const {
    (void)parallel_;
    run_on_threads(count, width, threads_, compute, deliver);
}

#endif

} // namespace propload
