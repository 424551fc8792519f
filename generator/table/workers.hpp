#pragma once
// Who computes the model evaluations of a format 2 generation: threads on this machine, or, in
// MPI builds, ranks, each computing every size-th item, with the results exchanged so that every
// rank holds all of them (and so takes the same decisions next: the breakpoint placement). An
// exception on any rank ends the run on every rank: none is left waiting for the others.
#include "table_writer.hpp"

#include <cstddef>
#include <functional>

namespace propload {

class Workers {
  public:
    Workers(int threads, const TableWriter::Parallel* parallel);

    // Rank 0, or a run without MPI: the one that writes the table and the progress log.
    bool writes_files() const;

    // compute(k, values) fills `width` doubles for item k; deliver(k, values) then runs for every
    // k on every rank (in the order of k with MPI; from the computing thread without).
    void run(std::size_t count, std::size_t width,
             const std::function<void(std::size_t, double*)>& compute,
             const std::function<void(std::size_t, const double*)>& deliver) const;

    // Whether ok holds on every rank.
    bool all(bool ok) const;

  private:
    int threads_;
    const TableWriter::Parallel* parallel_;
};

} // namespace propload
