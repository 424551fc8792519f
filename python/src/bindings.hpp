#pragma once
// The parts of the extension module propload._propload, each adding its functions and classes.
#include <pybind11/pybind11.h>

namespace propload::python {

void bind_table(pybind11::module_& m); // the runtime's tables (C ABI)
void bind_model(pybind11::module_& m); // case files and the BEM model

} // namespace propload::python
