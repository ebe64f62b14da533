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

set(reader_sources ${PROJECT_SOURCE_DIR}/tables/reader/table_view.cpp ${PROJECT_SOURCE_DIR}/tables/reader/table_envelope.cpp
                   ${PROJECT_SOURCE_DIR}/tables/reader/hermite_weights.cpp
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

# The CANopen frame decoders, SDO client and server under libFuzzer: 15 s from an empty corpus.
set(can_fuzzer ${CMAKE_CURRENT_BINARY_DIR}/can_frames_fuzzer)
add_custom_command(
  OUTPUT ${can_fuzzer}
  COMMAND ${COGRASP_CLANGXX} -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
          -Wall -Wextra -Werror -I${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/can_frames_fuzz.cpp
          ${PROJECT_SOURCE_DIR}/hal/can/sdo.cpp -o ${can_fuzzer}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/can_frames_fuzz.cpp ${PROJECT_SOURCE_DIR}/hal/can/sdo.cpp
          ${PROJECT_SOURCE_DIR}/hal/can/sdo.hpp ${PROJECT_SOURCE_DIR}/hal/can/pdo.hpp ${PROJECT_SOURCE_DIR}/hal/can/cia402.hpp
          ${PROJECT_SOURCE_DIR}/hal/can/frame.hpp
  COMMENT "Building the CAN frames fuzzer with clang")
add_custom_target(can_frames_fuzz ALL DEPENDS ${can_fuzzer})
set(can_corpus ${CMAKE_CURRENT_BINARY_DIR}/can_corpus)
add_test(NAME fuzz.can_corpus COMMAND ${CMAKE_COMMAND} -E make_directory ${can_corpus})
set_tests_properties(fuzz.can_corpus PROPERTIES FIXTURES_SETUP can_corpus LABELS fuzz)
add_test(NAME fuzz.can_frames COMMAND ${can_fuzzer} -max_total_time=15 -max_len=4096 -rss_limit_mb=2048 -print_final_stats=1 ${can_corpus})
set_tests_properties(fuzz.can_frames PROPERTIES FIXTURES_REQUIRED can_corpus LABELS fuzz TIMEOUT 60)
