#include "hdf5_write.hpp"

#include "../io/input_error.hpp"
#include "table_format_v1.hpp"

#include <cerrno>
#include <cstring>

namespace propload::hdf5 {

std::string system_reason() {
    const int e = errno;
    return e == EFBIG || e == ENOSPC || e == EDQUOT || e == EIO || e == EACCES || e == EROFS
               ? std::string(": ") + std::strerror(e)
               : std::string();
}

void check(herr_t status, const std::string& what) {
    if (status < 0) throw InputError("HDF5: " + what + " failed" + system_reason());
}

Id complex_type() {
    Id type(H5Tcreate(H5T_COMPOUND, 2 * sizeof(double)), H5Tclose);
    H5Tinsert(type.get(), "r", 0, H5T_NATIVE_DOUBLE);
    H5Tinsert(type.get(), "i", sizeof(double), H5T_NATIVE_DOUBLE);
    return type;
}

void write_string_attribute(hid_t object, const char* name, const std::string& value) {
    Id type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type.get(), H5T_VARIABLE);
    H5Tset_cset(type.get(), H5T_CSET_UTF8);
    Id space(H5Screate(H5S_SCALAR), H5Sclose);
    if (H5Aexists(object, name) > 0) H5Adelete(object, name);
    Id attribute(H5Acreate2(object, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                 H5Aclose);
    const char* text = value.c_str();
    check(H5Awrite(attribute.get(), type.get(), &text), std::string("writing attribute ") + name);
}

void write_number_attribute(hid_t object, const char* name, hid_t type, const void* values,
                            hsize_t count) {
    Id space(count == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &count, nullptr), H5Sclose);
    if (H5Aexists(object, name) > 0) H5Adelete(object, name);
    Id attribute(H5Acreate2(object, name, type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    check(H5Awrite(attribute.get(), type, values), std::string("writing attribute ") + name);
}

void write_root_attributes(hid_t file, int schema_version, const TableProvenance& p) {
    namespace v1 = table_v1;
    const int incomplete = 0;
    write_string_attribute(file, v1::attr_schema, v1::schema_name);
    write_number_attribute(file, v1::attr_schema_version, H5T_NATIVE_INT, &schema_version, 1);
    write_number_attribute(file, v1::attr_complete, H5T_NATIVE_INT, &incomplete, 1);
    write_string_attribute(file, v1::attr_file_digest, v1::file_digest_kind);
    const std::pair<const char*, const std::string*> strings[] = {
        {"program_version", &p.program_version},
        {"creation_time", &p.creation_time},
        {"case_name", &p.case_name},
        {"case_file", &p.case_path},
        {"case_xml", &p.case_xml},
        {"case_sha256", &p.case_sha256},
        {"grid_file", &p.grid_path},
        {"grid_xml", &p.grid_xml},
        {"grid_sha256", &p.grid_sha256},
        {v1::attr_options, &p.options_json}};
    for (const auto& [name, value] : strings)
        write_string_attribute(file, name, *value);
    write_number_attribute(file, "blade_angle_075R_at_zero_pitch", H5T_NATIVE_DOUBLE,
                           &p.blade_angle_075_at_zero_pitch_rad, 1);
}

} // namespace propload::hdf5
