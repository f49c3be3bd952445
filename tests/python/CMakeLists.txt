# PythonFunc run in the embedded interpreter (runtime/python/pythonfunc.h).
somod_test(python_tests unit
  pythonfunc_test.cpp
  LIBS somod_aglib pybind11::embed)
