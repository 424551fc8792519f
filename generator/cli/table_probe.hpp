#pragma once
// HDF5 1.10.8 itself can crash or hang on a crafted file (README, "What is not protected"). A
// table file without a matching digest (propload 0.1, an unfinished table, a foreign or crafted
// file) is therefore read first in a child process, with a time limit, by the same code the
// command then runs; a crash or hang there ends the child, and the command refuses the file with
// exit 2 instead of crashing. Files whose digest matches, and rt-binary files, need no probe.
#include <string>

namespace propload {

// Throws InputError naming the file when reading it would crash or hang.
void probe_table_file(const std::string& path);

} // namespace propload
