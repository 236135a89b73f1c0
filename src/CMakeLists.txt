add_executable(quad_domains quad_domains.cpp)
target_link_libraries(quad_domains PRIVATE Quad_domains::Quad_domains)

# The report (`simplify --report`) inlines three.js, fetched from the npm registry at build time.
option(QUAD_DOMAINS_REPORT "Build the tool's HTML report (fetches three.js with npm)" ON)
set(QUAD_DOMAINS_THREE_VERSION 0.160.0 CACHE STRING "The three.js version the report inlines")
if(QUAD_DOMAINS_REPORT)
  find_program(NPM_EXECUTABLE npm)
  if(NOT NPM_EXECUTABLE)
    message(FATAL_ERROR "The report needs npm to fetch three.js (Debian: apt-get install npm), "
                        "or configure with -DQUAD_DOMAINS_REPORT=OFF")
  endif()
  set(three_cpp "${CMAKE_CURRENT_BINARY_DIR}/three_js.cpp")
  add_custom_command(OUTPUT "${three_cpp}"
                     COMMAND "${CMAKE_COMMAND}" "-DNPM=${NPM_EXECUTABLE}" "-DVERSION=${QUAD_DOMAINS_THREE_VERSION}"
                             "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/three" "-DOUTPUT=${three_cpp}"
                             -P "${PROJECT_SOURCE_DIR}/cmake/embed_three_js.cmake"
                     DEPENDS "${PROJECT_SOURCE_DIR}/cmake/embed_three_js.cmake"
                     COMMENT "Fetching three.js ${QUAD_DOMAINS_THREE_VERSION} with npm for the report")
  target_sources(quad_domains PRIVATE report_html.cpp "${three_cpp}")
  target_compile_definitions(quad_domains PRIVATE QUAD_DOMAINS_WITH_REPORT)
endif()
install(TARGETS quad_domains RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
