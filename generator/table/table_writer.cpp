#include "table_writer.hpp"

#include "../io/input_error.hpp"
#include "file_digest.hpp"
#include "hdf5_attributes.hpp"
#include "hdf5_write.hpp"
#include "table_format_v1.hpp"

#include <hdf5.h>
#include <hdf5_hl.h>
#ifdef PROPLOAD_WITH_MPI
#include "mpi_context.hpp"
#endif

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <utility>

#include <unistd.h>

namespace propload {

namespace v1 = table_v1;

namespace {

using hdf5::check;
using hdf5::complex_type;
using hdf5::Id;
using hdf5::system_reason;
using hdf5::write_number_attribute;
using hdf5::write_string_attribute;

constexpr double not_a_number[2] = {std::numeric_limits<double>::quiet_NaN(),
                                    std::numeric_limits<double>::quiet_NaN()}; // real, or r and i

struct Shape {
    hsize_t n[4]; // J, pitch, alpha, beta|freq
};

} // namespace

struct TableWriter::Impl {
    Id file;
    std::string path;
    bool stores_digest = false; // the file has the digest block, and this process writes it
    Shape steady{}, unsteady{};
    bool has_steady = false, has_unsteady = false;
    Id dxpl{H5Pcreate(H5P_DATASET_XFER), H5Pclose};

    Id open(const char* name) const {
        return Id(H5Dopen2(file.get(), name, H5P_DEFAULT), H5Dclose);
    }

    // Writes values of one row [last][6] (or [last] for status) of a 5-D (or 4-D) dataset.
    void write_row_of(const char* name, long row, const Shape& s, bool per_component, hid_t memtype,
                      const void* data) const {
        Id d = open(name);
        Id space(H5Dget_space(d.get()), H5Sclose);
        const int rank = per_component ? 5 : 4;
        hsize_t count[5] = {1, 1, 1, s.n[3], 6};
        if (row < 0) {
            H5Sselect_none(space.get());
            const hsize_t one = 1;
            Id memory(H5Screate_simple(1, &one, nullptr), H5Sclose);
            H5Sselect_none(memory.get());
            check(H5Dwrite(d.get(), memtype, memory.get(), space.get(), dxpl.get(), data),
                  std::string("writing ") + name);
            return;
        }
        const hsize_t r = static_cast<hsize_t>(row);
        const hsize_t alpha = r % s.n[2], pitch = (r / s.n[2]) % s.n[1], J = r / (s.n[2] * s.n[1]);
        hsize_t start[5] = {J, pitch, alpha, 0, 0};
        check(H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr),
              "selecting a row");
        Id memory(H5Screate_simple(rank, count, nullptr), H5Sclose);
        check(H5Dwrite(d.get(), memtype, memory.get(), space.get(), dxpl.get(), data),
              std::string("writing ") + name);
    }
};

std::size_t row_count(const GridSpec& grid) {
    return grid.advance_ratio.size() * grid.pitch_rad.size() * grid.alpha_rad.size();
}

