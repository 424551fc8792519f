#pragma once
// What the table writers share of HDF5's C API: ids closed on scope exit, error checks that say
// what failed and why (a full disk, a file size limit), attributes, the complex element type, and
// the root attributes of both table formats.
#include "table_writer.hpp"

#include <hdf5.h>

#include <string>
#include <utility>

namespace propload::hdf5 {

class Id {
  public:
    Id() = default;
    Id(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
    Id(Id&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = H5I_INVALID_HID; }
    Id& operator=(Id&& o) noexcept {
        std::swap(id_, o.id_);
        std::swap(close_, o.close_);
        return *this;
    }
    ~Id() {
        if (id_ >= 0 && close_) close_(id_);
    }
    hid_t get() const { return id_; }
    hid_t release() { return std::exchange(id_, H5I_INVALID_HID); }
    explicit operator bool() const { return id_ >= 0; }

  private:
    hid_t id_ = H5I_INVALID_HID;
    herr_t (*close_)(hid_t) = nullptr;
};

// The system's reason where it is one a user can act on (HDF5 keeps errno from the write).
std::string system_reason();
// Throws InputError "HDF5: <what> failed[: reason]" when status < 0.
void check(herr_t status, const std::string& what);
Id complex_type(); // compound {r: float64, i: float64}
void write_string_attribute(hid_t object, const char* name, const std::string& value);
void write_number_attribute(hid_t object, const char* name, hid_t type, const void* values,
                            hsize_t count);

// schema, schema_version, complete = 0, file_digest and the provenance (schemas/table-v1.md,
// "Root attributes"; format 2 keeps them).
void write_root_attributes(hid_t file, int schema_version, const TableProvenance& provenance);

} // namespace propload::hdf5
