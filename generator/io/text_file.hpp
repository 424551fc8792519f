#pragma once
// Whole-file text I/O with located errors; writes go to a temporary file renamed into place, so
// a reader never sees half a file.
#include <cstddef>
#include <string>

namespace propload {

inline constexpr std::size_t max_text_file_bytes = std::size_t{16} << 20; // README, "Limits"

std::string read_text_file(const std::string& path, const std::string& what);
void write_text_file_atomically(const std::string& path, const std::string& contents);

} // namespace propload
