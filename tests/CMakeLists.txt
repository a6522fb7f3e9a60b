# One GoogleTest binary per library, linking that library (and what it builds on) only, so a
# dependency pointing the wrong way (core -> sim) fails to build; CTest runs each test case
# separately (gtest discovery).
find_package(GTest REQUIRED)
include(GoogleTest)

set(COGDDN_TEST_DEFINES
  COGDDN_SHARED_DATA_DIR="${COGDDN_SHARED_DATA_DIR}"
  COGDDN_ASSETS_DIR="${COGDDN_ASSETS_DIR}")

function(cogddn_test_binary name)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${ARGN})
  add_executable(${name} ${srcs})
  target_link_libraries(${name} PRIVATE cogddn_warnings GTest::gtest_main GTest::gmock)
    target_compile_definitions(${name} PRIVATE ${COGDDN_TEST_DEFINES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  # GCC 12 misreports -Wmaybe-uninitialized inside std::regex's std::function members when
  # built with -fsanitize=address (scripts/sanitize.sh); plain builds keep the warning.
  if(CMAKE_CXX_FLAGS MATCHES "fsanitize=")
    target_compile_options(${name} PRIVATE -Wno-maybe-uninitialized)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

cogddn_test_binary(core_tests ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
# The fake model servers (httplib) and the crash test's raw SQLite reads are the tests' own.
target_link_libraries(core_tests PRIVATE cogddn_core PkgConfig::HTTPLIB SQLite::SQLite3)
cogddn_test_binary(sim_tests ${CMAKE_CURRENT_SOURCE_DIR}/sim/*.cpp)
target_link_libraries(sim_tests PRIVATE cogddn_sim)
target_compile_definitions(sim_tests PRIVATE COGDDN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The renderer test also draws through a GLFW window (under Xvfb) to compare with OSMesa.
if(TARGET cogddn_sim_glfw)
  target_link_libraries(sim_tests PRIVATE cogddn_sim_glfw)
  target_compile_definitions(sim_tests PRIVATE COGDDN_HAVE_GLFW=1)
endif()

# The studio: its view model without a window, and under Xvfb (xvfb-run, a bigger screen
# than its 640x480 default) the real executable.
if(TARGET cogddn_studio_lib)
  cogddn_test_binary(studio_tests ${CMAKE_CURRENT_SOURCE_DIR}/studio/*_test.cpp)
  target_link_libraries(studio_tests PRIVATE cogddn_studio_lib)
  # The real window: its headless screenshot, and a person's mouse and keys through xdotool.
  add_executable(studio_window_checks ${CMAKE_CURRENT_SOURCE_DIR}/studio/screenshot_check.cpp
                                      ${CMAKE_CURRENT_SOURCE_DIR}/studio/mouse_check.cpp)
  target_link_libraries(studio_window_checks PRIVATE cogddn_studio_lib cogddn_warnings GTest::gtest_main)
  target_include_directories(studio_window_checks PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(studio_window_checks PRIVATE ${COGDDN_TEST_DEFINES}
                             COGDDN_STUDIO_EXE="$<TARGET_FILE:cogddn-studio>")
  add_dependencies(studio_window_checks cogddn-studio)
  find_program(XVFB_RUN xvfb-run)
  set(window_test_display ${XVFB_RUN} -a -s "-screen 0 1600x1000x24")
  add_test(NAME studio.headless_screenshot
           COMMAND ${window_test_display} $<TARGET_FILE:studio_window_checks> --gtest_filter=StudioScreenshot.*)
  add_test(NAME studio.mouse
           COMMAND ${window_test_display} $<TARGET_FILE:studio_window_checks> --gtest_filter=StudioMouse.*)
  set_tests_properties(studio.headless_screenshot studio.mouse PROPERTIES TIMEOUT 900)
endif()

# The Python client (clients/python) against a real server, with Debian's python3 (the one
# that sees python3-wheel for the README's offline install).
find_program(DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(DEBIAN_PYTHON3)
  add_test(NAME python.client
           COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_client.py -v)
  set_tests_properties(python.client PROPERTIES TIMEOUT 600 ENVIRONMENT
    "PYTHONPATH=${PROJECT_SOURCE_DIR}/clients/python;COGDDN_EXE=$<TARGET_FILE:cogddn>")
  add_test(NAME python.install COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/python/install_check.sh)
  set_tests_properties(python.install PROPERTIES TIMEOUT 300 ENVIRONMENT "PYTHON=${DEBIAN_PYTHON3}")
  # assets/demands.json is what scripts/compose_demands.py makes of assets/demand_sources/
  add_test(NAME demand_set.composed
           COMMAND ${DEBIAN_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/compose_demands.py --check)
endif()

# A sharded evaluation on a real single-node Slurm started by the test (tests/slurm).
add_test(NAME slurm.eval COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_eval_test.sh)
set_tests_properties(slurm.eval PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77
                     ENVIRONMENT "COGDDN_EXE=$<TARGET_FILE:cogddn>")

# The HTTP API through a real client against a server started in the test, and the browser
# studio through Debian's chromium driven by playwright-core (tests/web/package.json, which
# scripts/setup.sh installs).
cogddn_test_binary(web_tests ${CMAKE_CURRENT_SOURCE_DIR}/web/*_test.cpp)
target_link_libraries(web_tests PRIVATE cogddn_web)
find_program(NODE_EXECUTABLE node)
if(NODE_EXECUTABLE)
  add_test(NAME web.browser_studio
           COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/web/browser_studio.mjs
                   --cogddn $<TARGET_FILE:cogddn> --artifacts ${CMAKE_BINARY_DIR}/test-artifacts/browser)
  set_tests_properties(web.browser_studio PROPERTIES TIMEOUT 600)
  # The API description is a valid OpenAPI 3.1 document (swagger-parser, tests/web/package.json).
  add_test(NAME web.openapi_valid
           COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/web/openapi_check.mjs
                   ${PROJECT_SOURCE_DIR}/web/api/openapi.json)
endif()

# Crash safety, load and security (tests/reliability): the real cogddn killed mid-work, many
# runs over HTTP against a flaky model server (docs/reliability.md).
cogddn_test_binary(reliability_tests ${CMAKE_CURRENT_SOURCE_DIR}/reliability/*_test.cpp)
target_link_libraries(reliability_tests PRIVATE cogddn_web)
target_compile_definitions(reliability_tests PRIVATE COGDDN_EXE="$<TARGET_FILE:cogddn>")
add_dependencies(reliability_tests cogddn)

# Behaviour pinned by golden files (tests/golden/README.md): the real cogddn and a Session.
cogddn_test_binary(golden_tests ${CMAKE_CURRENT_SOURCE_DIR}/golden/*_test.cpp)
target_link_libraries(golden_tests PRIVATE cogddn_sim)
target_compile_definitions(golden_tests PRIVATE COGDDN_EXE="$<TARGET_FILE:cogddn>"
                           COGDDN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(golden_tests cogddn)

# The command line as a new user meets it (tests/cli).
cogddn_test_binary(cli_tests ${CMAKE_CURRENT_SOURCE_DIR}/cli/*_test.cpp)
target_compile_definitions(cli_tests PRIVATE COGDDN_EXE="$<TARGET_FILE:cogddn>"
                           COGDDN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(cli_tests cogddn)
target_link_libraries(cli_tests PRIVATE cogddn_core)

# The learned detector's training tool, where libtorch is present (train/CMakeLists.txt).
if(TARGET cogddn_train)
  cogddn_test_binary(train_tests ${CMAKE_CURRENT_SOURCE_DIR}/train/*_test.cpp)
  target_link_libraries(train_tests PRIVATE cogddn_train cogddn_sim)
endif()
