#pragma once
// The model evaluations of a format 2 generation, appended to OUT.progress as they are made, so
// that `propload generate --resume` after a kill, a crash or a full disk recomputes none of them
// (the table itself is written whole at the end, cross_flow_writer.hpp). Removed when the table
// is in place.
//
// Layout (native byte order; the file never leaves the machine that writes it): the header
// "PLV2PROG", 64 hex digits of the SHA-256 of what decides the values (case, grid, options),
// '\n'; then records: u8 kind (1 steady sample, 2 unsteady node), f64 key[3] (J_axial, pitch,
// J_cross), and for kind 1: f64 coefficients[6], u8 converged, u8 stalled; for kind 2: u32
// frequency count n, f64 d_alpha[n][6][2], f64 d_beta[n][6][2], u8 status[n]. A truncated last
// record (the kill) is ignored; a header of other inputs starts the log afresh.
#include "cross_flow_tables.hpp"

#include <complex>
#include <cstdio>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace propload {

struct UnsteadyNode {
    std::vector<std::complex<double>> d_alpha, d_beta; // [freq][6]
    std::vector<std::uint8_t> status;                  // [freq]
};

class ProgressLog {
  public:
    // resume: read what a log at path holds for the same identity (else start afresh). An empty
    // path keeps the evaluations in memory only; so does writable = false (the MPI ranks but the
    // first read the log, and leave the writing to rank 0).
    ProgressLog(std::string path, const std::string& identity, bool resume, bool writable = true);
    ProgressLog(const ProgressLog&) = delete;
    ProgressLog& operator=(const ProgressLog&) = delete;
    ~ProgressLog();

    std::map<NodeKey, ReferenceSample>& steady() { return steady_; }
    const std::map<NodeKey, UnsteadyNode>& unsteady() const { return unsteady_; }
    std::size_t records_read() const { return records_read_; }

    // Thread-safe: kept, and written through to the file (flushed). Throws InputError when the
    // write fails.
    void append(const NodeKey& key, const ReferenceSample& sample);
    void append(const NodeKey& key, const UnsteadyNode& node);
    void remove(); // the table is in place: the log is no longer needed

  private:
    void write(const std::vector<unsigned char>& record);
    std::string path_;
    std::FILE* file_ = nullptr;
    std::mutex lock_;
    std::map<NodeKey, ReferenceSample> steady_;
    std::map<NodeKey, UnsteadyNode> unsteady_;
    std::size_t records_read_ = 0;
};

} // namespace propload
