// propload: steady and unsteady propeller loads from the command line.
#include "../io/input_error.hpp"
#include "../table/table_writer.hpp"
#include "commands.hpp"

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
    propload::without_hdf5_exit_handler();
    if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
        print_usage();
        return argc < 2 ? propload::exit_bad_input : propload::exit_ok;
    }
    const std::string command = argv[1];
    try {
        if (command == "eval") return propload::run_eval(argc - 1, argv + 1);
        if (command == "sweep") return propload::run_sweep(argc - 1, argv + 1);
        if (command == "best-pitch") return propload::run_best_pitch(argc - 1, argv + 1);
        if (command == "polar") return propload::run_polar(argc - 1, argv + 1);
        if (command == "unsteady") return propload::run_unsteady(argc - 1, argv + 1);
        if (command == "generate") return propload::run_generate(argc - 1, argv + 1);
        if (command == "inspect") return propload::run_inspect(argc - 1, argv + 1);
        if (command == "export") return propload::run_export(argc - 1, argv + 1);
        if (command == "lookup") return propload::run_lookup(argc - 1, argv + 1);
        std::cerr << "propload: unknown command '" << command << "'\n";
        print_usage();
        return propload::exit_bad_input;
    } catch (const propload::InputError& e) {
        std::cerr << "propload " << command << ": error: " << e.what() << '\n';
        return propload::exit_bad_input;
    } catch (const std::exception& e) {
        std::cerr << "propload " << command << ": internal error: " << e.what() << '\n';
        return 3;
    }
}
