#include "table_probe.hpp"

#include "../io/input_error.hpp"
#include "../table/table_inspector.hpp"
#include "table_file.hpp"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace propload {

namespace {

constexpr unsigned probe_seconds = 30;

// AddressSanitizer reserves terabytes of address space for its shadow memory: under it the child
// gets no address-space limit (it would die on its first mmap).
#if defined(__SANITIZE_ADDRESS__)
constexpr bool limit_address_space = false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool limit_address_space = false;
#else
constexpr bool limit_address_space = true;
#endif
#else
constexpr bool limit_address_space = true;
#endif

} // namespace

void probe_table_file(const std::string& path) {
    if (!rt::has_hdf5_signature(path)) return;
    std::fflush(nullptr);
    const pid_t child = fork();
    if (child < 0) return; // no process to spare: read in this one
    if (child == 0) {
        alarm(probe_seconds);
        if (limit_address_space) {
            const rlim_t four_gib = rlim_t{4} << 30;
            const rlimit memory{four_gib, four_gib};
            setrlimit(RLIMIT_AS, &memory);
        }
        std::freopen("/dev/null", "w", stderr);
        try {
            rt::TableSet set;
            rt::load_table_file(path, set);
            summarise_table(path);
        } catch (...) {
        }
        _exit(0);
    }
    int status = 0;
    while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
    }
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return;
    if (!WIFSIGNALED(status)) // a sanitizer's report, or an exit from inside HDF5
        throw InputError(path + ": reading the file failed in HDF5 (exit status " +
                         std::to_string(WEXITSTATUS(status)) + "): damaged or crafted; refused");
    const int signal = WTERMSIG(status);
    throw InputError(path +
                     (signal == SIGALRM
                          ? ": HDF5 did not finish reading the file within " +
                                std::to_string(probe_seconds) + " s (damaged or crafted)"
                          : ": HDF5 crashed reading the file (" + std::string(strsignal(signal)) +
                                "): damaged or crafted; refused"));
}

} // namespace propload
