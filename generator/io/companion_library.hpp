#pragma once
// Libraries that the propload executable loads or hands to other programs at run time (the table
// commands' module, XFOIL's trap-neutralising preload): beside the executable in a build tree,
// in lib/propload/ of an installation.
#include <filesystem>

namespace propload {

// The path of the library file `file_name`, or empty when it is in neither place.
std::filesystem::path companion_library(const char* file_name);

} // namespace propload
