#include "steady_output.hpp"
#include "../model/angle.hpp"
#include <cmath>

#include "../io/text_file.hpp"

#include <cstdio>
#include <numbers>
#include <sstream>

namespace propload {

namespace {

const char* status_name(SectionStatus s) {
    switch (s) {
    case SectionStatus::newton:
        return "newton";
    case SectionStatus::fallback:
        return "fallback";
    case SectionStatus::no_flow:
        return "no_flow";
    case SectionStatus::failed:
        return "failed";
    }
    return "?";
}
} // namespace

PointLabel point_label(const Propeller& propeller, const OperatingPoint& op) {
    return {op.advance_ratio, op.pitch_rad, op.pitch_rad - propeller.pitch_for_beta75(0.0),
            op.alpha_rad, op.beta_rad};
}

JsonObject steady_json(const PointLabel& point, const SteadyResult& result) {
    JsonObject json;
    for (std::size_t j = 0; j < load_component_count; ++j)
        json.number(load_component_names[j], result.coefficients[j]);
    json.number("CT", result.ct).number("CP", result.cp).number("eta", result.efficiency);
    json.boolean("converged", result.converged());
    json.number("J", point.advance_ratio)
        .number("pitch_deg", point.pitch_rad / deg)
        .number("beta75_deg", point.beta75_rad / deg)
        .number("alpha_deg", point.alpha_rad / deg)
        .number("beta_deg", point.beta_rad / deg);
    json.integer("section_solves", result.counts.sections)
        .integer("newton_sections", result.counts.newton)
        .integer("fallback_sections", result.counts.fallback)
        .integer("failed_sections", result.counts.failed)
        .boolean("integration_converged", result.integration_converged)
        .number("multiple_solutions", // null unless the census ran (eval --census)
                result.multiple_solutions_fraction.value_or(std::nan("")));
    return json;
}

std::string steady_csv_header() {
    return "J,pitch_deg,beta75_deg,alpha_deg,beta_deg,CFx,CFy,CFz,CMx,CMy,CMz,CT,CP,eta,converged";
}

std::string steady_csv_row(const PointLabel& point, const SteadyResult& result) {
    std::ostringstream row;
    row << json_number(point.advance_ratio) << ',' << json_number(point.pitch_rad / deg) << ','
        << json_number(point.beta75_rad / deg) << ',' << json_number(point.alpha_rad / deg) << ','
        << json_number(point.beta_rad / deg);
    for (const double c : result.coefficients)
        row << ',' << json_number(c);
    row << ',' << json_number(result.ct) << ',' << json_number(result.cp) << ','
        << json_number(result.efficiency) << ',' << (result.converged() ? 1 : 0);
    return row.str();
}

std::string steady_text(const std::string& name, const PointLabel& point,
                        const SteadyResult& result) {
    std::ostringstream out;
    char line[256];
    std::snprintf(line, sizeof line,
                  "J %.4f  pitch %.3f deg  beta75 %.3f deg  alpha %.3f deg  beta %.3f deg\n",
                  point.advance_ratio, point.pitch_rad / deg, point.beta75_rad / deg,
                  point.alpha_rad / deg, point.beta_rad / deg);
    out << "propeller " << name << '\n' << line;
    for (std::size_t j = 0; j < load_component_count; ++j) {
        std::snprintf(line, sizeof line, "%-4s % .8e\n", load_component_names[j],
                      result.coefficients[j]);
        out << line;
    }
    std::snprintf(line, sizeof line, "CT   % .6f\nCP   % .6f\neta  % .6f\n", result.ct, result.cp,
                  result.efficiency);
    out << line;
    char census[64] = "several solutions not checked (--census)";
    if (result.multiple_solutions_fraction) {
        std::snprintf(census, sizeof census, "several solutions on %.1f %% of the disk",
                      100.0 * *result.multiple_solutions_fraction);
    }
    std::snprintf(line, sizeof line,
                  "converged %s (%ld section solves: %ld Newton, %ld fallback, %ld failed; "
                  "integration %s; %s)\n",
                  result.converged() ? "yes" : "NO", result.counts.sections, result.counts.newton,
                  result.counts.fallback, result.counts.failed,
                  result.integration_converged ? "converged" : "NOT converged", census);
    out << line;
    return out.str();
}

void write_sections_csv(const std::string& path, const std::vector<SectionRecord>& sections) {
    std::ostringstream out;
    out << "r_m,gamma_deg,lambda_a,lambda_r,phi_deg,alpha_b_deg,F,ct,cq,phase_lag_deg,status\n";
    for (const auto& s : sections) {
        out << json_number(s.r_m) << ',' << json_number(s.gamma_rad / deg) << ','
            << json_number(s.lambda_a) << ',' << json_number(s.lambda_r) << ','
            << json_number(s.phi_rad / deg) << ',' << json_number(s.alpha_b_rad / deg) << ','
            << json_number(s.tip_loss) << ',' << json_number(s.ct) << ',' << json_number(s.cq)
            << ',' << json_number(s.phase_lag_rad / deg) << ',' << status_name(s.status) << '\n';
    }
    write_text_file_atomically(path, out.str());
}

} // namespace propload
