#include "hdf5_attributes.hpp"

namespace propload::rt {

QuietHdf5Errors::QuietHdf5Errors() {
    H5Eget_auto2(H5E_DEFAULT, &function_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}
QuietHdf5Errors::~QuietHdf5Errors() {
    H5Eset_auto2(H5E_DEFAULT, function_, data_);
}

namespace {
constexpr std::size_t max_string_bytes = std::size_t{64} << 20; // the case and grid texts fit
constexpr hssize_t max_attribute_elements = 1024;               // metadata, not data

// Elements of an attribute's dataspace (0 when it cannot be told, or is null).
hssize_t element_count(hid_t attribute) {
    const hid_t space = H5Aget_space(attribute);
    if (space < 0) return 0;
    const hssize_t n = H5Sget_simple_extent_npoints(space);
    H5Sclose(space);
    return n;
}
} // namespace

std::optional<std::string> read_string_attribute(hid_t object, const char* name) {
    if (H5Aexists(object, name) <= 0) return std::nullopt;
    const hid_t attribute = H5Aopen(object, name, H5P_DEFAULT);
    const hid_t type = attribute >= 0 ? H5Aget_type(attribute) : H5I_INVALID_HID;
    std::optional<std::string> value;
    // One string only: a read of n elements would write n strings into room for one.
    if (type >= 0 && H5Tget_class(type) == H5T_STRING && element_count(attribute) == 1) {
        if (H5Tis_variable_str(type) > 0) {
            const hid_t memory = H5Tcopy(H5T_C_S1);
            H5Tset_size(memory, H5T_VARIABLE);
            H5Tset_cset(memory,
                        H5Tget_cset(type)); // HDF5 converts no string between ASCII and UTF-8
            char* text = nullptr;
            if (H5Aread(attribute, memory, &text) >= 0) value = text ? text : "";
            H5free_memory(text);
            H5Tclose(memory);
        } else if (H5Tget_size(type) <= max_string_bytes) {
            std::vector<char> buffer(H5Tget_size(type) + 1, '\0');
            if (H5Aread(attribute, type, buffer.data()) >= 0) value = buffer.data();
        }
    }
    if (type >= 0) H5Tclose(type);
    if (attribute >= 0) H5Aclose(attribute);
    return value;
}

namespace {

template <class T>
std::vector<T> read_numbers(hid_t object, const char* name, hid_t memory_type) {
    if (H5Aexists(object, name) <= 0) return {};
    const hid_t attribute = H5Aopen(object, name, H5P_DEFAULT);
    if (attribute < 0) return {};
    const hssize_t n = element_count(attribute);
    const hid_t type = H5Aget_type(attribute);
    const H5T_class_t type_class = type >= 0 ? H5Tget_class(type) : H5T_NO_CLASS;
    if (type >= 0) H5Tclose(type);
    // Numbers only (HDF5 would convert strings, compounds and the like, or fail midway), and
    // few of them: these are metadata.
    std::vector<T> values;
    if ((type_class == H5T_INTEGER || type_class == H5T_FLOAT) && n > 0 &&
        n <= max_attribute_elements) {
        values.resize(static_cast<std::size_t>(n));
        if (H5Aread(attribute, memory_type, values.data()) < 0) values.clear();
    }
    H5Aclose(attribute);
    return values;
}
} // namespace

std::optional<long long> read_integer_attribute(hid_t object, const char* name) {
    const auto v = read_numbers<long long>(object, name, H5T_NATIVE_LLONG);
    return v.size() == 1 ? std::optional(v[0]) : std::nullopt;
}

std::vector<double> read_double_attribute(hid_t object, const char* name) {
    return read_numbers<double>(object, name, H5T_NATIVE_DOUBLE);
}

} // namespace propload::rt
