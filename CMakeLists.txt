cmake_minimum_required(VERSION 3.16)
project(Quad_domains VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(QUAD_DOMAINS_BUILD_TOOL "Build the quad_domains command-line tool" ON)
option(QUAD_DOMAINS_BUILD_EXAMPLES "Build the examples" ON)
option(QUAD_DOMAINS_BUILD_BENCHMARKS "Build the benchmark executables" ON)

# CTest first: CGAL declares BUILD_TESTING OFF otherwise.
include(CTest)
# The tests run in Debug on purpose (CGAL's checks are off under NDEBUG).
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(CGAL_Eigen3_support)
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED) # the two path searches of a simplification step run side by side

set(QUAD_DOMAINS_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data"
    CACHE PATH "Folder of the shared meshes (quad/, tri/); tests skip when absent, unless CI=true")

if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-Wall -Wextra)
endif()

add_library(Quad_domains INTERFACE)
add_library(Quad_domains::Quad_domains ALIAS Quad_domains)
target_include_directories(Quad_domains INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(Quad_domains INTERFACE CGAL::CGAL CGAL::Eigen3_support Threads::Threads)
target_compile_features(Quad_domains INTERFACE cxx_std_17)

# Install: the headers, the tool and a package config, so that another project's
# find_package(Quad_domains) gives the target Quad_domains::Quad_domains.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(QUAD_DOMAINS_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/Quad_domains")
install(DIRECTORY include/ DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
install(TARGETS Quad_domains EXPORT Quad_domainsTargets)
install(EXPORT Quad_domainsTargets NAMESPACE Quad_domains:: DESTINATION "${QUAD_DOMAINS_CMAKE_DIR}")
configure_package_config_file(cmake/Quad_domainsConfig.cmake.in "${PROJECT_BINARY_DIR}/Quad_domainsConfig.cmake"
                              INSTALL_DESTINATION "${QUAD_DOMAINS_CMAKE_DIR}")
write_basic_package_version_file("${PROJECT_BINARY_DIR}/Quad_domainsConfigVersion.cmake" COMPATIBILITY SameMinorVersion
                                 ARCH_INDEPENDENT)
install(FILES "${PROJECT_BINARY_DIR}/Quad_domainsConfig.cmake" "${PROJECT_BINARY_DIR}/Quad_domainsConfigVersion.cmake"
        DESTINATION "${QUAD_DOMAINS_CMAKE_DIR}")

if(QUAD_DOMAINS_BUILD_TOOL)
  add_subdirectory(src)
endif()
if(QUAD_DOMAINS_BUILD_EXAMPLES)
  add_subdirectory(examples/Quad_domains)
endif()
if(QUAD_DOMAINS_BUILD_BENCHMARKS)
  add_subdirectory(benchmark/Quad_domains)
endif()
if(BUILD_TESTING)
  add_subdirectory(test/Quad_domains)
endif()
