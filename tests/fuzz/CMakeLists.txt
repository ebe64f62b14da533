# Small valid tables from closed-form signals: the fuzzer's seeds and the firmware vectors' table.
add_executable(table_seeds table_seeds.cpp)
target_link_libraries(table_seeds PRIVATE cograsp_table_compiler cograsp_test_support cograsp_warnings)

# The table reader under libFuzzer. The fuzzer needs clang (-fsanitize=fuzzer); the project builds
# with GCC, so the target is compiled here by a direct clang++ command from the reader's sources.
find_program(COGRASP_CLANGXX NAMES clang++-14 clang++)
if(NOT COGRASP_CLANGXX)
  message(WARNING "clang++ not found: the table reader fuzz test is skipped (./scripts/setup.sh installs clang)")
  return()
endif()

set(reader_sources ${PROJECT_SOURCE_DIR}/tables/reader/table_view.cpp ${PROJECT_SOURCE_DIR}/tables/reader/hermite_weights.cpp
                   ${PROJECT_SOURCE_DIR}/tables/reader/table_interpolator.cpp)
set(fuzzer ${CMAKE_CURRENT_BINARY_DIR}/table_reader_fuzzer)
file(GLOB reader_headers ${PROJECT_SOURCE_DIR}/tables/format/*.hpp ${PROJECT_SOURCE_DIR}/tables/reader/*.hpp
     ${PROJECT_SOURCE_DIR}/firmware/num/*.hpp ${PROJECT_SOURCE_DIR}/firmware/model/*.hpp)
add_custom_command(
  OUTPUT ${fuzzer}
  COMMAND ${COGRASP_CLANGXX} -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
          -Wall -Wextra -Werror -I${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/table_reader_fuzz.cpp
          ${reader_sources} -o ${fuzzer}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/table_reader_fuzz.cpp ${reader_sources} ${reader_headers}
  COMMENT "Building the table reader fuzzer with clang")
add_custom_target(table_reader_fuzz ALL DEPENDS ${fuzzer})


set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus)
add_test(NAME fuzz.table_seeds COMMAND ${CMAKE_COMMAND} -E make_directory ${corpus})
add_test(NAME fuzz.table_seeds_write COMMAND table_seeds ${corpus})
set_tests_properties(fuzz.table_seeds_write PROPERTIES DEPENDS fuzz.table_seeds FIXTURES_SETUP table_corpus)
set_tests_properties(fuzz.table_seeds PROPERTIES FIXTURES_SETUP table_corpus)
# Bounded: 45 s of fuzzing; the corpus grows in the build tree between runs.
add_test(NAME fuzz.table_reader COMMAND ${fuzzer} -max_total_time=45 -rss_limit_mb=2048 -print_final_stats=1 ${corpus})
set_tests_properties(fuzz.table_reader PROPERTIES FIXTURES_REQUIRED table_corpus LABELS fuzz TIMEOUT 120)
set_tests_properties(fuzz.table_seeds fuzz.table_seeds_write PROPERTIES LABELS fuzz)
