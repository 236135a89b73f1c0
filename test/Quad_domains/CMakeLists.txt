find_package(GTest REQUIRED)
include(GoogleTest)

# Few executables: each translation unit with Surface_mesh and gtest is slow to compile.
function(quad_domains_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE Quad_domains::Quad_domains GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    QUAD_DOMAINS_DATA_DIR="${QUAD_DOMAINS_DATA_DIR}"
    QUAD_DOMAINS_TOOL="$<TARGET_FILE:quad_domains>")
  add_dependencies(${name} quad_domains)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

quad_domains_test(test_input test_input.cpp)
quad_domains_test(test_separatrix_graph test_separatrix_graph.cpp)
quad_domains_test(test_simplify test_simplify.cpp)
# The simplification runs on every shared mesh: keep CGAL's assertions (no NDEBUG) but optimise,
# or the Debug run takes many minutes.
target_compile_options(test_simplify PRIVATE $<$<CONFIG:Debug>:-O2>)
quad_domains_test(test_corridors test_corridors.cpp)
target_compile_options(test_corridors PRIVATE $<$<CONFIG:Debug>:-O2>)
quad_domains_test(test_domain test_domain.cpp)
target_compile_options(test_domain PRIVATE $<$<CONFIG:Debug>:-O2>)
# The shared corpus below 10,000 faces, through Sec. 4 on its own layouts: Release only (the same
# code runs in Debug on the shared meshes of test_domain).
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  quad_domains_test(test_corpus test_corpus.cpp)
endif()
quad_domains_test(test_smoothing test_smoothing.cpp)
target_compile_options(test_smoothing PRIVATE $<$<CONFIG:Debug>:-O2>)

# Install into a fresh prefix and build a user's project against it alone.
add_test(NAME install_and_consume
         COMMAND "${CMAKE_COMMAND}" "-DBUILD_DIR=${PROJECT_BINARY_DIR}" "-DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer"
                 "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_test" "-DCONFIG=$<CONFIG>"
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.cmake")
set_tests_properties(install_and_consume PROPERTIES TIMEOUT 900)

# The reference manual builds without a doxygen warning (`make doc` builds the same).
find_program(DOXYGEN_EXECUTABLE doxygen)
if(DOXYGEN_EXECUTABLE)
  add_test(NAME documentation
           COMMAND "${CMAKE_COMMAND}" "-DDOXYGEN=${DOXYGEN_EXECUTABLE}" "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}"
                   "-DOUTPUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/documentation" -P "${CMAKE_CURRENT_SOURCE_DIR}/documentation_test.cmake")
endif()

# The report in headless Chromium (Debian's chromium), when the report is built and Chromium
# is there; .ci/run installs it so that CI always runs this.
find_program(CHROMIUM_EXECUTABLE NAMES chromium chromium-browser)
if(QUAD_DOMAINS_REPORT AND QUAD_DOMAINS_BUILD_TOOL AND CHROMIUM_EXECUTABLE)
  add_test(NAME report_in_browser
           COMMAND "${CMAKE_COMMAND}" "-DTOOL=$<TARGET_FILE:quad_domains>" "-DCHROMIUM=${CHROMIUM_EXECUTABLE}"
                   "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/report_test" -P "${CMAKE_CURRENT_SOURCE_DIR}/report_test.cmake")
  set_tests_properties(report_in_browser PROPERTIES TIMEOUT 300)
elseif(DEFINED ENV{CI})
  message(FATAL_ERROR "CI: Chromium not found, so the report's browser test cannot run (.ci/run installs it)")
endif()
