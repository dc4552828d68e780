#pragma once
// NumPy's C API for the two places where nanobind's generic ndarray path costs most of a fast
// call: handing out a view of C++ memory (PyArray_New with the owner as base: ~0.1 µs against
// ~0.75 µs) and reading a float64 array argument. The API table is imported once, in module.cpp
// (UVMS_NUMPY_IMPORT); built against NumPy 2 headers, the module runs on NumPy ≥ 1.23.

#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
#define PY_ARRAY_UNIQUE_SYMBOL uvms_python_ARRAY_API
#ifndef UVMS_NUMPY_IMPORT
#define NO_IMPORT_ARRAY
#endif
#include <numpy/arrayobject.h>
