#pragma once
// What `propload inspect` reports of a table file: provenance, axes, status counts, error
// estimates and achieved errors; and the check (the runtime loader's checks: schema, version,
// complete, shapes, every chunk's Fletcher32 checksum, no point left uncomputed).
#include <string>
#include <vector>

namespace propload {

struct TableSummary {
    std::string schema, program_version, creation_time, case_name, case_sha256, grid_sha256,
        options;
    long long schema_version = 0, complete = 0;
    std::string case_xml;                          // the case file the table was made from
    double blade_angle_075R_at_zero_pitch_rad = 0; // beta75 = pitch + this
    struct Axis {
        std::string name, units;
        std::vector<double> values;
    };
    std::vector<Axis> axes;
    struct Dataset {
        std::string name;
        long long not_computed = 0, converged = 0, flagged = 0;
        int error_samples = 0;
        std::vector<double> error_relative_max, error_relative_rms;
        // Format version 2, steady table: the placement's target and the error achieved at
        // random points, attached [0] and stalled [1] flow (empty when absent).
        double target_error = 0.0;
        int achieved_samples[2] = {0, 0};
        std::vector<double> achieved_rms[2], achieved_max[2];
    };
    std::vector<Dataset> datasets;
};

// Throws InputError when the file is not HDF5 or not a propload table at all.
TableSummary summarise_table(const std::string& path);
// Empty when the file is a complete, intact table (format version 1 or 2); else the reason.
std::string check_table(const std::string& path);

} // namespace propload
