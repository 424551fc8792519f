#pragma once
// A table of format version 2 in memory (schemas/table-v2.md): the steady coefficients over
// (J_axial, pitch, J_cross) and the unsteady derivatives over (J_axial, pitch, J_cross, freq),
// in the reference frame where the cross-flow runs along +z (alpha = theta, beta = 0), with the
// error the steady table achieves against the model at fresh random points.
#include "../model/propeller.hpp"

#include <array>
#include <complex>
#include <cstdint>
#include <vector>

namespace propload {

// Per component, relative to its range (component_ranges), attached and stalled flow apart.
struct AchievedError {
    int samples[2] = {0, 0}; // attached, stalled
    std::array<double, 6> rms[2] = {}, max[2] = {};
    // One point's relative error per component (regime 0 attached, 1 stalled): into the largest,
    // and into the sum of squares that finish() turns into the rms.
    void add(int regime, const std::array<double, 6>& errors);
    void finish();
};

struct CrossFlowTables {
    std::vector<double> j_axial, pitch_rad, j_cross; // steady axes
    std::vector<double> steady;                      // [ja][pitch][jc][6]
    std::vector<std::uint8_t> steady_status;
    std::vector<double> unsteady_j_axial, unsteady_pitch_rad, unsteady_j_cross, freq;
    std::vector<std::complex<double>> d_alpha, d_beta; // [ja][pitch][jc][freq][6]
    std::vector<std::uint8_t> unsteady_status;
    double target_error = 0.0; // 0: the axes as given
    std::array<double, 6> component_range{};
    AchievedError achieved;
    double unsteady_target_error = 0.0;             // 0: the grid's axes as given
    std::array<double, 6> unsteady_scale{};         // unsteady_scales of d_alpha and d_beta
    std::array<AchievedError, 2> achieved_unsteady; // d_alpha, d_beta
};

using NodeKey = std::array<double, 3>; // a node of the steady table: (J_axial, pitch, J_cross)

// The operating point of a reference-frame node: J = |(J_axial, J_cross)|, alpha = theta.
OperatingPoint reference_operating_point(double j_axial, double pitch_rad, double j_cross);

// The steady model at a node of the reference frame.
struct ReferenceSample {
    std::array<double, 6> coefficients{};
    bool converged = false, stalled = false;
};
ReferenceSample reference_sample(const Propeller& propeller, const SteadyOptions& options,
                                 double j_axial, double pitch_rad, double j_cross);

// The range of each component, from values at a table's nodes (6 per point): max - min; for a
// table of format 2 (reference-frame values, turned by the lookups through every direction),
// twice the largest magnitude of (CFy, CFz) or (CMy, CMz) for the in-plane pairs. A range below
// 1e-6 of the largest is raised to that floor (a component zero by symmetry).
std::array<double, 6> component_ranges(const std::vector<double>& values,
                                       bool in_plane_pairs_turn = true);

// Without phase lag the reference frame (cross-flow along +z, beta = 0) is a mirror plane of the
// disk: CFy and CMy of the steady loads and of d/dalpha are zero, and so are CFx, CFz, CMx and
// CMz of d/dbeta (even functions of beta). The integrals give them as round-off (1e-18 of the
// others); the tables store them as exact zeros, which the runtime then neither reads nor
// blends (rt::LookupTable::prepare). With phase lag the steady loads lose the mirror, and
// nothing is changed (the derivatives would keep it, the unsteady model having no phase lag,
// but are left as computed: a file's zeros then mean one thing).
void zero_steady_by_mirror_symmetry(std::vector<double>& steady); // [point][6]
void zero_derivatives_by_mirror_symmetry(std::vector<std::complex<double>>& d_alpha,
                                         std::vector<std::complex<double>>& d_beta);

// The scale of each component of the unsteady derivatives: its largest complex modulus in
// d_alpha and d_beta ([point][6]) together, the in-plane pairs pooled (they turn into each other
// with the direction of the cross-flow), raised to 1e-6 of the largest (a component zero by
// symmetry).
std::array<double, 6> unsteady_scales(const std::vector<std::complex<double>>& d_alpha,
                                      const std::vector<std::complex<double>>& d_beta);

} // namespace propload
