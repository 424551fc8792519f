#include "table_inspector.hpp"

#include "../io/input_error.hpp"
#include "file_digest.hpp"
#include "hdf5_attributes.hpp"
#include "hdf5_global_heap.hpp"
#include "hdf5_storage.hpp"
#include "table_file.hpp"
#include "table_format_v1.hpp"
#include "table_format_v2.hpp"
#include "table_limits.hpp"

#include <hdf5.h>

namespace propload {

namespace {

namespace v1 = table_v1;
namespace v2 = table_v2;

// One axis, shown empty when it cannot be read; `shown` is its name in the summary.
TableSummary::Axis read_axis(hid_t file, const std::string& group, const char* name,
                             const std::string& shown) {
    TableSummary::Axis axis{shown, "", {}};
    const std::string path = group + "/" + name;
    if (H5Lexists(file, group.c_str(), H5P_DEFAULT) <= 0 ||
        H5Lexists(file, path.c_str(), H5P_DEFAULT) <= 0)
        return axis;
    const hid_t d = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
    const hid_t space = H5Dget_space(d);
    axis.units = rt::read_string_attribute(d, "units").value_or("");
    const hssize_t n = H5Sget_simple_extent_npoints(space);
    if (n > 0 && static_cast<std::size_t>(n) <= rt::max_axis_points &&
        rt::storage_problem(d).empty()) { // else shown empty
        axis.values.resize(static_cast<std::size_t>(n));
        if (H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, axis.values.data()) < 0)
            axis.values.clear();
    }
    H5Sclose(space);
    H5Dclose(d);
    return axis;
}

} // namespace

TableSummary summarise_table(const std::string& path) {
    // A digest that differs: the file was damaged after it was completed; its structures are not
    // parsed (HDF5 may crash on them).
    if (rt::check_file_digest(path) == rt::FileDigest::differs)
        throw InputError(path + ": checksum mismatch: the file's SHA-256 is not the one stored "
                                "when it was completed (corrupted)");
    if (const auto problem = rt::global_heap_problem(path); !problem.empty())
        throw InputError(path + ": " + problem);
    rt::QuietHdf5Errors quiet;
    const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (file < 0) throw InputError(path + ": cannot open as HDF5 (not HDF5, truncated or damaged)");
    TableSummary s;
    s.schema = rt::read_string_attribute(file, v1::attr_schema).value_or("");
    if (s.schema != v1::schema_name) {
        H5Fclose(file);
        throw InputError(
            path + ": not a propload table (root attribute 'schema' is not \"propload-table\")");
    }
    s.schema_version = rt::read_integer_attribute(file, v1::attr_schema_version).value_or(0);
    s.complete = rt::read_integer_attribute(file, v1::attr_complete).value_or(0);
    s.program_version = rt::read_string_attribute(file, "program_version").value_or("");
    s.creation_time = rt::read_string_attribute(file, "creation_time").value_or("");
    s.case_name = rt::read_string_attribute(file, "case_name").value_or("");
    s.case_sha256 = rt::read_string_attribute(file, "case_sha256").value_or("");
    s.grid_sha256 = rt::read_string_attribute(file, "grid_sha256").value_or("");
    s.options = rt::read_string_attribute(file, v1::attr_options).value_or("");
    s.case_xml = rt::read_string_attribute(file, "case_xml").value_or("");
    if (const auto twist = rt::read_double_attribute(file, "blade_angle_075R_at_zero_pitch");
        twist.size() == 1)
        s.blade_angle_075R_at_zero_pitch_rad = twist[0];
    if (s.schema_version == v2::schema_version) {
        for (const char* group : {v1::steady_group, v1::unsteady_group}) {
            for (const char* name : v2::axis_names) {
                auto axis = read_axis(file, group, name, std::string(group + 1) + "/" + name);
                if (!axis.values.empty() || !axis.units.empty()) s.axes.push_back(axis);
            }
        }
    } else {
        for (const char* name : v1::axis_names) {
            auto axis = read_axis(file, v1::axes_group, name, name);
            if (!axis.values.empty() || !axis.units.empty()) s.axes.push_back(axis);
        }
    }
    const std::pair<const char*, const char*> sets[3] = {
        {v1::steady_coefficients, v1::steady_status},
        {v1::unsteady_d_alpha, v1::unsteady_status},
        {v1::unsteady_d_beta, v1::unsteady_status}};
    for (const auto& [data, status] : sets) {
        const std::string group = std::string(data).substr(0, std::string(data).rfind('/'));
        if (H5Lexists(file, group.c_str(), H5P_DEFAULT) <= 0 ||
            H5Lexists(file, data, H5P_DEFAULT) <= 0)
            continue;
        TableSummary::Dataset ds;
        ds.name = data;
        const hid_t d = H5Dopen2(file, data, H5P_DEFAULT);
        ds.error_samples = static_cast<int>(
            rt::read_integer_attribute(d, "interpolation_error_samples").value_or(0));
        ds.error_relative_max = rt::read_double_attribute(d, "interpolation_error_relative_max");
        ds.error_relative_rms = rt::read_double_attribute(d, "interpolation_error_relative_rms");
        if (const auto target = rt::read_double_attribute(d, v2::attr_target_error);
            target.size() == 1)
            ds.target_error = target[0];
        for (int regime = 0; regime < 2; ++regime) {
            ds.achieved_samples[regime] = static_cast<int>(
                rt::read_integer_attribute(d, v2::attr_achieved_samples[regime]).value_or(0));
            ds.achieved_rms[regime] = rt::read_double_attribute(d, v2::attr_achieved_rms[regime]);
            ds.achieved_max[regime] = rt::read_double_attribute(d, v2::attr_achieved_max[regime]);
        }
        H5Dclose(d);
        if (H5Lexists(file, status, H5P_DEFAULT) > 0) {
            const hid_t st = H5Dopen2(file, status, H5P_DEFAULT);
            const hid_t space = H5Dget_space(st);
            const hssize_t n = H5Sget_simple_extent_npoints(space);
            std::vector<unsigned char> v;
            if (n > 0 && static_cast<std::size_t>(n) <= rt::max_table_points &&
                rt::storage_problem(st).empty())
                v.resize(static_cast<std::size_t>(n));
            if (!v.empty() &&
                H5Dread(st, H5T_NATIVE_UINT8, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) >= 0) {
                for (const auto x : v) {
                    (x == 0 ? ds.not_computed : x == 1 ? ds.converged : ds.flagged) += 1;
                }
            } else {
                ds.not_computed = -1; // unreadable, or too large
            }
            H5Sclose(space);
            H5Dclose(st);
        }
        s.datasets.push_back(ds);
    }
    H5Fclose(file);
    return s;
}

std::string check_table(const std::string& path) {
    rt::TableSet set;
    return rt::load_table_file(path, set);
}

} // namespace propload
