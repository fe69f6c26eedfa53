# The `trackgym` Python package: python/trackgym/*.py around the C++ module
# _trackgym (pybind11), assembled in build/python/trackgym so that
#   PYTHONPATH=build/python python3 -c "import trackgym"
# works from the build tree. Debian's python3 is the default interpreter: its
# numpy and pytest are the Debian packages deploy/install-deps.sh installs.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "the Python the trackgym module is built for")
endif()
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)

set(TRACKGYM_PYTHON_DIR ${CMAKE_CURRENT_BINARY_DIR} CACHE INTERNAL "where the trackgym package is assembled")
pybind11_add_module(_trackgym src/trackgym_module.cc)
target_link_libraries(_trackgym PRIVATE trackgym_run trackgym_sim_video trackgym_actor trackgym_learning trackgym_launcher)
trackgym_strict_warnings(_trackgym)
set_target_properties(_trackgym PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${TRACKGYM_PYTHON_DIR}/trackgym)
file(GLOB TRACKGYM_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/trackgym/*.py)
# Runs at every build (a copy of what changed), so an edited .py is picked up.
add_custom_target(trackgym_python ALL
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${TRACKGYM_PY_SOURCES} ${TRACKGYM_PYTHON_DIR}/trackgym/
  DEPENDS _trackgym
  COMMENT "assembling the trackgym Python package in ${TRACKGYM_PYTHON_DIR}")

# Installed where Debian's python3 looks (PYTHONPATH=<prefix>/lib/python3/dist-packages elsewhere).
install(TARGETS _trackgym LIBRARY DESTINATION lib/python3/dist-packages/trackgym)
install(FILES ${TRACKGYM_PY_SOURCES} DESTINATION lib/python3/dist-packages/trackgym)
