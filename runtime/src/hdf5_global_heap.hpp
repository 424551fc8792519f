#pragma once
// HDF5 1.10 reads a global heap collection (where variable-length strings live) by walking its
// objects, walks forever when a free-space object has size 0, and reads past the collection for
// an object, or free space, larger than it (all found by fuzzing). Every collection of a file is
// walked here first, without HDF5; returns an empty string, or where the file is damaged.
#include <string>

namespace propload::rt {

std::string global_heap_problem(const std::string& path);

} // namespace propload::rt
