#pragma once
// The entry point of the table-commands module (libpropload_table_commands.so) and its loader.
#include <string>

extern "C" int propload_run_table_command(const char* command, int argc, char** argv);

namespace propload {

inline constexpr const char* table_module_file = "libpropload_table_commands.so";

// True for the commands the module holds.
bool is_table_command(const std::string& command);

// Loads the module (once) and runs the command; a missing or broken module is an installation
// error (exit 3) with a message naming the file.
int run_table_command(const std::string& command, int argc, char** argv);

} // namespace propload
