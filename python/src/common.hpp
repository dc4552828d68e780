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
  PyModel() = default;
  explicit PyModel(Model m) : Model(std::move(m)) {}
  std::uint64_t edits = 0;
  /// Runs validate() (throws InputError naming the key) and counts an edit.
  void validated_edit();
};

/// uvms.Data: the C++ Data, built for a model at its edit count.
struct PyData : Data {
  explicit PyData(const PyModel& model) : Data(model), edits(model.edits) {}
  std::uint64_t edits;
};

/// Throws ValueError unless `data` was built for `model` as it is now (the tree and the
/// parameters). `fn` names the function in the message.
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

/// A float64 vector argument of `n` entries: a NumPy array of float64 without a copy, or any
/// array-like of real numbers (integers, floats, a list) converted once. Anything else, or the
/// wrong shape, raises ValueError: "FN: NAME must be a vector of SIZE_NAME = n numbers, got …".
/// The map is valid while `keep` (which holds a converted copy when one was needed) lives.
Eigen::Map<const Eigen::VectorXd> vector_arg(nb::handle h, const char* fn, const char* name,
                                             Eigen::Index n, const char* size_name,
                                             nb::object& keep);
/// The same for a fixed 3-vector.
Eigen::Vector3d vec3_arg(nb::handle h, const char* fn, const char* name);
/// The same for a 3 × 3 matrix.
Eigen::Matrix3d mat3_arg(nb::handle h, const char* fn, const char* name);

void bind_model(nb::module_& m);
void bind_state(nb::module_& m);
void bind_algorithms(nb::module_& m);
void bind_simulation(nb::module_& m);
void bind_control(nb::module_& m);
void bind_scenario(nb::module_& m);

}  // namespace uvms::python
