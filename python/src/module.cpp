// propload._propload: the compiled half of `import propload` (the numpy broadcasting and the
// checks of the arguments are in propload/__init__.py).
#include "../../generator/io/input_error.hpp"
#include "bindings.hpp"

PYBIND11_MODULE(_propload, m) {
    m.doc() = "propload's runtime tables and BEM model (use the package propload)";
    pybind11::register_exception<propload::InputError>(m, "InputError", PyExc_ValueError);
    propload::python::bind_table(m);
    propload::python::bind_model(m);
}
