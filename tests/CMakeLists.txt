include(GoogleTest)

# Per-test time limits [s]. A sanitizer build runs several times slower (ASan + UBSan checks on
# every access), so its limits are scaled: the limits catch hangs, not slowness.
if(FTIRE_SANITIZE)
  set(FTIRE_TEST_TIMEOUT 600)
else()
  set(FTIRE_TEST_TIMEOUT 120)
endif()

# ftire_add_test(NAME SOURCES...): one GoogleTest executable, discovered test by test by CTest.
# Every test links both libraries and knows the source tree (for templates/, designs/, tests/data).
function(ftire_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE fetire::fetire ftire::ftire GTest::gtest GTest::gtest_main
                        ftire_build_flags)
  target_compile_definitions(${name} PRIVATE
    FTIRE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" FTIRE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  # a fit test runs a whole least-squares fit (tens of preprocessings and simulations); the
  # preprocessing tests include a rolling fit (~60 s alone, more beside other tests)
  set(timeout ${FTIRE_TEST_TIMEOUT})
  if(name STREQUAL "test_fit")
    math(EXPR timeout "${FTIRE_TEST_TIMEOUT} * 4")
  elseif(name STREQUAL "test_fit_recovery")
    # the shipped fit itself: 8.5 min alone on two threads, longer beside other tests
    math(EXPR timeout "${FTIRE_TEST_TIMEOUT} * 20")
  elseif(name STREQUAL "test_preprocess")
    math(EXPR timeout "${FTIRE_TEST_TIMEOUT} * 2")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${timeout})
endfunction()

# each tests/test_<area>.cpp is one executable named after its file
file(GLOB FTIRE_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
foreach(src IN LISTS FTIRE_TEST_SOURCES)
  get_filename_component(name "${src}" NAME_WE)
  ftire_add_test(${name} "${src}")
endforeach()

# the command-line tools: golden and exit-code tests driven by a shell script through CTest
file(GLOB FTIRE_CLI_TESTS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh")
foreach(script IN LISTS FTIRE_CLI_TESTS)
  get_filename_component(name "${script}" NAME_WE)
  add_test(NAME cli.${name} COMMAND bash "${script}")
  set_tests_properties(cli.${name} PROPERTIES TIMEOUT ${FTIRE_TEST_TIMEOUT} ENVIRONMENT
    "FTIRE_BIN=${PROJECT_BINARY_DIR}/apps;FTIRE_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endforeach()
