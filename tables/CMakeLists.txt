# The table's firmware half (format, reader, interpolation): built for the host and for Cortex-M.
add_library(cograsp_tables_reader STATIC reader/table_view.cpp reader/table_envelope.cpp reader/hermite_weights.cpp reader/table_interpolator.cpp)
target_link_libraries(cograsp_tables_reader PUBLIC cograsp_firmware_headers PRIVATE cograsp_warnings)
