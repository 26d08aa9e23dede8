# The Python tests (pytest, one ctest per file; test_examples.py runs examples/python), run by the
# interpreter the module was built for, with the build's package on PYTHONPATH.
set(AFMPC_PYTHON_TEST_ENV
    PYTHONPATH=${AFMPC_PYTHON_DIR} AFMPC_SOURCE_DIR=${PROJECT_SOURCE_DIR} MPLBACKEND=Agg
    PYTHONDONTWRITEBYTECODE=1 AFMPC_CLI=$<$<TARGET_EXISTS:afmpc_cli>:$<TARGET_FILE:afmpc_cli>>)
file(GLOB AFMPC_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(test ${AFMPC_PYTHON_TESTS})
  get_filename_component(name ${test} NAME_WE)
  add_test(NAME python.${name} COMMAND ${AFMPC_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python.${name} PROPERTIES LABELS python ENVIRONMENT "${AFMPC_PYTHON_TEST_ENV}")
endforeach()

