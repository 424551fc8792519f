#pragma once
// `propload generate`: fills the tables of a grid spec for a propeller, in parallel over rows
// (J, pitch, alpha) with dynamic scheduling on threads, or over MPI ranks; resumable; ends with
// the interpolation-error estimate.
#include "../model/propeller.hpp"
#include "cross_flow_tables.hpp"
#include "grid_spec.hpp"
#include "table_writer.hpp"

#include <string>

namespace propload {

struct GenerateSettings {
    int threads = 0; // 0: all cores
    bool resume = false;
    bool progress = true;             // on a terminal: points done of total, rate, ETA
    int error_samples = 64;           // version 1: cell centres of the error estimate
    int achieved_error_points = 2000; // version 2: random points of the achieved error
    int unsteady_error_points = 200;  // version 2: the same for the unsteady tables
};

struct GenerateReport {
    long rows_total = 0, rows_computed = 0;
    long steady_points = 0, unsteady_points = 0; // computed in this run
    long flagged_points = 0;
    double seconds = 0.0, steady_seconds = 0.0,
           unsteady_seconds = 0.0; // wall, and summed thread time
    ErrorEstimate steady_error, d_alpha_error, d_beta_error;
    // Version 2.
    long placement_evaluations = 0; // model evaluations made to place the breakpoints
    long resumed_evaluations = 0;   // taken back from the progress log (--resume)
    bool budget_reached = false;    // placement stopped at the grid's maxPoints
    AchievedError achieved;
    long unsteady_placement_evaluations = 0; // unsteady nodes computed to place its breakpoints
    bool unsteady_budget_reached = false;    // stopped at the grid's unsteadyMaxPoints
    std::array<AchievedError, 2> achieved_unsteady; // d_alpha, d_beta
};

GenerateReport generate_table(const Propeller& propeller, const GridSpec& grid,
                              const std::string& output, const TableProvenance& provenance,
                              const GenerateSettings& settings,
                              const TableWriter::Parallel* parallel = nullptr);

} // namespace propload
