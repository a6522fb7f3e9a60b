# Fuzz targets for what the outside world sends: house files (house_loader), model replies
# (reply_parser) and HTTP requests (http_handlers). Two programs per target:
#   <target>_replay  any compiler; runs every input of fuzz/corpus/<target>/ once. A test of
#                    the default suite, so inputs the fuzzer found stay regression tests.
#   <target>_fuzz    clang's libFuzzer, only with COGDDN_FUZZ=ON; the test fuzz.<target>
#                    (label `fuzz`, left out of scripts/test.sh) fuzzes for a bounded time.
# scripts/fuzz.sh configures build-fuzz with the instrumentation flags and runs them; see
# docs/reliability.md.
option(COGDDN_FUZZ "Build the libFuzzer programs (clang; configure through scripts/fuzz.sh)" OFF)
set(COGDDN_FUZZ_SECONDS 60 CACHE STRING "Seconds each fuzz-labelled test fuzzes")

if(COGDDN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "COGDDN_FUZZ needs clang (libFuzzer): CXX=clang++ CC=clang, or scripts/fuzz.sh")
  endif()
  # Coverage must reach the libraries, not only the target file, or libFuzzer fuzzes blind.
  if(NOT CMAKE_CXX_FLAGS MATCHES "fuzzer-no-link")
    message(FATAL_ERROR "COGDDN_FUZZ needs -fsanitize=fuzzer-no-link in CMAKE_CXX_FLAGS (scripts/fuzz.sh sets it)")
  endif()
endif()

set(COGDDN_FUZZ_CORPORA ${CMAKE_CURRENT_SOURCE_DIR}/corpus)

# cogddn_fuzz_target(name SOURCES a.cpp... LIBS lib...)
function(cogddn_fuzz_target name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name}_replay ${F_SOURCES} replay_main.cpp)
  target_link_libraries(${name}_replay PRIVATE ${F_LIBS} cogddn_warnings)
  target_include_directories(${name}_replay PRIVATE ${PROJECT_SOURCE_DIR})
  # No label: `ctest -LE fuzz` must keep these (labels are matched as regular expressions).
  add_test(NAME fuzz_corpus.${name} COMMAND ${name}_replay ${COGDDN_FUZZ_CORPORA}/${name})
  set_tests_properties(fuzz_corpus.${name} PROPERTIES TIMEOUT 300 ENVIRONMENT "LP_NUM_THREADS=1")
  if(COGDDN_FUZZ)
    add_executable(${name}_fuzz ${F_SOURCES})
    target_link_libraries(${name}_fuzz PRIVATE ${F_LIBS} cogddn_warnings)
    target_include_directories(${name}_fuzz PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
    # New inputs go to the build tree (scripts/fuzz.sh --merge folds them into the corpus);
    # crashes are written as crash-<sha1> next to it.
    set(work ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name})
    file(MAKE_DIRECTORY ${work} ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
    add_test(NAME fuzz.${name}
             COMMAND ${name}_fuzz -max_total_time=${COGDDN_FUZZ_SECONDS} -timeout=30 -rss_limit_mb=3072
                     -print_final_stats=1 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/artifacts/${name}-
                     ${work} ${COGDDN_FUZZ_CORPORA}/${name})
    math(EXPR limit "${COGDDN_FUZZ_SECONDS} * 2 + 120")
    set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT ${limit} ENVIRONMENT "LP_NUM_THREADS=1")
  endif()
endfunction()

cogddn_fuzz_target(house_loader SOURCES house_loader_fuzz.cpp LIBS cogddn_sim cogddn_core)
cogddn_fuzz_target(reply_parser SOURCES reply_parser_fuzz.cpp LIBS cogddn_core)
cogddn_fuzz_target(http_handlers SOURCES http_handlers_fuzz.cpp LIBS cogddn_web cogddn_sim cogddn_core)
