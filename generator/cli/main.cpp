// propload: steady and unsteady propeller loads from the command line.
#include "commands.hpp"
#include "guarded_run.hpp"
#include "table_module.hpp"

#include <csignal>
#include <cstring>
#include <iostream>
#include <string>

namespace {

void print_usage() {
    std::cout
        << "usage: propload COMMAND [options]   (propload COMMAND --help for each)\n\n"
           "  eval        the six steady coefficients, CT, CP and eta at one operating point\n"
           "  sweep       the same over ranges of J, pitch, alpha or beta, as CSV\n"
           "  best-pitch  the blade pitch of maximum efficiency at J\n"
           "  unsteady    complex derivatives of the six coefficients with respect to alpha or "
           "beta\n"
           "  generate    fill 4-D HDF5 tables of steady and unsteady coefficients over a grid\n"
           "  inspect     describe or --check a table file\n"
           "  export      convert a table to the runtime's rt-binary form\n"
           "  lookup      a table lookup through the runtime, next to the direct evaluation\n"
           "  polar       section polars: run XFOIL (polar xfoil), extend to the whole circle "
           "(polar extend)\n";
}

} // namespace

int main(int argc, char** argv) {
    // Past a file size limit (ulimit -f) a write then fails with EFBIG, which the writers report,
    // instead of the process being killed without a message.
    std::signal(SIGXFSZ, SIG_IGN);
    if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
        print_usage();
        return argc < 2 ? propload::exit_bad_input : propload::exit_ok;
    }
    const std::string command = argv[1];
    if (propload::is_table_command(command))
        return propload::run_table_command(command, argc - 1, argv + 1);
    const struct {
        const char* name;
        propload::CommandFunction run;
    } model_commands[] = {{"eval", propload::run_eval},
                          {"sweep", propload::run_sweep},
                          {"best-pitch", propload::run_best_pitch},
                          {"polar", propload::run_polar},
                          {"unsteady", propload::run_unsteady}};
    for (const auto& c : model_commands) {
        if (command == c.name) return propload::run_guarded(c.name, c.run, argc - 1, argv + 1);
    }
    std::cerr << "propload: unknown command '" << command << "'\n";
    print_usage();
    return propload::exit_bad_input;
}
