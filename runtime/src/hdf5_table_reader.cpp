// HDF5 table formats version 1 and 2 into the runtime's tables (HDF5's C API only). Refuses
// foreign, truncated, incomplete or corrupted files (Fletcher32 checksums are verified on read),
// and layouts the writer never makes: other element types, external or virtual storage, shapes that
// disagree with the axes, datasets missing that the options say the file holds.
#include "hdf5_attributes.hpp"
#include "hdf5_global_heap.hpp"
#include "hdf5_storage.hpp"
#include "table_file.hpp"
#include "table_format_v1.hpp"
#include "table_format_v2.hpp"
#include "table_limits.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <vector>

namespace propload::rt {

namespace {

namespace v1 = propload::table_v1;
namespace v2 = propload::table_v2;

struct Handle {
    hid_t id = H5I_INVALID_HID;
    herr_t (*close)(hid_t) = nullptr;
    Handle() = default;
    Handle(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {}
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    void reset(hid_t i, herr_t (*c)(hid_t)) {
        if (id >= 0 && close) close(id);
        id = i;
        close = c;
    }
    ~Handle() {
        if (id >= 0 && close) close(id);
    }
};

bool is_float64(hid_t type) {
    return H5Tget_class(type) == H5T_FLOAT && H5Tget_size(type) == sizeof(double);
}

// The element type the writer gives each kind of dataset.
enum class Element { float64, complex128, uint8 };

std::string element_problem(hid_t dataset, Element expected) {
    Handle type{H5Dget_type(dataset), H5Tclose};
    if (type.id < 0) return "cannot read its element type";
    switch (expected) {
    case Element::float64:
        return is_float64(type.id) ? "" : "element type is not float64";
    case Element::uint8:
        return H5Tget_class(type.id) == H5T_INTEGER && H5Tget_size(type.id) == 1
                   ? ""
                   : "element type is not uint8";
    case Element::complex128:
        if (H5Tget_class(type.id) != H5T_COMPOUND || H5Tget_nmembers(type.id) != 2)
            return "element type is not a compound of r and i";
        for (unsigned m = 0; m < 2; ++m) {
            char* name = H5Tget_member_name(type.id, m);
            const bool named = name && std::strcmp(name, m == 0 ? "r" : "i") == 0;
            H5free_memory(name);
            Handle member{H5Tget_member_type(type.id, m), H5Tclose};
            if (!named || member.id < 0 || !is_float64(member.id))
                return "element type is not a compound of float64 fields r and i";
        }
        return "";
    }
    return "unknown element type";
}

// Opens a dataset and checks its element type, storage and rank; dims receives its shape.
std::string open_dataset(hid_t file, const std::string& path, Element element, int rank,
                         Handle& dataset, hsize_t* dims) {
    if (H5Lexists(file, path.c_str(), H5P_DEFAULT) <= 0) return "missing dataset " + path;
    dataset.reset(H5Dopen2(file, path.c_str(), H5P_DEFAULT), H5Dclose);
    if (dataset.id < 0) return "cannot open dataset " + path;
    if (auto p = element_problem(dataset.id, element); !p.empty()) return path + ": " + p;
    if (auto p = storage_problem(dataset.id); !p.empty()) return path + ": " + p;
    Handle space{H5Dget_space(dataset.id), H5Sclose};
    if (H5Sget_simple_extent_ndims(space.id) != rank)
        return path + " is not " + std::to_string(rank) + "-D";
    H5Sget_simple_extent_dims(space.id, dims, nullptr);
    return "";
}

std::string read_axis(hid_t file, const std::string& path, std::vector<double>& values) {
    Handle d;
    hsize_t n = 0;
    if (auto p = open_dataset(file, path, Element::float64, 1, d, &n); !p.empty()) return p;
    if (n == 0 || n > max_axis_points)
        return "axis " + path + " has " + std::to_string(n) + " points (1 to " +
               std::to_string(max_axis_points) + ")";
    values.resize(n);
    if (H5Dread(d.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
        return "cannot read axis " + path;
    if (auto p = axis_problem(values); !p.empty()) return "axis " + path + ": " + p;
    return "";
}

// Reads a [n0][n1][n2]([n3])[6] dataset (real, or compound r/i) and its status; the axes are
// named in axis_names, one per dimension, in the group axes_group.
std::string read_table(hid_t file, const char* data_path, const char* status_path,
                       const char* axes_group, const std::vector<const char*>& axis_names,
                       bool complex, LookupTable& table) {
    const int rank = static_cast<int>(axis_names.size());
    table.dimensions = axis_names.size();
    std::size_t points = 1;
    for (int a = 0; a < rank; ++a) {
        std::vector<double> b;
        if (auto p = read_axis(file, std::string(axes_group) + "/" + axis_names[a], b); !p.empty())
            return p;
        points *= b.size();
        if (points > max_table_points)
            return std::string(data_path) + ": its axes make more than " +
                   std::to_string(max_table_points) + " points";
        table.axes[a] = GridAxis(std::move(b));
    }
    table.components = complex ? 12 : 6;
    Handle d;
    hsize_t dims[5] = {};
    if (auto p = open_dataset(file, data_path, complex ? Element::complex128 : Element::float64,
                              rank + 1, d, dims);
        !p.empty())
        return p;
    for (int a = 0; a < rank; ++a) {
        if (dims[a] != table.axes[a].size())
            return std::string(data_path) + ": size does not match its axes";
    }
    if (dims[rank] != 6) return std::string(data_path) + ": last dimension must be 6";
    Handle s;
    hsize_t status_dims[4] = {};
    if (auto p = open_dataset(file, status_path, Element::uint8, rank, s, status_dims); !p.empty())
        return p;
    if (!std::equal(status_dims, status_dims + rank, dims))
        return std::string(status_path) + ": size does not match its axes";
    table.values.resize(points * table.components);
    herr_t read = -1;
    if (complex) {
        Handle type{H5Tcreate(H5T_COMPOUND, 2 * sizeof(double)), H5Tclose};
        H5Tinsert(type.id, "r", 0, H5T_NATIVE_DOUBLE);
        H5Tinsert(type.id, "i", sizeof(double), H5T_NATIVE_DOUBLE);
        read = H5Dread(d.id, type.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, table.values.data());
    } else {
        read = H5Dread(d.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, table.values.data());
    }
    if (read < 0)
        return std::string(data_path) +
               ": cannot read (corrupted chunk: checksum error, or truncated file)";
    table.status.resize(points);
    if (H5Dread(s.id, H5T_NATIVE_UINT8, H5S_ALL, H5S_ALL, H5P_DEFAULT, table.status.data()) < 0) {
        return std::string(status_path) + ": cannot read (corrupted or truncated)";
    }
    for (const auto st : table.status) {
        if (st != converged && st != flagged)
            return std::string(status_path) + ": the table holds points not computed";
    }
    return "";
}

// A table must be read when its group exists or the options attribute (JSON, written by the
// generator) says the file holds it: a damaged link name cannot make it vanish unnoticed.
bool table_expected(hid_t file, const char* group, const std::optional<std::string>& options,
                    const char* key) {
    return H5Lexists(file, group, H5P_DEFAULT) > 0 ||
           (options && options->find("\"" + std::string(key) + "\": true") != std::string::npos);
}

} // namespace

std::string load_hdf5_table(const std::string& path, TableSet& set, bool digest_verified) {
    if (auto problem = global_heap_problem(path); !problem.empty()) return problem;
    QuietHdf5Errors quiet;
    Handle file{H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
    if (file.id < 0) return "cannot open as HDF5 (truncated or damaged file)";
    if (read_string_attribute(file.id, v1::attr_schema) !=
        std::optional<std::string>(v1::schema_name)) {
        return "not a propload table (root attribute 'schema' is not \"propload-table\")";
    }
    const auto version = read_integer_attribute(file.id, v1::attr_schema_version);
    if (version != v1::schema_version && version != v2::schema_version) {
        return "unsupported table format version " + std::to_string(version.value_or(0)) +
               " (this runtime reads 1 and 2)";
    }
    const bool cross_flow = version == v2::schema_version;
    if (cross_flow && read_string_attribute(file.id, v2::attr_frame) !=
                          std::optional<std::string>(v2::frame_name)) {
        return std::string("format version 2 without the root attribute 'frame' = \"") +
               v2::frame_name + "\"";
    }
    if (read_integer_attribute(file.id, v1::attr_complete) != 1) {
        return "incomplete table (root attribute 'complete' is not 1): finish it with propload "
               "generate --resume";
    }
    if (read_string_attribute(file.id, v1::attr_file_digest) && !digest_verified) {
        return "the digest the file should carry in its user block is missing (damaged, or "
               "interrupted after its last write): finish it with propload generate --resume";
    }
    const auto options = read_string_attribute(file.id, v1::attr_options);
    TableSet result;
    result.frame = cross_flow ? TableFrame::cross_flow : TableFrame::angles;
    const auto* names = cross_flow ? v2::axis_names : v1::axis_names;
    if (table_expected(file.id, v1::steady_group, options, "steady")) {
        LookupTable t;
        const std::vector<const char*> axes =
            cross_flow ? std::vector<const char*>{names[0], names[1], names[2]}
                       : std::vector<const char*>{names[0], names[1], names[2], names[3]};
        if (auto p = read_table(file.id, v1::steady_coefficients, v1::steady_status,
                                cross_flow ? v1::steady_group : v1::axes_group, axes, false, t);
            !p.empty())
            return p;
        result.tables[0] = std::move(t);
    }
    if (table_expected(file.id, v1::unsteady_group, options, "unsteady")) {
        const char* datasets[2] = {v1::unsteady_d_alpha, v1::unsteady_d_beta};
        const std::vector<const char*> axes{names[0], names[1], names[2],
                                            cross_flow ? names[3] : names[4]};
        for (int k = 0; k < 2; ++k) {
            LookupTable t;
            if (auto p =
                    read_table(file.id, datasets[k], v1::unsteady_status,
                               cross_flow ? v1::unsteady_group : v1::axes_group, axes, true, t);
                !p.empty())
                return p;
            result.tables[1 + k] = std::move(t);
        }
    }
    if (auto problem = validate(result); !problem.empty()) return problem;
    prepare(result);
    set = std::move(result);
    return "";
}

} // namespace propload::rt
