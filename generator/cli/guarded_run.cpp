#include "guarded_run.hpp"

#include "../io/input_error.hpp"
#include "commands.hpp"

#include <exception>
#include <iostream>

namespace propload {

int run_guarded(const char* command, CommandFunction run, int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (const InputError& e) {
        std::cerr << "propload " << command << ": error: " << e.what() << '\n';
        return exit_bad_input;
    } catch (const std::exception& e) {
        std::cerr << "propload " << command << ": internal error: " << e.what() << '\n';
        return exit_internal_error;
    }
}

} // namespace propload
