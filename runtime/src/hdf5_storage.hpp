#pragma once
// Where a dataset's values are stored, checked before HDF5 reads them: in this file only (no
// external files, no virtual datasets), and for unchunked data, storage that holds the whole
// shape exactly (HDF5 1.10 reads past a shorter one: found by fuzzing). Shared by the runtime's
// loader and `propload inspect`. Empty string, or what is wrong.
#include <hdf5.h>

#include <string>

namespace propload::rt {

std::string storage_problem(hid_t dataset);

} // namespace propload::rt
