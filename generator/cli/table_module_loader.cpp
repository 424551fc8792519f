#include "table_module.hpp"

#include "../io/companion_library.hpp"
#include "commands.hpp"

#include <dlfcn.h>

#include <iostream>

namespace propload {

bool is_table_command(const std::string& command) {
    return command == "generate" || command == "inspect" || command == "export" ||
           command == "lookup";
}

int run_table_command(const std::string& command, int argc, char** argv) {
    const auto path = companion_library(table_module_file);
    if (path.empty()) {
        std::cerr << "propload " << command << ": " << table_module_file
                  << " is neither beside the propload executable nor in ../lib/propload: "
                     "reinstall propload\n";
        return exit_internal_error;
    }
    void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!module) {
        std::cerr << "propload " << command << ": cannot load " << path.string() << ": "
                  << dlerror() << '\n';
        return exit_internal_error;
    }
    using Entry = int (*)(const char*, int, char**);
    const auto entry = reinterpret_cast<Entry>(dlsym(module, "propload_run_table_command"));
    if (!entry) {
        std::cerr << "propload " << command << ": " << path.string()
                  << " has no propload_run_table_command\n";
        return exit_internal_error;
    }
    return entry(command.c_str(), argc, argv); // the module stays loaded until exit
}

} // namespace propload
