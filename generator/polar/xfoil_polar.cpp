#include "xfoil_polar.hpp"
#include "../model/angle.hpp"

#include "../io/companion_library.hpp"
#include "../io/input_error.hpp"
#include "../io/number_table.hpp"
#include "../io/text_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <numbers>
#include <sstream>

#include <unistd.h>

namespace propload {

namespace {

bool on_path(const std::string& program) {
    return std::system(("command -v " + program + " >/dev/null 2>&1").c_str()) == 0;
}

std::string shell_quote(const std::string& s) {
    std::string q = "'";
    for (const char c : s)
        q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

// Reads x y rows (a first line that is not numbers is the airfoil's name) and checks them.
std::string normalised_coordinates(const std::string& path, std::string& name) {
    const std::string text = read_text_file(path, "airfoil coordinates");
    const auto first_break = text.find('\n');
    const std::string first = text.substr(0, first_break);
    std::string body = text;
    double probe = 0.0;
    if (std::sscanf(first.c_str(), "%lf", &probe) != 1) {
        name = first;
        while (!name.empty() && (name.back() == '\r' || name.back() == ' '))
            name.pop_back();
        body = first_break == std::string::npos ? "" : text.substr(first_break + 1);
    }
    const auto table =
        parse_number_table(body, {2, 2}, path, name.empty() ? 1 : 2, "coordinates (x y)");
    if (table.rows.size() < 20) {
        throw InputError(located(path, 0,
                                 "coordinates: " + std::to_string(table.rows.size()) +
                                     " points; at least 20 are needed"));
    }
    std::ostringstream out;
    out << (name.empty() ? "airfoil" : name) << '\n';
    for (const auto& row : table.rows)
        out << row[0] << ' ' << row[1] << '\n';
    return out.str();
}

// The trap-neutralising library (xfoil_no_fpe_traps.c): PROPLOAD_XFOIL_SHIM if set, else the
// companion library. Empty when none is found; xfoil then runs with its traps, which works on
// CPUs without AVX-512.
std::filesystem::path no_fpe_traps_library() {
    if (const char* given = std::getenv("PROPLOAD_XFOIL_SHIM"); given && *given) return given;
    return companion_library(PROPLOAD_XFOIL_SHIM_NAME);
}

std::vector<double> sweep(double from, double to, double step) {
    std::vector<double> angles;
    const int n = static_cast<int>(std::floor(std::abs(to - from) / step + 1e-9));
    for (int i = 0; i <= n; ++i)
        angles.push_back(from + (to > from ? 1.0 : -1.0) * i * step);
    return angles;
}

std::string format(double v) {
    char s[32];
    std::snprintf(s, sizeof s, "%g", v);
    return s;
}

} // namespace

XfoilPolar run_xfoil(const XfoilRequest& request, const std::string& program_version,
                     const std::string& date) {
    if (!on_path("xfoil")) {
        throw InputError(
            "xfoil is needed: install the Debian package xfoil (scripts/setup.sh does)");
    }
    if (!(request.reynolds > 0.0) || !(request.mach >= 0.0 && request.mach < 1.0) ||
        !(request.ncrit > 0.0) || !(request.alpha_step_deg > 0.0) ||
        !(request.alpha_max_deg > request.alpha_min_deg)) {
        throw InputError(
            "xfoil: need --re > 0, 0 <= --mach < 1, --ncrit > 0 and an increasing --alpha range");
    }
    XfoilPolar result;
    const auto work =
        std::filesystem::temp_directory_path() /
        ("propload-xfoil-" + std::to_string(std::rand()) + "-" + std::to_string(::getpid()));
    std::filesystem::create_directories(work);
    struct Cleanup {
        std::filesystem::path dir;
        ~Cleanup() {
            std::error_code ignored;
            std::filesystem::remove_all(dir, ignored);
        }
    } cleanup{work};

    // PLOP / G F: graphics off, so that no X display is needed.
    std::ostringstream script;
    script << "PLOP\nG F\n\n";
    if (!request.naca.empty()) {
        result.airfoil_name = "NACA " + request.naca;
        script << "NACA " << request.naca << '\n';
    } else {
        std::string name;
        write_text_file_atomically((work / "airfoil.dat").string(),
                                   normalised_coordinates(request.coordinates_path, name));
        result.airfoil_name = name.empty() ? request.coordinates_path : name;
        script << "LOAD airfoil.dat\n";
    }
    script << "PANE\nOPER\nVISC " << request.reynolds << "\nMACH " << request.mach << "\nVPAR\nN "
           << request.ncrit << "\n\nITER " << request.iterations << "\nPACC\npolar.txt\n\n";
    const double step = request.alpha_step_deg;
    std::vector<double> requested;
    if (request.alpha_max_deg > 0.0 && request.alpha_min_deg < 0.0) {
        script << "ASEQ 0 " << request.alpha_max_deg << ' ' << step << "\nINIT\nASEQ 0 "
               << request.alpha_min_deg << ' ' << -step << '\n';
        requested = sweep(0.0, request.alpha_max_deg, step);
        const auto down = sweep(0.0, request.alpha_min_deg, step);
        requested.insert(requested.end(), down.begin() + 1, down.end());
    } else {
        script << "ASEQ " << request.alpha_min_deg << ' ' << request.alpha_max_deg << ' ' << step
               << '\n';
        requested = sweep(request.alpha_min_deg, request.alpha_max_deg, step);
    }
    script << "PACC\n\nQUIT\n";
    write_text_file_atomically((work / "input.txt").string(), script.str());

    const auto shim = no_fpe_traps_library();
    const std::string preload =
        shim.empty() ? std::string() : "LD_PRELOAD=" + shell_quote(shim.string()) + " ";
    // Only the end of XFOIL's output is kept (a run that does not converge prints megabytes),
    // with its exit status as the last line.
    const std::string command = "cd " + shell_quote(work.string()) + " && (env -u DISPLAY " +
                                preload +
                                "timeout 600 xfoil < input.txt; echo \"xfoil exit status $?\") "
                                "2>&1 | tail -c 8192 > log.txt";
    std::system(command.c_str());
    const auto polar_path = work / "polar.txt";
    const std::string polar_text = std::filesystem::exists(polar_path)
                                       ? read_text_file(polar_path.string(), "XFOIL polar")
                                       : "";

    // Rows after the dashed line: alpha CL CD CDp CM Top_Xtr Bot_Xtr ...
    std::map<double, std::pair<double, double>> converged;
    const auto dashes = polar_text.find("------");
    if (dashes != std::string::npos) {
        std::istringstream rows(polar_text.substr(polar_text.find('\n', dashes) + 1));
        for (std::string line; std::getline(rows, line);) {
            double a, cl, cd;
            if (std::sscanf(line.c_str(), "%lf %lf %lf", &a, &cl, &cd) == 3 && std::isfinite(cl) &&
                std::isfinite(cd)) {
                converged[std::round(a * 1e6) / 1e6] = {cl, cd};
            }
        }
    }
    if (converged.size() < 4) {
        std::string log;
        if (std::filesystem::exists(work / "log.txt"))
            log = read_text_file((work / "log.txt").string(), "XFOIL log");
        const auto tail = log.size() > 800 ? log.substr(log.size() - 800) : log;
        const bool trapped = log.find("Floating-point exception") != std::string::npos ||
                             log.find("SIGFPE") != std::string::npos;
        const std::string trap_hint =
            trapped && shim.empty()
                ? " XFOIL stopped on a floating-point trap and " PROPLOAD_XFOIL_SHIM_NAME
                  " was not found beside propload; set PROPLOAD_XFOIL_SHIM to its path."
                : "";
        throw InputError("xfoil: " + result.airfoil_name + " at Re " + format(request.reynolds) +
                         " converged at " + std::to_string(converged.size()) +
                         " angle(s) only; no polar written." + trap_hint +
                         " End of XFOIL's output:\n" + tail);
    }

    std::sort(requested.begin(), requested.end());
    const double lowest = converged.begin()->first, highest = converged.rbegin()->first;
    for (const double a : requested) {
        const double key = std::round(a * 1e6) / 1e6;
        if (converged.count(key)) continue;
        result.unconverged_deg.push_back(key);
    }
    std::vector<std::pair<double, std::pair<double, double>>> points(converged.begin(),
                                                                     converged.end());
    for (const double a : result.unconverged_deg) {
        if (a < lowest || a > highest) continue;
        const auto upper = converged.upper_bound(a);
        const auto lower = std::prev(upper);
        const double w = (a - lower->first) / (upper->first - lower->first);
        points.push_back({a,
                          {(1 - w) * lower->second.first + w * upper->second.first,
                           (1 - w) * lower->second.second + w * upper->second.second}});
        result.filled_deg.push_back(a);
    }
    std::sort(points.begin(), points.end());
    for (const auto& [a, c] : points) {
        result.table.alpha_rad.push_back(a * deg);
        result.table.lift.push_back(c.first);
        result.table.drag.push_back(c.second);
    }
    result.table.source = "XFOIL " + result.airfoil_name;

    const auto list = [](const std::vector<double>& v) {
        std::string s;
        for (const double a : v)
            s += (s.empty() ? "" : " ") + format(a);
        return s.empty() ? std::string("none") : s;
    };
    result.header = {
        " airfoil: " + result.airfoil_name +
            (request.naca.empty() ? " (coordinates " + request.coordinates_path + ")" : ""),
        " Re = " + format(request.reynolds) + ", Mach = " + format(request.mach) +
            ", ncrit = " + format(request.ncrit),
        " program: XFOIL 6.99 (Debian package xfoil), graphics off, FP traps off, PANE, ITER " +
            std::to_string(request.iterations) + ", sweeps from 0 deg; driven by " +
            program_version,
        " date: " + date,
        " requested alpha: " + format(request.alpha_min_deg) + " to " +
            format(request.alpha_max_deg) + " step " + format(step) + " deg",
        " not converged (deg): " + list(result.unconverged_deg),
        " filled by linear interpolation between converged neighbours (deg): " +
            list(result.filled_deg),
        " extension: none (use propload polar extend)"};
    return result;
}

} // namespace propload
