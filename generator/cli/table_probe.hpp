#pragma once
// HDF5 1.10.8 itself can crash or hang on a crafted file (README, "What is not protected"), and
// a digest that matches proves only that the file was not damaged after it was written, not who
// wrote it. An HDF5 table file is therefore read first in a child process, with time and memory
// limits, by the same code the command then runs; a crash or hang there ends the child, and the
// command refuses the file with exit 2 instead of crashing (one fork, about a millisecond).
// rt-binary files need no probe: their loader is propload's own.
#include <string>

namespace propload {

// Throws InputError naming the file when reading it would crash or hang.
void probe_table_file(const std::string& path);

} // namespace propload
