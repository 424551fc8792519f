// The table commands (generate, inspect, export, lookup) as a module that the propload executable
// loads only when one of them runs: they need HDF5, whose ~35 shared libraries would otherwise
// cost every propload process (eval, unsteady, polar) several milliseconds of start-up.
#include "table_module.hpp"
#include "../table/table_writer.hpp"
#include "commands.hpp"
#include "guarded_run.hpp"

#include <cstring>

extern "C" int propload_run_table_command(const char* command, int argc, char** argv) {
    using namespace propload;
    without_hdf5_exit_handler(); // before any other HDF5 call (table_writer.hpp)
    const struct {
        const char* name;
        CommandFunction run;
    } table_commands[] = {{"generate", run_generate},
                          {"inspect", run_inspect},
                          {"export", run_export},
                          {"lookup", run_lookup}};
    for (const auto& c : table_commands) {
        if (std::strcmp(command, c.name) == 0) return run_guarded(c.name, c.run, argc, argv);
    }
    return exit_bad_input;
}
