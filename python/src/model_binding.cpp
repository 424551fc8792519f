// Case files and the BEM model at single operating points (radians); propload.evaluate and
// propload.unsteady broadcast on top.
#include "../../generator/io/case_file.hpp"
#include "../../generator/model/unsteady.hpp"
#include "bindings.hpp"

#include <pybind11/complex.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <complex>
#include <string>
#include <vector>

namespace py = pybind11;

namespace propload::python {

namespace {

SteadyOptions model_options(double tolerance, bool phase_lag) {
    SteadyOptions options;
    options.integration.tolerance = tolerance;
    options.phase_lag = phase_lag;
    return options;
}

py::tuple steady(const CaseFile& c, double J, double pitch, double alpha, double beta,
                 double tolerance, bool phase_lag) {
    SteadyResult r;
    {
        py::gil_scoped_release unlocked;
        r = c.propeller.steady({J, pitch, alpha, beta}, model_options(tolerance, phase_lag));
    }
    return py::make_tuple(r.coefficients, r.converged());
}

py::tuple unsteady(const CaseFile& c, const std::string& wrt, double J, double pitch, double alpha,
                   double beta, const std::vector<double>& freq, double tolerance) {
    const InflowAngle angle = wrt == "alpha" ? InflowAngle::alpha : InflowAngle::beta;
    UnsteadyResult r;
    {
        py::gil_scoped_release unlocked;
        r = unsteady_derivatives(c.propeller, {J, pitch, alpha, beta}, angle, freq,
                                 model_options(tolerance, false));
    }
    py::array_t<std::complex<double>> coeff({freq.size(), load_component_count});
    auto out = coeff.mutable_unchecked<2>();
    for (std::size_t f = 0; f < freq.size(); ++f) {
        for (std::size_t j = 0; j < load_component_count; ++j)
            out(f, j) = r.derivatives[f][j];
    }
    return py::make_tuple(coeff, r.converged());
}

} // namespace

void bind_model(py::module_& m) {
    py::class_<CaseFile>(m, "_Case")
        .def(py::init(&read_case_file), py::arg("path"), py::arg("strict_geometry") = false)
        .def_readonly("path", &CaseFile::path)
        .def_property_readonly("name", [](const CaseFile& c) { return c.propeller.name(); })
        .def_property_readonly("blade_count",
                               [](const CaseFile& c) { return c.propeller.geometry().blade_count; })
        .def_property_readonly(
            "tip_radius_m", [](const CaseFile& c) { return c.propeller.geometry().tip_radius_m; })
        .def_property_readonly(
            "hub_radius_m", [](const CaseFile& c) { return c.propeller.geometry().hub_radius_m; })
        .def("pitch_for_beta75",
             [](const CaseFile& c, double beta75) { return c.propeller.pitch_for_beta75(beta75); })
        .def("steady", &steady)
        .def("unsteady", &unsteady);
}

} // namespace propload::python
