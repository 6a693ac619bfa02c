# python/: the `campelo` Python module (pybind11), a thin layer over include/campelo/campelo.h:
# the compiled `campelo._campelo` and the pure-Python package around it (python/campelo/).
# In the build tree the package is assembled under ${PROJECT_BINARY_DIR}/python, so
# PYTHONPATH=build/python imports it; `cmake --install` puts it in the prefix's dist-packages.
# Debian's interpreter, for which setup.sh installs NumPy and pytest (-DPython3_EXECUTABLE=…
# picks another, which then needs NumPy of its own).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
# The interpreter the module is built for, which its tests must run under.
set(CAMPELO_PYTHON_INTERPRETER ${Python3_EXECUTABLE} CACHE INTERNAL "")
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG REQUIRED)
# NO_EXTRAS: no link-time optimisation over the whole static library set (minutes, for nothing
# the renderer needs), and no stripping.
pybind11_add_module(_campelo NO_EXTRAS campelo_module.cpp)
target_link_libraries(_campelo PRIVATE campelo_api campelo_warnings)
set(CAMPELO_PYTHON_DIR ${PROJECT_BINARY_DIR}/python/campelo)
set_target_properties(_campelo PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CAMPELO_PYTHON_DIR})
file(GLOB CAMPELO_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/campelo/*.py)
foreach(source ${CAMPELO_PYTHON_SOURCES})
  get_filename_component(name ${source} NAME)
  configure_file(${source} ${CAMPELO_PYTHON_DIR}/${name} COPYONLY)
endforeach()
set(CAMPELO_PYTHON_INSTALL_DIR lib/python3/dist-packages/campelo CACHE STRING
  "where `cmake --install` puts the Python package, under the prefix")
install(TARGETS _campelo LIBRARY DESTINATION ${CAMPELO_PYTHON_INSTALL_DIR})
# The image codec module beside _campelo, where the package finds it (core/image_codec.h).
install(TARGETS campelo_image_io LIBRARY DESTINATION ${CAMPELO_PYTHON_INSTALL_DIR})
install(FILES ${CAMPELO_PYTHON_SOURCES} DESTINATION ${CAMPELO_PYTHON_INSTALL_DIR})
