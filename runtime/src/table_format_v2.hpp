#pragma once
// HDF5 table format version 2 (schemas/table-v2.md): what it changes of version 1
// (table_format_v1.hpp, whose groups, datasets and root attributes it keeps). The axes are
// those of the rotor's symmetry (wind_frame.hpp), the steady table is 3-D, the derivatives are
// in the reference frame (cross-flow along +z, i.e. alpha = theta, beta = 0), and the
// coefficients carry the error achieved against the model on fresh random points.
namespace propload::table_v2 {

inline constexpr int schema_version = 2;

inline constexpr const char* axis_names[4] = {"J_axial", "pitch", "J_cross", "freq"};
inline constexpr const char* axis_units[4] = {"1", "rad", "1", "1"};
inline constexpr const char* axis_long_names[4] = {
    "axial advance ratio u/(nD) = J cos(theta)", "blade pitch added to the twist",
    "cross-flow advance ratio sqrt(v^2 + w^2)/(nD) = J sin(theta)",
    "excitation frequency over rotational frequency f/n"};

// Root attribute: the frame the tables are stored in.
inline constexpr const char* attr_frame = "frame";
inline constexpr const char* frame_name = "cross-flow along +z";

// Attributes of /steady/coefficients (float64[6] unless said): the breakpoint placement's
// target, each component's range, and the error achieved at random points that are not nodes,
// relative to the range, attached and stalled flow apart (int: sample counts).
inline constexpr const char* attr_target_error = "target_error"; // float64; 0: explicit axes
inline constexpr const char* attr_component_range = "component_range";
inline constexpr const char* attr_achieved_samples[2] = {"achieved_error_samples_attached",
                                                         "achieved_error_samples_stalled"};
inline constexpr const char* attr_achieved_rms[2] = {"achieved_error_relative_rms_attached",
                                                     "achieved_error_relative_rms_stalled"};
inline constexpr const char* attr_achieved_max[2] = {"achieved_error_relative_max_attached",
                                                     "achieved_error_relative_max_stalled"};

} // namespace propload::table_v2
