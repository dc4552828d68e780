#pragma once
// Shared by the binding files: the Python-side model and data (with the edit count that keeps a
// Data from outliving its model's parameters), NumPy views and checked array arguments.

#include <nanobind/eigen/dense.h>
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>

#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "uvms/model/data.hpp"
#include "uvms/model/model.hpp"

namespace uvms::python {

namespace nb = nanobind;

/// uvms.Model: the C++ Model and a count of its parameter edits. A Data remembers the count of
/// its model when it was built, and every algorithm refuses a Data built before the model's
/// parameters last changed (Data caches constants of the inertias, drag geometry and joint axes:
/// Model::check covers only the tree).
struct PyModel : Model {
  explicit PyModel(Model m) : Model(std::move(m)) {}
  /// A copy is another model: its Data are its own (a new id, no edits yet).
  PyModel(const PyModel& other) : Model(other) {}
  PyModel(PyModel&&) = default;
  PyModel& operator=(const PyModel&) = delete;
  std::uint64_t edits = 0;
  /// Which Python model object this is (unique in the process).
  std::uint64_t id = next_id();
  /// Runs validate() (throws InputError naming the key) and counts an edit.
  void validated_edit();

 private:
  static std::uint64_t next_id();
};

/// uvms.Data: the C++ Data, built for one model object at its edit count.
struct PyData : Data {
  explicit PyData(const PyModel& model) : Data(model), model_id(model.id), edits(model.edits) {}
  std::uint64_t model_id;
  std::uint64_t edits;
};

/// Throws ValueError unless `data` was built for this `model` object as it is now (the tree and
/// the parameters: a Data built for another model object, even one of the same tree, may hold
/// constants of other parameters). `fn` names the function in the message.
void check_fit(const char* fn, const PyModel& model, const PyData& data);

/// A writable or read-only NumPy view of an Eigen vector or matrix (column-major) that keeps
/// `owner` alive.
nb::object view(double* data, Eigen::Index rows, Eigen::Index cols, nb::handle owner, bool writable,
                bool vector);
template <class Derived>
nb::object vector_view(Eigen::PlainObjectBase<Derived>& v, nb::handle owner, bool writable = true) {
  return view(v.data(), v.size(), 1, owner, writable, true);
}
template <class Derived>
nb::object matrix_view(Eigen::PlainObjectBase<Derived>& m, nb::handle owner, bool writable = true) {
  return view(m.data(), m.rows(), m.cols(), owner, writable, false);
}

/// What an array argument's map points into, for as long as the call needs it: the caller's
/// buffer (released at the end) or a converted copy. Destroy it with the GIL held.
struct ArgHold {
  ArgHold() = default;
  ArgHold(const ArgHold&) = delete;
  ArgHold& operator=(const ArgHold&) = delete;
  ~ArgHold() {
    if (has_buffer) PyBuffer_Release(&buffer);
  }
  Py_buffer buffer{};
  bool has_buffer = false;
  Eigen::VectorXd values;  ///< a list's or tuple's numbers
  nb::object converted;    ///< another array-like, as float64
};

/// A float64 vector argument of `n` entries: anything with a C-contiguous float64 buffer (a
/// NumPy array) without a copy, a list or tuple of numbers, or another array-like of real
/// numbers (integers, float32) converted once. Anything else, or the wrong shape, raises
/// ValueError: "FN: NAME must be a vector of SIZE_NAME = n numbers, got …". The map is valid
/// while `hold` lives.
Eigen::Map<const Eigen::VectorXd> vector_arg(nb::handle h, const char* fn, const char* name,
                                             Eigen::Index n, const char* size_name, ArgHold& hold);
/// The same for a fixed 3-vector.
Eigen::Vector3d vec3_arg(nb::handle h, const char* fn, const char* name);
/// The same for a 3 × 3 matrix.
Eigen::Matrix3d mat3_arg(nb::handle h, const char* fn, const char* name);

/// A settings argument: a T, or a scenario's read-only view of one (uvms/__init__.py's _ReadOnly,
/// which holds it as `_obj`); None gives `fallback`.
template <class T>
T settings_arg(nb::handle h, const T& fallback = T{}) {
  if (h.is_none()) return fallback;
  if (!nb::isinstance<T>(h) && nb::hasattr(h, "_obj")) return nb::cast<T>(h.attr("_obj"));
  return nb::cast<T>(h);
}

void bind_model(nb::module_& m);
void bind_state(nb::module_& m);
void bind_algorithms(nb::module_& m);
void bind_simulation(nb::module_& m);
void bind_control(nb::module_& m);
/// The exception Python has pending (as PyErr_CheckSignals leaves KeyboardInterrupt), normalized,
/// with its traceback, taken off the error indicator. Call with the GIL held.
nb::object take_raised_exception();

void bind_scenario(nb::module_& m);
void bind_campaign(nb::module_& m);

}  // namespace uvms::python
