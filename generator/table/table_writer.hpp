#pragma once
// Writes table format version 1 (schemas/table-v1.md) with HDF5's C API: created complete with
// its axes, attributes and empty (status 0) datasets, then filled row by row, each row a chunk
// written and flushed as it is done, so that a killed run leaves a readable file whose status
// says what is missing and whose root attribute `complete` is 0.
//
// A row is one (J, pitch, alpha): the steady coefficients over all beta, and the unsteady
// derivatives over all freq (which share the steady solution at beta = 0).
#include "grid_spec.hpp"

#include <complex>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace propload {

struct TableProvenance {
    std::string program_version, creation_time;
    std::string case_name, case_path, case_xml, case_sha256;
    std::string grid_path, grid_xml, grid_sha256;
    std::string options_json;
    double blade_angle_075_at_zero_pitch_rad = 0.0;
};

struct TableContents {
    // Row-major over rows (J, pitch, alpha), then beta or freq, then the 6 components.
    std::vector<double> steady;
    std::vector<std::uint8_t> steady_status;
    std::vector<std::complex<double>> d_alpha, d_beta;
    std::vector<std::uint8_t> unsteady_status;
};

struct ErrorEstimate {
    int samples = 0;
    double max[6] = {}, rms[6] = {};                   // absolute
    double relative_max[6] = {}, relative_rms[6] = {}; // over the component's range in the table
};

class TableWriter {
  public:
    struct Parallel; // MPI communicator, in MPI builds

    // create: a new file (replacing any; removed again when it cannot be made whole, and the
    // InputError does not name it: the caller does). resume: an
    // existing file of the same case, grid and options (checked by SHA-256), whose contents are
    // read back. Throws InputError.
    static TableWriter create(const std::string& path, const GridSpec& grid,
                              const TableProvenance& provenance,
                              const Parallel* parallel = nullptr);
    static TableWriter resume(const std::string& path, const GridSpec& grid,
                              const TableProvenance& provenance, TableContents& contents,
                              const Parallel* parallel = nullptr);
    TableWriter(TableWriter&&) noexcept;
    ~TableWriter();

    // Writes one row (row = (iJ * npitch + ipitch) * nalpha + ialpha) from contents and flushes.
    // In an MPI build every rank calls it together (collective), with row < 0 for no row.
    void write_row(long row, const TableContents& contents);
    void write_error_estimate(const char* dataset, const ErrorEstimate& estimate);
    void mark_complete();
    void close(); // throws InputError when the last writes fail

  private:
    struct Impl;
    explicit TableWriter(std::unique_ptr<Impl> impl);
    static TableWriter create_unchecked(const std::string& path, const GridSpec& grid,
                                        const TableProvenance& provenance,
                                        const Parallel* parallel);
    std::unique_ptr<Impl> impl_;
};

std::size_t row_count(const GridSpec& grid);

// A file whose writes failed (full disk, ulimit -f) or whose structures are damaged cannot be
// closed, and HDF5's exit handler then crashes or reports an "infinite loop closing library"
// closing it again. propload closes every file it opens itself, so the handler is not
// registered. Effective only before HDF5's first call: the CLI calls it first.
void without_hdf5_exit_handler();

} // namespace propload
