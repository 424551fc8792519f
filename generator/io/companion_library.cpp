#include "companion_library.hpp"

namespace propload {

std::filesystem::path companion_library(const char* file_name) {
    std::error_code error;
    const auto executable = std::filesystem::read_symlink("/proc/self/exe", error);
    if (error) return {};
    for (const auto& dir :
         {executable.parent_path(), executable.parent_path() / PROPLOAD_COMPANION_INSTALL_DIR}) {
        const auto candidate = dir / file_name;
        if (std::filesystem::exists(candidate, error)) return candidate.lexically_normal();
    }
    return {};
}

} // namespace propload
