# The afmpc Python package (docs/python.md): the pybind11 module _afmpc and the package's Python
# files, laid out as <build>/python/afmpc so that PYTHONPATH=<build>/python imports it.
# Debian's interpreter, whose packages (python3-numpy, python3-pytest) the tests use, unless the
# user chooses one with -DPython_EXECUTABLE=...
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 REQUIRED CONFIG)

set(AFMPC_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "The interpreter the module is built for")
set(AFMPC_PYTHON_DIR ${PROJECT_BINARY_DIR}/python CACHE INTERNAL "The build's import folder of the afmpc package")
file(GLOB AFMPC_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(afmpc_python MODULE NO_EXTRAS ${AFMPC_PYTHON_SOURCES})
set_target_properties(afmpc_python PROPERTIES OUTPUT_NAME _afmpc LIBRARY_OUTPUT_DIRECTORY ${AFMPC_PYTHON_DIR}/afmpc)
target_link_libraries(afmpc_python PRIVATE afmpc afmpc_warnings)
afmpc_precompile_headers(afmpc_python EXTRA <pybind11/pybind11.h> <pybind11/stl.h>)

# The pure-Python part and the type stubs, copied beside the module (again whenever they change).
file(GLOB AFMPC_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/afmpc/*)
foreach(file ${AFMPC_PYTHON_FILES})
  get_filename_component(name ${file} NAME)
  configure_file(${file} ${AFMPC_PYTHON_DIR}/afmpc/${name} COPYONLY)
endforeach()

# `cmake --install` puts the package where the interpreter looks under the prefix (Debian:
# <prefix>/lib/python3.X/dist-packages, on sys.path for the default prefix /usr/local).
set(AFMPC_PYTHON_INSTALL_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "Folder (relative to the prefix, or absolute) the afmpc Python package is installed into")
install(TARGETS afmpc_python LIBRARY DESTINATION ${AFMPC_PYTHON_INSTALL_DIR}/afmpc)
install(FILES ${AFMPC_PYTHON_FILES} DESTINATION ${AFMPC_PYTHON_INSTALL_DIR}/afmpc)
