#pragma once
// The rt-binary form of a table (for simulators that cannot link HDF5), written by
// `propload export --format rt-binary`. Little-endian, 8-byte aligned:
//   header: magic "PLRTBIN\0" (8 bytes), u32 format version, u32 endianness marker
//           0x01020304, u64 total file size, u32 table count, u32 reserved (0)
//   per table: u32 kind (0 steady, 1 d_alpha, 2 d_beta), u32 components (6 or 12),
//           u32 axis sizes[4], u32 reserved; f64 breakpoints of the 4 axes;
//           u8 status per point, zeros up to the next multiple of 8 bytes of the file;
//           f64 values [points][components]
//   trailer: u64 FNV-1a 64-bit hash of every byte before it.
// Format version 1 holds a table set of frame `angles` (HDF5 format 1), version 2 one of frame
// `cross_flow` (HDF5 format 2), whose steady table has 3 axes: its fourth axis size is 0.
#include "table_set.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace propload::rt {

std::vector<unsigned char> to_rt_binary(const TableSet& set);
// Returns an empty string and fills set, or the reason the data are refused.
std::string from_rt_binary(const unsigned char* data, std::size_t size, TableSet& set);
bool looks_like_rt_binary(const unsigned char* data, std::size_t size);

} // namespace propload::rt
