# The Python module `mbm` (pybind11-dev), built against Debian's python3 (/usr/bin/python3, with
# numpy) unless Python_EXECUTABLE says otherwise; installed into PREFIX/lib/python3.X/dist-packages
# (on Debian's sys.path for the prefix /usr/local).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 REQUIRED CONFIG)
# NO_EXTRAS: no link-time optimisation (minutes of linking against the static engine) and no strip.
pybind11_add_module(mbm_python NO_EXTRAS mbm_python.cpp)
set_target_properties(mbm_python PROPERTIES OUTPUT_NAME mbm LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(mbm_python PRIVATE mbm_benchmark mbm_generate mbm_export)
mbm_target_options(mbm_python)
install(TARGETS mbm_python LIBRARY DESTINATION lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages)
