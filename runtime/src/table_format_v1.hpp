#pragma once
// HDF5 table format version 1 (schemas/table-v1.md): the names shared by the writer
// (`propload generate`) and the readers (runtime, `propload inspect`). Angles in radians.
namespace propload::table_v1 {

inline constexpr const char* schema_name = "propload-table";
inline constexpr int schema_version = 1;

inline constexpr const char* axes_group = "/axes";
inline constexpr const char* axis_names[5] = {"J", "pitch", "alpha", "beta", "freq"};
inline constexpr const char* axis_units[5] = {"1", "rad", "rad", "rad", "1"};
inline constexpr const char* axis_long_names[5] = {
    "advance ratio J = V/(nD)", "blade pitch added to the twist", "inflow angle alpha",
    "sideslip angle beta", "excitation frequency over rotational frequency f/n"};

inline constexpr const char* steady_group = "/steady";
inline constexpr const char* steady_coefficients = "/steady/coefficients";
inline constexpr const char* steady_status = "/steady/status";
inline constexpr const char* unsteady_group = "/unsteady";
inline constexpr const char* unsteady_d_alpha = "/unsteady/d_alpha";
inline constexpr const char* unsteady_d_beta = "/unsteady/d_beta";
inline constexpr const char* unsteady_status = "/unsteady/status";

// Root attributes.
inline constexpr const char* attr_schema = "schema";
inline constexpr const char* attr_schema_version = "schema_version";
inline constexpr const char* attr_complete = "complete";
inline constexpr const char* attr_options = "options"; // JSON; "steady"/"unsteady": which tables
// "sha256 in the user block" when the file's digest is in its user block (file_digest.hpp).
inline constexpr const char* attr_file_digest = "file_digest";
inline constexpr const char* file_digest_kind = "sha256 in the user block";

} // namespace propload::table_v1
