# PythonFunc run in the embedded interpreter (runtime/python/pythonfunc.h): GoogleTest.
somod_test(python_tests unit
  pythonfunc_test.cpp
  LIBS somod_aglib pybind11::embed)

# aglib from Python (issue 16, docs/aglib.md): Debian's pytest on the build tree's module and on
# sotool script, one CTest test a file.
execute_process(COMMAND ${SOMOD_PYTHON_EXECUTABLE} -c "import pytest" RESULT_VARIABLE no_pytest
                OUTPUT_QUIET ERROR_QUIET)
if(no_pytest)
  message(WARNING "python3-pytest is not installed: the aglib tests are left out (scripts/install-deps.sh test)")
  return()
endif()
foreach(concern aglib actors smartobjects appendix sotool_script)
  add_test(NAME Aglib.${concern}
           COMMAND ${SOMOD_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_${concern}.py
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(Aglib.${concern} PROPERTIES LABELS unit ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/${SOMOD_PYTHON_DIR};SOTOOL=$<TARGET_FILE:sotool>;PYTHONDONTWRITEBYTECODE=1")
endforeach()
