// NumPy views, checked array arguments and the model-data fit check of the bindings.
#include "common.hpp"

#include <nanobind/stl/string.h>

#include <atomic>
#include <cstring>
#include <string>

#include "numpy_api.hpp"
#include "uvms/model/model.hpp"

namespace uvms::python {

using namespace nb::literals;

namespace {

using F64Vector = nb::ndarray<const double, nb::ndim<1>, nb::c_contig, nb::device::cpu>;
using F64Matrix = nb::ndarray<const double, nb::ndim<2>, nb::device::cpu>;

// "an array of shape (3, 4) and dtype int64", "a list", "a str" — what an argument was
std::string describe(nb::handle h) {
  if (nb::hasattr(h, "shape") && nb::hasattr(h, "dtype")) {
    const nb::object shape = h.attr("shape"), dtype = h.attr("dtype");
    return "an array of shape " + nb::cast<std::string>(nb::str(nb::handle(shape))) +
           " and dtype " + nb::cast<std::string>(nb::str(nb::handle(dtype)));
  }
  return std::string("a ") + nb::cast<std::string>(nb::type_name(h.type()));
}

[[noreturn]] void bad_argument(const char* fn, const char* name, const std::string& wanted,
                               nb::handle got) {
  throw nb::value_error(
      (std::string(fn) + ": " + name + " must be " + wanted + ", got " + describe(got)).c_str());
}

// h as a float64 NumPy array, converted from any array-like of real numbers (integers, floats),
// or nullptr-object for anything else (booleans, complex numbers, strings, objects)
nb::object as_float64(nb::handle h) {
  nb::module_ numpy = nb::module_::import_("numpy");
  nb::object a;
  try {
    a = numpy.attr("asarray")(h);
  } catch (const nb::python_error&) {
    return nb::object();
  }
  const std::string kind = nb::cast<std::string>(a.attr("dtype").attr("kind"));
  if (kind != "i" && kind != "u" && kind != "f") return nb::object();
  return numpy.attr("ascontiguousarray")(a, "dtype"_a = numpy.attr("float64"));
}

}  // namespace

void PyModel::validated_edit() {
  validate(*this);
  ++edits;
}

std::uint64_t PyModel::next_id() {
  static std::atomic<std::uint64_t> next{1};
  return next++;
}

void check_fit(const char* fn, const PyModel& model, const PyData& data) {
  if (!model.check(data) || data.model_id != model.id) {
    throw nb::value_error((std::string(fn) +
                           ": data was built for another model object (its constants may be of "
                           "other parameters); build uvms.Data(model) for this one")
                              .c_str());
  }
  if (data.edits != model.edits) {
    throw nb::value_error((std::string(fn) +
                           ": data was built before the model's parameters were last edited "
                           "(it caches constants of them); build a new uvms.Data(model)")
                              .c_str());
  }
}

nb::object view(double* data, Eigen::Index rows, Eigen::Index cols, nb::handle owner, bool writable,
                bool vector) {
  npy_intp dims[2] = {static_cast<npy_intp>(rows), static_cast<npy_intp>(cols)};
  npy_intp strides[2] = {static_cast<npy_intp>(sizeof(double)),
                         static_cast<npy_intp>(sizeof(double) * rows)};  // column-major
  const int flags = NPY_ARRAY_ALIGNED | (writable ? NPY_ARRAY_WRITEABLE : 0);
  PyObject* a = PyArray_New(&PyArray_Type, vector ? 1 : 2, dims, NPY_DOUBLE, strides, data, 0,
                            flags, nullptr);
  if (a == nullptr) throw nb::python_error();
  Py_INCREF(owner.ptr());
  if (PyArray_SetBaseObject(reinterpret_cast<PyArrayObject*>(a), owner.ptr()) != 0) {
    Py_DECREF(a);
    throw nb::python_error();
  }
  return nb::steal(a);
}

Eigen::Map<const Eigen::VectorXd> vector_arg(nb::handle h, const char* fn, const char* name,
                                             Eigen::Index n, const char* size_name, ArgHold& hold) {
  // what was wanted, for a message only (not built on the fast paths)
  const auto wanted = [&] {
    return "a vector of " + std::string(size_name) + " = " + std::to_string(n) + " numbers";
  };
  // the fast path: a NumPy float64 vector, contiguous and aligned, read in place (the caller's
  // argument keeps it alive through the call)
  if (PyArray_Check(h.ptr())) {
    PyArrayObject* a = reinterpret_cast<PyArrayObject*>(h.ptr());
    if (PyArray_TYPE(a) == NPY_DOUBLE && PyArray_NDIM(a) == 1 && PyArray_ISCARRAY_RO(a) &&
        PyArray_ISNOTSWAPPED(a)) {
      if (PyArray_DIM(a, 0) != n) bad_argument(fn, name, wanted(), h);
      return Eigen::Map<const Eigen::VectorXd>(static_cast<const double*>(PyArray_DATA(a)), n);
    }
  }
  // any other contiguous float64 buffer of the right size, read in place
  if (PyObject_CheckBuffer(h.ptr())) {
    if (PyObject_GetBuffer(h.ptr(), &hold.buffer, PyBUF_ND | PyBUF_FORMAT | PyBUF_C_CONTIGUOUS) ==
        0) {
      hold.has_buffer = true;
      const Py_buffer& b = hold.buffer;
      if (b.ndim == 1 && b.itemsize == 8 && b.format != nullptr &&
          (std::strcmp(b.format, "d") == 0 || std::strcmp(b.format, "<d") == 0 ||
           std::strcmp(b.format, "=d") == 0)) {
        if (b.shape[0] != n) bad_argument(fn, name, wanted(), h);
        return Eigen::Map<const Eigen::VectorXd>(static_cast<const double*>(b.buf), n);
      }
    } else {
      PyErr_Clear();  // not contiguous, or no such buffer: the general path below
    }
  }
  // a list or tuple of numbers (not booleans): read one by one
  if (PyList_CheckExact(h.ptr()) || PyTuple_CheckExact(h.ptr())) {
    nb::sequence seq = nb::borrow<nb::sequence>(h);
    if (static_cast<Eigen::Index>(nb::len(seq)) != n) bad_argument(fn, name, wanted(), h);
    hold.values.resize(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      nb::handle x = seq[static_cast<std::size_t>(i)];
      const double v = PyBool_Check(x.ptr()) ? -1.0 : PyFloat_AsDouble(x.ptr());
      if (PyBool_Check(x.ptr()) || (v == -1.0 && PyErr_Occurred())) {
        PyErr_Clear();
        bad_argument(fn, name,
                     wanted() + " (element " + std::to_string(i) + " is a " +
                         nb::cast<std::string>(nb::type_name(x.type())) + ")",
                     h);
      }
      hold.values[i] = v;
    }
    return Eigen::Map<const Eigen::VectorXd>(hold.values.data(), n);
  }
  // another array-like of real numbers: converted once
  F64Vector a;
  hold.converted = as_float64(h);
  if (!hold.converted.is_valid() || !nb::try_cast(hold.converted, a, false) ||
      static_cast<Eigen::Index>(a.shape(0)) != n) {
    bad_argument(fn, name, wanted(), h);
  }
  return Eigen::Map<const Eigen::VectorXd>(a.data(), n);
}

Eigen::Vector3d vec3_arg(nb::handle h, const char* fn, const char* name) {
  ArgHold keep;
  return vector_arg(h, fn, name, 3, "3", keep);
}

Eigen::Matrix3d mat3_arg(nb::handle h, const char* fn, const char* name) {
  F64Matrix a;
  nb::object keep = as_float64(h);
  if (!keep.is_valid() || !nb::try_cast(keep, a, false) || a.shape(0) != 3 || a.shape(1) != 3) {
    bad_argument(fn, name, "a 3 x 3 matrix of numbers", h);
  }
  Eigen::Matrix3d M;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) M(r, c) = a(r, c);
  }
  return M;
}

nb::object take_raised_exception() {
  PyObject *type = nullptr, *value = nullptr, *tb = nullptr;
  PyErr_Fetch(&type, &value, &tb);
  PyErr_NormalizeException(&type, &value, &tb);
  if (tb != nullptr) PyException_SetTraceback(value, tb);
  Py_XDECREF(type);
  Py_XDECREF(tb);
  return nb::steal(value);
}

}  // namespace uvms::python
