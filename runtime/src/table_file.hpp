#pragma once
// Loading a table file for the runtime: rt-binary always; HDF5 (table format version 1) when
// the library is built with the HDF5 loader. Returns an empty string or the reason for refusal.
#include "table_set.hpp"

#include <string>

namespace propload::rt {

std::string load_table_file(const std::string& path, TableSet& set);
// Whether the file holds HDF5's signature where HDF5 looks for it (0, 512, 1024, ...).
bool has_hdf5_signature(const std::string& path);
// digest_verified: the file's digest block was found and matches (file_digest.hpp).
std::string load_hdf5_table(const std::string& path, TableSet& set,
                            bool digest_verified); // hdf5_table_reader.cpp

} // namespace propload::rt
