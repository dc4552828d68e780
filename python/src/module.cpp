// The extension module uvms._uvms: the library's objects and algorithms for Python. The package
// uvms (python/uvms/__init__.py) re-exports them and adds the pure-Python parts.
#include <nanobind/stl/string.h>

#include <string>

#include "common.hpp"
#define UVMS_NUMPY_IMPORT
#include "numpy_api.hpp"
#include "uvms/model/error.hpp"
#include "uvms/version.hpp"

namespace uvms::python {
namespace {

// uvms.InputError (a ValueError) with the C++ error's file, line, key and reason as attributes
void register_input_error(nb::module_& m) {
  // kept for the life of the process (no destructor runs after the interpreter has gone)
  static PyObject* type = PyErr_NewExceptionWithDoc(
      "uvms.InputError",
      "Bad input in a model, state or scenario file, an override, or a model edited from Python.\n"
      "Its text reads FILE:LINE: KEY: what is wrong; the attributes file, line (0 when not\n"
      "known), key and reason hold the parts.",
      PyExc_ValueError, nullptr);
  m.attr("InputError") = nb::handle(type);
  nb::register_exception_translator([](const std::exception_ptr& p, void*) {
    try {
      std::rethrow_exception(p);
    } catch (const InputError& e) {
      nb::object exc = nb::handle(type)(e.what());
      exc.attr("file") = e.file();
      exc.attr("line") = e.line();
      exc.attr("key") = e.key();
      exc.attr("reason") = e.reason();
      PyErr_SetObject(type, exc.ptr());
    }
  });
}

}  // namespace
}  // namespace uvms::python

NB_MODULE(_uvms, m) {
  using namespace uvms::python;
  m.doc() = "uvms: underwater vehicle-manipulator simulation and resolved acceleration control";
  m.attr("__version__") = uvms::kVersion;
  if (_import_array() < 0) throw nb::python_error();  // NumPy's C API table
  register_input_error(m);
  bind_model(m);
  bind_state(m);
  bind_algorithms(m);
  bind_simulation(m);
  bind_control(m);
  bind_scenario(m);
  bind_campaign(m);
}
