#pragma once
// The flag bits of a lookup in words, with the names of the table's four axes.
#include <cstddef>

namespace propload::rt {

std::size_t describe_flags(unsigned flags, const char* const axis_names[4], char* text,
                           std::size_t capacity);

} // namespace propload::rt
