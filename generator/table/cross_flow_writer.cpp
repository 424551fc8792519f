#include "cross_flow_writer.hpp"

#include "../io/input_error.hpp"
#include "file_digest.hpp"
#include "hdf5_attributes.hpp"
#include "hdf5_write.hpp"
#include "table_format_v1.hpp"
#include "table_format_v2.hpp"

#include <hdf5_hl.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace propload {

namespace {

namespace v1 = table_v1;
namespace v2 = table_v2;
using hdf5::check;
using hdf5::Id;

// The axes of one table, in its group: dimension scales named after themselves.
std::vector<Id> create_axes(hid_t group, const std::vector<const std::vector<double>*>& axes) {
    std::vector<Id> scales;
    for (std::size_t a = 0; a < axes.size(); ++a) {
        const hsize_t n = axes[a]->size();
        Id space(H5Screate_simple(1, &n, nullptr), H5Sclose);
        Id d(H5Dcreate2(group, v2::axis_names[a], H5T_IEEE_F64LE, space.get(), H5P_DEFAULT,
                        H5P_DEFAULT, H5P_DEFAULT),
             H5Dclose);
        check(H5Dwrite(d.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, axes[a]->data()),
              "writing an axis");
        check(H5DSset_scale(d.get(), v2::axis_names[a]), "making a dimension scale");
        hdf5::write_string_attribute(d.get(), "units", v2::axis_units[a]);
        hdf5::write_string_attribute(d.get(), "long_name", v2::axis_long_names[a]);
        scales.push_back(std::move(d));
    }
    return scales;
}

// A chunked, checksummed dataset [axes...](x 6 for values) holding data; one chunk per run of
// the last axis.
void write_dataset(hid_t group, const char* name, hid_t file_type, hid_t memory_type,
                   const std::vector<Id>& scales, bool per_component, const void* data) {
    const int rank = static_cast<int>(scales.size()) + (per_component ? 1 : 0);
    hsize_t dims[5], chunk[5];
    for (std::size_t a = 0; a < scales.size(); ++a) {
        Id space(H5Dget_space(scales[a].get()), H5Sclose);
        H5Sget_simple_extent_dims(space.get(), &dims[a], nullptr);
        chunk[a] = a + 1 == scales.size() ? dims[a] : 1;
    }
    if (per_component) dims[rank - 1] = chunk[rank - 1] = 6;
    Id space(H5Screate_simple(rank, dims, nullptr), H5Sclose);
    Id dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    check(H5Pset_chunk(dcpl.get(), rank, chunk), "chunking");
    check(H5Pset_fletcher32(dcpl.get()), "Fletcher32 filter");
    Id d(H5Dcreate2(group, name, file_type, space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
         H5Dclose);
    if (!d)
        throw InputError(std::string("HDF5: creating ") + name + " failed" + hdf5::system_reason());
    check(H5Dwrite(d.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
          std::string("writing ") + name);
    for (std::size_t a = 0; a < scales.size(); ++a)
        check(H5DSattach_scale(d.get(), scales[a].get(), static_cast<unsigned>(a)),
              "attaching a dimension scale");
    if (per_component)
        hdf5::write_string_attribute(d.get(), "components", "CFx CFy CFz CMx CMy CMz");
}

// On a dataset: the placement's target, each component's range (or scale), and the error
// achieved at random points.
void write_achieved_error(hid_t file, const char* dataset, double target_error,
                          const std::array<double, 6>& range, const AchievedError& achieved) {
    Id d(H5Dopen2(file, dataset, H5P_DEFAULT), H5Dclose);
    hdf5::write_number_attribute(d.get(), v2::attr_target_error, H5T_NATIVE_DOUBLE, &target_error,
                                 1);
    hdf5::write_number_attribute(d.get(), v2::attr_component_range, H5T_NATIVE_DOUBLE, range.data(),
                                 6);
    for (int regime = 0; regime < 2; ++regime) {
        hdf5::write_number_attribute(d.get(), v2::attr_achieved_samples[regime], H5T_NATIVE_INT,
                                     &achieved.samples[regime], 1);
        hdf5::write_number_attribute(d.get(), v2::attr_achieved_rms[regime], H5T_NATIVE_DOUBLE,
                                     achieved.rms[regime].data(), 6);
        hdf5::write_number_attribute(d.get(), v2::attr_achieved_max[regime], H5T_NATIVE_DOUBLE,
                                     achieved.max[regime].data(), 6);
    }
}

void write_file(const std::string& path, const GridSpec& grid, const TableProvenance& p,
                const CrossFlowTables& t) {
    Id fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
    check(H5Pset_userblock(fcpl.get(), rt::digest_block_bytes), "reserving the digest block");
    Id file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.get(), H5P_DEFAULT), H5Fclose);
    if (!file) throw InputError("cannot create the HDF5 file" + hdf5::system_reason());
    const hid_t f = file.get();
    const int complete = 1;
    hdf5::write_root_attributes(f, v2::schema_version, p);
    hdf5::write_string_attribute(f, v2::attr_frame, v2::frame_name);
    if (grid.steady) {
        Id group(H5Gcreate2(f, v1::steady_group, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
        const auto scales = create_axes(group.get(), {&t.j_axial, &t.pitch_rad, &t.j_cross});
        write_dataset(group.get(), "coefficients", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, scales, true,
                      t.steady.data());
        write_dataset(group.get(), "status", H5T_STD_U8LE, H5T_NATIVE_UINT8, scales, false,
                      t.steady_status.data());
        write_achieved_error(f, v1::steady_coefficients, t.target_error, t.component_range,
                             t.achieved);
    }
    if (grid.unsteady) {
        Id group(H5Gcreate2(f, v1::unsteady_group, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                 H5Gclose);
        const auto scales = create_axes(group.get(), {&t.unsteady_j_axial, &t.unsteady_pitch_rad,
                                                      &t.unsteady_j_cross, &t.freq});
        const Id type = hdf5::complex_type();
        write_dataset(group.get(), "d_alpha", type.get(), type.get(), scales, true,
                      t.d_alpha.data());
        write_dataset(group.get(), "d_beta", type.get(), type.get(), scales, true, t.d_beta.data());
        write_dataset(group.get(), "status", H5T_STD_U8LE, H5T_NATIVE_UINT8, scales, false,
                      t.unsteady_status.data());
        write_achieved_error(f, v1::unsteady_d_alpha, t.unsteady_target_error, t.unsteady_scale,
                             t.achieved_unsteady[0]);
        write_achieved_error(f, v1::unsteady_d_beta, t.unsteady_target_error, t.unsteady_scale,
                             t.achieved_unsteady[1]);
    }
    hdf5::write_number_attribute(f, v1::attr_complete, H5T_NATIVE_INT, &complete, 1);
    check(H5Fclose(file.release()), "closing the file");
    if (const auto problem = rt::store_file_digest(path); !problem.empty())
        throw InputError("digest: " + problem);
}

} // namespace

void write_cross_flow_table(const std::string& path, const GridSpec& grid,
                            const TableProvenance& provenance, const CrossFlowTables& tables) {
    without_hdf5_exit_handler();
    const std::string partial = path + ".partial";
    try {
        const rt::QuietHdf5Errors quiet;
        write_file(partial, grid, provenance, tables);
    } catch (const InputError& e) {
        std::remove(partial.c_str());
        throw InputError(partial + ": " + e.what() + "; " + path + " is left as it was");
    }
    if (std::rename(partial.c_str(), path.c_str()) != 0) {
        const std::string reason = std::strerror(errno);
        std::remove(partial.c_str());
        throw InputError(path + ": cannot put the new table in place: " + reason);
    }
}

} // namespace propload
