# The Python module `cograsp`: a package in <build>/python/cograsp (PYTHONPATH=<build>/python), the
# compiled part `_cograsp` beside its pure-Python front, the type stub and the plot scripts.
set(PYBIND11_FINDPYTHON ON)
# Debian's interpreter (with python3-numpy, -pytest, -matplotlib), not one found first on PATH.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)
set(COGRASP_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} CACHE INTERNAL "The interpreter the module is built for")

set(COGRASP_PYTHON_PACKAGE ${PROJECT_BINARY_DIR}/python/cograsp)
pybind11_add_module(_cograsp NO_EXTRAS module.cpp errors.cpp conversions.cpp robot_binding.cpp scenario_binding.cpp
                    plan_binding.cpp joint_path_document.cpp tools_binding.cpp)
target_compile_definitions(_cograsp PRIVATE COGRASP_VERSION="${PROJECT_VERSION}")
target_link_libraries(_cograsp PRIVATE cograsp_planner cograsp_table_compiler cograsp_sil cograsp_campaign cograsp_warnings)
set_target_properties(_cograsp PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${COGRASP_PYTHON_PACKAGE})

set(COGRASP_PYTHON_FILES cograsp/__init__.py cograsp/__init__.pyi cograsp/py.typed)
set(COGRASP_PLOT_SCRIPTS ${PROJECT_SOURCE_DIR}/scripts/plot_plan.py ${PROJECT_SOURCE_DIR}/scripts/plot_sil.py
                         ${PROJECT_SOURCE_DIR}/scripts/plot_sweep.py)
set(staged)
foreach(f ${COGRASP_PYTHON_FILES})
  add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/python/${f}
                     COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/${f} ${PROJECT_BINARY_DIR}/python/${f}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${f})
  list(APPEND staged ${PROJECT_BINARY_DIR}/python/${f})
endforeach()
foreach(f ${COGRASP_PLOT_SCRIPTS})
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${COGRASP_PYTHON_PACKAGE}/plots/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy ${f} ${COGRASP_PYTHON_PACKAGE}/plots/${name} DEPENDS ${f})
  list(APPEND staged ${COGRASP_PYTHON_PACKAGE}/plots/${name})
endforeach()
add_custom_target(cograsp_python_files ALL DEPENDS ${staged})
add_dependencies(_cograsp cograsp_python_files)

# `cmake --install`: into Debian's site directory for the prefix (/usr/local/lib/python3/dist-packages).
set(COGRASP_PYTHON_INSTALL_DIR "lib/python3/dist-packages" CACHE STRING "Where cmake --install puts the package")
install(TARGETS _cograsp LIBRARY DESTINATION ${COGRASP_PYTHON_INSTALL_DIR}/cograsp)
install(FILES ${COGRASP_PYTHON_FILES} DESTINATION ${COGRASP_PYTHON_INSTALL_DIR}/cograsp)
install(FILES ${COGRASP_PLOT_SCRIPTS} DESTINATION ${COGRASP_PYTHON_INSTALL_DIR}/cograsp/plots)