TableWriter::TableWriter(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
TableWriter::TableWriter(TableWriter&&) noexcept = default;
TableWriter::~TableWriter() {
    const rt::QuietHdf5Errors quiet; // a failed run closes its file without HDF5's error stack
    impl_.reset();
}

namespace {

hid_t file_access(const TableWriter::Parallel* parallel) {
    hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
#ifdef PROPLOAD_WITH_MPI
    if (parallel) H5Pset_fapl_mpio(fapl, parallel->communicator, MPI_INFO_NULL);
#else
    (void)parallel;
#endif
    return fapl;
}

void set_collective(hid_t dxpl, const TableWriter::Parallel* parallel) {
#ifdef PROPLOAD_WITH_MPI
    if (parallel) H5Pset_dxpl_mpio(dxpl, H5FD_MPIO_COLLECTIVE);
#else
    (void)dxpl;
    (void)parallel;
#endif
}

// With MPI, rank 0 writes the digest once every rank has closed the file.
bool writes_digest(const TableWriter::Parallel* parallel) {
#ifdef PROPLOAD_WITH_MPI
    return !parallel || parallel->rank == 0;
#else
    (void)parallel;
    return true;
#endif
}

bool has_digest_block(hid_t file) {
    Id fcpl(H5Fget_create_plist(file), H5Pclose);
    hsize_t size = 0;
    return fcpl && H5Pget_userblock(fcpl.get(), &size) >= 0 && size >= rt::digest_block_bytes;
}

void create_axis(hid_t file, int index, const std::vector<double>& values) {
    const hsize_t n = values.size();
    Id space(H5Screate_simple(1, &n, nullptr), H5Sclose);
    const std::string path = std::string(v1::axes_group) + "/" + v1::axis_names[index];
    Id d(H5Dcreate2(file, path.c_str(), H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, H5P_DEFAULT,
                    H5P_DEFAULT),
         H5Dclose);
    check(H5Dwrite(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
          "writing an axis");
    check(H5DSset_scale(d.get(), v1::axis_names[index]), "making a dimension scale");
    write_string_attribute(d.get(), "units", v1::axis_units[index]);
    write_string_attribute(d.get(), "long_name", v1::axis_long_names[index]);
}

// fill (of memory type fill_type) is what a chunk never written reads as: NaN for the values, so
// that a chunk lost from the index is refused by the readers, not read as zeros.
void create_dataset(hid_t file, const char* name, hid_t type, int rank, const hsize_t* dims,
                    const int axes[4], hid_t fill_type = H5I_INVALID_HID,
                    const void* fill = nullptr) {
    Id space(H5Screate_simple(rank, dims, nullptr), H5Sclose);
    Id dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    hsize_t chunk[5] = {1, 1, 1, dims[3], 6};
    check(H5Pset_chunk(dcpl.get(), rank, chunk), "chunking");
    check(H5Pset_fletcher32(dcpl.get()), "Fletcher32 filter");
    // Every chunk is allocated now: the file has its full size from the start, so a full disk
    // or a file size limit stops the run here, before any work, and never half-way through.
    check(H5Pset_alloc_time(dcpl.get(), H5D_ALLOC_TIME_EARLY), "early allocation");
    H5Pset_fill_time(dcpl.get(), H5D_FILL_TIME_ALLOC);
    if (fill) check(H5Pset_fill_value(dcpl.get(), fill_type, fill), "fill value");
    Id d(H5Dcreate2(file, name, type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT), H5Dclose);
    if (!d) throw InputError(std::string("HDF5: creating ") + name + " failed" + system_reason());
    for (int dim = 0; dim < 4; ++dim) {
        const std::string axis = std::string(v1::axes_group) + "/" + v1::axis_names[axes[dim]];
        Id scale(H5Dopen2(file, axis.c_str(), H5P_DEFAULT), H5Dclose);
        check(H5DSattach_scale(d.get(), scale.get(), static_cast<unsigned>(dim)),
              "attaching a dimension scale");
    }
    if (rank == 5) write_string_attribute(d.get(), "components", "CFx CFy CFz CMx CMy CMz");
}

} // namespace

void without_hdf5_exit_handler() {
    static const bool once = (H5dont_atexit(), true);
    (void)once;
}

TableWriter TableWriter::create(const std::string& path, const GridSpec& grid,
                                const TableProvenance& p, const Parallel* parallel) {
    without_hdf5_exit_handler();
    const rt::QuietHdf5Errors quiet;
    try {
        return create_unchecked(path, grid, p, parallel);
    } catch (const InputError& e) {
        std::remove(path.c_str()); // nothing computed yet: no half-made file is left behind
        throw InputError(std::string("cannot create the table: ") + e.what());
    }
}

TableWriter TableWriter::create_unchecked(const std::string& path, const GridSpec& grid,
                                          const TableProvenance& p, const Parallel* parallel) {
    auto impl = std::make_unique<Impl>();
    set_collective(impl->dxpl.get(), parallel);
    Id fapl(file_access(parallel), H5Pclose);
    Id fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
    check(H5Pset_userblock(fcpl.get(), rt::digest_block_bytes), "reserving the digest block");
    impl->file = Id(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get()), H5Fclose);
    impl->path = path;
    impl->stores_digest = writes_digest(parallel);
    if (!impl->file) throw InputError(path + ": cannot create the HDF5 file");
    const hid_t f = impl->file.get();

    hdf5::write_root_attributes(f, v1::schema_version, p);

    Id axes(H5Gcreate2(f, v1::axes_group, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    create_axis(f, 0, grid.advance_ratio);
    create_axis(f, 1, grid.pitch_rad);
    create_axis(f, 2, grid.alpha_rad);
    if (grid.steady) create_axis(f, 3, grid.beta_rad);
    if (grid.unsteady) create_axis(f, 4, grid.freq);

    const hsize_t nJ = grid.advance_ratio.size(), np = grid.pitch_rad.size(),
                  na = grid.alpha_rad.size();
    if (grid.steady) {
        impl->has_steady = true;
        impl->steady = {{nJ, np, na, grid.beta_rad.size()}};
        Id group(H5Gcreate2(f, v1::steady_group, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
        const hsize_t dims[5] = {nJ, np, na, grid.beta_rad.size(), 6};
        const int axes_used[4] = {0, 1, 2, 3};
        create_dataset(f, v1::steady_coefficients, H5T_IEEE_F64LE, 5, dims, axes_used,
                       H5T_NATIVE_DOUBLE, not_a_number);
        create_dataset(f, v1::steady_status, H5T_STD_U8LE, 4, dims, axes_used);
    }
    if (grid.unsteady) {
        impl->has_unsteady = true;
        impl->unsteady = {{nJ, np, na, grid.freq.size()}};
        Id group(H5Gcreate2(f, v1::unsteady_group, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                 H5Gclose);
        const hsize_t dims[5] = {nJ, np, na, grid.freq.size(), 6};
        const int axes_used[4] = {0, 1, 2, 4};
        const Id type = complex_type();
        create_dataset(f, v1::unsteady_d_alpha, type.get(), 5, dims, axes_used, type.get(),
                       not_a_number);
        create_dataset(f, v1::unsteady_d_beta, type.get(), 5, dims, axes_used, type.get(),
                       not_a_number);
        create_dataset(f, v1::unsteady_status, H5T_STD_U8LE, 4, dims, axes_used);
    }
    check(H5Fflush(f, H5F_SCOPE_GLOBAL), "flushing");
    return TableWriter(std::move(impl));
}

TableWriter TableWriter::resume(const std::string& path, const GridSpec& grid,
                                const TableProvenance& p, TableContents& contents,
                                const Parallel* parallel) {
    without_hdf5_exit_handler();
    if (!std::filesystem::exists(path))
        throw InputError(path + ": --resume needs an existing table file");
    auto impl = std::make_unique<Impl>();
    set_collective(impl->dxpl.get(), parallel);
    Id fapl(file_access(parallel), H5Pclose);
    {
        const rt::QuietHdf5Errors quiet;
        impl->file = Id(H5Fopen(path.c_str(), H5F_ACC_RDWR, fapl.get()), H5Fclose);
    }
    if (!impl->file) {
        if (access(path.c_str(), R_OK | W_OK) != 0) // not the interruption's fault
            throw InputError(path + ": cannot reopen the table to resume: " + std::strerror(errno));
        throw InputError(
            path +
            ": cannot reopen the table to resume (damaged by the interruption?); start again "
            "without --resume");
    }
    const hid_t f = impl->file.get();
    if (rt::read_string_attribute(f, v1::attr_schema) != v1::schema_name)
        throw InputError(path + ": not a propload table");
    impl->path = path;
    impl->stores_digest = writes_digest(parallel) && has_digest_block(f); // not propload 0.1's
    if (rt::read_string_attribute(f, "case_sha256") != p.case_sha256) {
        throw InputError(path + ": made from another case file (SHA-256 differs); cannot resume");
    }
    if (rt::read_string_attribute(f, "grid_sha256") != p.grid_sha256) {
        throw InputError(path + ": made from another grid file (SHA-256 differs); cannot resume");
    }
    if (rt::read_string_attribute(f, v1::attr_options) != p.options_json) {
        throw InputError(path + ": made with other options; cannot resume");
    }
    const hsize_t nJ = grid.advance_ratio.size(), np = grid.pitch_rad.size(),
                  na = grid.alpha_rad.size();
    const auto read_all = [&](const char* name, hid_t memtype, void* data) {
        Id d = impl->open(name);
        if (!d || H5Dread(d.get(), memtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) {
            throw InputError(path + ": cannot read " + name + " to resume (corrupted?)");
        }
    };
    if (grid.steady) {
        impl->has_steady = true;
        impl->steady = {{nJ, np, na, grid.beta_rad.size()}};
        read_all(v1::steady_coefficients, H5T_NATIVE_DOUBLE, contents.steady.data());
        read_all(v1::steady_status, H5T_NATIVE_UINT8, contents.steady_status.data());
    }
    if (grid.unsteady) {
        impl->has_unsteady = true;
        impl->unsteady = {{nJ, np, na, grid.freq.size()}};
        const Id type = complex_type();
        read_all(v1::unsteady_d_alpha, type.get(), contents.d_alpha.data());
        read_all(v1::unsteady_d_beta, type.get(), contents.d_beta.data());
        read_all(v1::unsteady_status, H5T_NATIVE_UINT8, contents.unsteady_status.data());
    }
    return TableWriter(std::move(impl));
}

void TableWriter::write_row(long row, const TableContents& c) {
    const rt::QuietHdf5Errors quiet; // errors are reported by the exception
    const Impl& m = *impl_;
    const auto offset = [row](const Shape& s, std::size_t per_point) {
        return row < 0 ? std::size_t{0} : static_cast<std::size_t>(row) * s.n[3] * per_point;
    };
    if (m.has_steady) {
        m.write_row_of(v1::steady_coefficients, row, m.steady, true, H5T_NATIVE_DOUBLE,
                       c.steady.data() + offset(m.steady, 6));
        m.write_row_of(v1::steady_status, row, m.steady, false, H5T_NATIVE_UINT8,
                       c.steady_status.data() + offset(m.steady, 1));
    }
    if (m.has_unsteady) {
        const Id type = complex_type();
        m.write_row_of(v1::unsteady_d_alpha, row, m.unsteady, true, type.get(),
                       c.d_alpha.data() + offset(m.unsteady, 6));
        m.write_row_of(v1::unsteady_d_beta, row, m.unsteady, true, type.get(),
                       c.d_beta.data() + offset(m.unsteady, 6));
        m.write_row_of(v1::unsteady_status, row, m.unsteady, false, H5T_NATIVE_UINT8,
                       c.unsteady_status.data() + offset(m.unsteady, 1));
    }
    check(H5Fflush(m.file.get(), H5F_SCOPE_GLOBAL), "flushing");
}

void TableWriter::write_error_estimate(const char* dataset, const ErrorEstimate& e) {
    const rt::QuietHdf5Errors quiet;
    Id d = impl_->open(dataset);
    write_number_attribute(d.get(), "interpolation_error_samples", H5T_NATIVE_INT, &e.samples, 1);
    write_number_attribute(d.get(), "interpolation_error_max", H5T_NATIVE_DOUBLE, e.max, 6);
    write_number_attribute(d.get(), "interpolation_error_rms", H5T_NATIVE_DOUBLE, e.rms, 6);
    write_number_attribute(d.get(), "interpolation_error_relative_max", H5T_NATIVE_DOUBLE,
                           e.relative_max, 6);
    write_number_attribute(d.get(), "interpolation_error_relative_rms", H5T_NATIVE_DOUBLE,
                           e.relative_rms, 6);
}

void TableWriter::mark_complete() {
    const rt::QuietHdf5Errors quiet;
    const int complete = 1;
    write_number_attribute(impl_->file.get(), v1::attr_complete, H5T_NATIVE_INT, &complete, 1);
    check(H5Fflush(impl_->file.get(), H5F_SCOPE_GLOBAL), "flushing");
}

void TableWriter::close() {
    const rt::QuietHdf5Errors quiet;
    const hid_t file = impl_->file.release();
    const std::string path = impl_->path;
    const bool stores_digest = impl_->stores_digest;
    impl_.reset();
    if (file >= 0) check(H5Fclose(file), "closing the file");
    if (stores_digest) {
        if (const auto problem = rt::store_file_digest(path); !problem.empty())
            throw InputError("digest: " + problem);
    }
}

} // namespace propload
