# The table's host half: plan signals, the table builder, the choice of knots, the compiler and the
# file checks.
add_library(cograsp_table_compiler STATIC plan_signals.cpp table_builder.cpp knot_choice.cpp table_compiler.cpp)
target_link_libraries(cograsp_table_compiler PUBLIC cograsp_planner cograsp_tables_reader PRIVATE cograsp_warnings)
