# Compile-time checks: what must compile does, what must not does not.
set(flags -std=c++20 -fsyntax-only -I${PROJECT_SOURCE_DIR})
add_test(NAME compile.fixed_formats_explicit_mixing_compiles
         COMMAND ${CMAKE_CXX_COMPILER} ${flags} -DMIX=0 ${CMAKE_CURRENT_SOURCE_DIR}/format_mixing.cpp)
foreach(variant 1 2 3)
  add_test(NAME compile.fixed_formats_implicit_mixing_rejected_${variant}
           COMMAND ${CMAKE_CXX_COMPILER} ${flags} -DMIX=${variant} ${CMAKE_CURRENT_SOURCE_DIR}/format_mixing.cpp)
  set_tests_properties(compile.fixed_formats_implicit_mixing_rejected_${variant} PROPERTIES WILL_FAIL ON)
endforeach()
set_tests_properties(compile.fixed_formats_explicit_mixing_compiles compile.fixed_formats_implicit_mixing_rejected_1
                     compile.fixed_formats_implicit_mixing_rejected_2 compile.fixed_formats_implicit_mixing_rejected_3
                     PROPERTIES LABELS unit)
