#pragma once
// Runs one propload subcommand and turns its exceptions into the documented exit codes with a
// message on stderr: InputError -> 2 ("propload CMD: error: ..."), anything else -> 3.
namespace propload {

using CommandFunction = int (*)(int argc, char** argv);

int run_guarded(const char* command, CommandFunction run, int argc, char** argv);

} // namespace propload
