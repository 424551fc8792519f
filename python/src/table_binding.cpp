// The runtime's tables over the C ABI (runtime.h): open, batch lookups over 1-D arrays of equal
// length, axes, and the words for the flag bits. propload.Table broadcasts on top.
#include "../../generator/io/input_error.hpp"
#include "bindings.hpp"
#include "propload/runtime.h"

#include <pybind11/complex.h>
#include <pybind11/numpy.h>

#include <complex>
#include <cstdint>
#include <string>

namespace py = pybind11;

namespace propload::python {

namespace {

using Points = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::size_t common_size(const char* what, const Points& a, const Points& b, const Points& c,
                        const Points& d) {
    for (const Points* p : {&a, &b, &c, &d}) {
        if (p->ndim() != 1 || p->size() != a.size())
            throw InputError(std::string(what) + ": the four arguments must be 1-D of one length");
    }
    return static_cast<std::size_t>(a.size());
}

class Table {
  public:
    Table(const std::string& path, bool extrapolate) {
        char err[1024] = {0};
        const unsigned options = extrapolate ? PROPLOAD_RT_EXTRAPOLATE : PROPLOAD_RT_CLAMP;
        if (propload_rt_open_ex(path.c_str(), options, &table_, err, sizeof err) != 0)
            throw InputError(err);
    }
    Table(const Table&) = delete;
    Table& operator=(const Table&) = delete;
    ~Table() { propload_rt_close(table_); }

    py::tuple steady(const Points& J, const Points& pitch, const Points& alpha,
                     const Points& beta) const {
        const std::size_t n = common_size("steady", J, pitch, alpha, beta);
        py::array_t<double> coeff({n, std::size_t{6}});
        py::array_t<std::uint32_t> flags(n);
        static_assert(sizeof(unsigned) == sizeof(std::uint32_t));
        {
            py::gil_scoped_release unlocked;
            propload_rt_steady_batch(table_, n, J.data(), pitch.data(), alpha.data(), beta.data(),
                                     coeff.mutable_data(),
                                     reinterpret_cast<unsigned*>(flags.mutable_data()));
        }
        return py::make_tuple(coeff, flags);
    }

    py::tuple unsteady(int wrt, const Points& J, const Points& pitch, const Points& alpha,
                       const Points& freq) const {
        const std::size_t n = common_size("unsteady", J, pitch, alpha, freq);
        py::array_t<std::complex<double>> coeff({n, std::size_t{6}});
        py::array_t<std::uint32_t> flags(n);
        {
            py::gil_scoped_release unlocked;
            auto* out = coeff.mutable_data();
            auto* flag = flags.mutable_data();
            double re[6], im[6];
            for (std::size_t i = 0; i < n; ++i) {
                flag[i] = propload_rt_unsteady(table_, wrt, J.data()[i], pitch.data()[i],
                                               alpha.data()[i], freq.data()[i], re, im);
                for (std::size_t c = 0; c < 6; ++c)
                    out[6 * i + c] = {re[c], im[c]};
            }
        }
        return py::make_tuple(coeff, flags);
    }

    // Version 2's velocity entry: (pitch, u, v, w, n) arrays, one diameter.
    py::tuple steady_velocity(const Points& pitch, const Points& u, const Points& v,
                              const Points& w, const Points& n, double diameter) const {
        const std::size_t count = common_size("steady_velocity", pitch, u, v, w);
        if (n.ndim() != 1 || static_cast<std::size_t>(n.size()) != count)
            throw InputError("steady_velocity: the arguments must be 1-D of one length");
        py::array_t<double> coeff({count, std::size_t{6}});
        py::array_t<std::uint32_t> flags(count);
        {
            py::gil_scoped_release unlocked;
            propload_rt_steady_velocity_batch(table_, count, pitch.data(), u.data(), v.data(),
                                              w.data(), n.data(), diameter, coeff.mutable_data(),
                                              reinterpret_cast<unsigned*>(flags.mutable_data()));
        }
        return py::make_tuple(coeff, flags);
    }

    // Both derivatives at any (alpha, beta): (d_alpha, d_beta, flags).
    py::tuple derivatives(const Points& J, const Points& pitch, const Points& alpha,
                          const Points& beta, const Points& freq) const {
        const std::size_t n = common_size("derivatives", J, pitch, alpha, beta);
        if (freq.ndim() != 1 || static_cast<std::size_t>(freq.size()) != n)
            throw InputError("derivatives: the arguments must be 1-D of one length");
        py::array_t<std::complex<double>> d_alpha({n, std::size_t{6}}), d_beta({n, std::size_t{6}});
        py::array_t<std::uint32_t> flags(n);
        {
            py::gil_scoped_release unlocked;
            auto* a = d_alpha.mutable_data();
            auto* b = d_beta.mutable_data();
            auto* flag = flags.mutable_data();
            double ar[6], ai[6], br[6], bi[6];
            for (std::size_t i = 0; i < n; ++i) {
                flag[i] = propload_rt_unsteady_derivatives(table_, J.data()[i], pitch.data()[i],
                                                           alpha.data()[i], beta.data()[i],
                                                           freq.data()[i], ar, ai, br, bi);
                for (std::size_t c = 0; c < 6; ++c) {
                    a[6 * i + c] = {ar[c], ai[c]};
                    b[6 * i + c] = {br[c], bi[c]};
                }
            }
        }
        return py::make_tuple(d_alpha, d_beta, flags);
    }

    int format_version() const { return propload_rt_format_version(table_); }

    std::string flag_text(std::uint32_t flags, int table) const {
        std::string text(propload_rt_table_flag_text(table_, flags, table, nullptr, 0), '\0');
        propload_rt_table_flag_text(table_, flags, table, text.data(), text.size() + 1);
        return text;
    }

    py::array_t<double> axis(int table, int axis) const {
        const std::size_t n = propload_rt_axis(table_, table, axis, nullptr, 0);
        py::array_t<double> values(n);
        propload_rt_axis(table_, table, axis, values.mutable_data(), n);
        return values;
    }

  private:
    propload_rt_table* table_ = nullptr;
};

std::string flag_text(std::uint32_t flags, int table) {
    std::string text(propload_rt_flag_text(flags, table, nullptr, 0), '\0');
    propload_rt_flag_text(flags, table, text.data(), text.size() + 1);
    return text;
}

} // namespace

void bind_table(py::module_& m) {
    py::class_<Table>(m, "_Table")
        .def(py::init<const std::string&, bool>(), py::arg("path"), py::arg("extrapolate"))
        .def("steady", &Table::steady)
        .def("unsteady", &Table::unsteady)
        .def("steady_velocity", &Table::steady_velocity)
        .def("derivatives", &Table::derivatives)
        .def("format_version", &Table::format_version)
        .def("flag_text", &Table::flag_text)
        .def("axis", &Table::axis, py::arg("table"), py::arg("axis"));
    m.def("flag_text", &flag_text, py::arg("flags"), py::arg("table") = 0,
          "The flag bits of a lookup in words (the runtime's propload_rt_flag_text); table 0 "
          "steady, 1 d_alpha, 2 d_beta.");
    m.attr("FLAGGED_POINT") = PROPLOAD_RT_FLAGGED_POINT;
    m.attr("NO_TABLE") = PROPLOAD_RT_NO_TABLE;
}

} // namespace propload::python
