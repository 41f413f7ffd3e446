cmake_minimum_required(VERSION 3.25)
project(titan_top VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Six-DOF trajectory targeting and optimisation service for launch vehicles")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TITAN_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(TITAN_BUILD_TESTS "Build the unit, validation and integration tests" ON)
option(TITAN_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(TITAN_BUILD_SERVICE "Build the DDS server, client and wire types" ON)
set(TITAN_SANITIZE "" CACHE STRING "Sanitizers: '', 'address;undefined' or 'thread'")
option(TITAN_NATIVE "Optimise for the build machine CPU (-march=native); default: portable" OFF)

# Dependencies: every one is a Debian 12 package (deploy/install-deps.sh).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(NLopt REQUIRED)
find_package(SUNDIALS REQUIRED COMPONENTS cvodes nvecserial)
find_package(Threads REQUIRED)
if(TITAN_BUILD_SERVICE)
  find_package(fastcdr REQUIRED)
  find_package(fastrtps 2.9 REQUIRED)
endif()
if(TITAN_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(TITAN_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

# Warnings for the project's own code only (an interface target every project target links).
add_library(titan_warnings INTERFACE)
target_compile_options(titan_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${TITAN_WERROR}>:-Werror>)
if(TITAN_NATIVE)
  # Opt-in only: binaries then run only on CPUs with the build machine's instruction set. On an
  # AVX-512 machine g++ 12 reports false positives inside its own intrinsics headers as inlined
  # into Eigen (maybe-uninitialized on the `__m256d __Y = __Y;` of avxintrin.h, GCC bug 105593;
  # array-bounds on full-width loads of fixed-size vectors), which -Werror would make errors.
  add_compile_options(-march=native)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    add_compile_options(-Wno-maybe-uninitialized -Wno-array-bounds)
  endif()
endif()
if(TITAN_SANITIZE)
  list(JOIN TITAN_SANITIZE "," _titan_san)
  add_compile_options(-fsanitize=${_titan_san} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${_titan_san})
endif()

# Paths the tools and tests use to find the bundled data without being told.
set(TITAN_DATA_DIR "${PROJECT_SOURCE_DIR}/data")

add_subdirectory(common)
if(TITAN_BUILD_SERVICE)
  add_subdirectory(idl)
  add_subdirectory(service)
  add_subdirectory(server)
endif()
add_subdirectory(client)  # titan-top always; titan-client with the service
if(TITAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TITAN_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# Format and lint targets over the project's own sources.
file(GLOB_RECURSE TITAN_ALL_SOURCES CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/common/*.h ${PROJECT_SOURCE_DIR}/common/*.cc
     ${PROJECT_SOURCE_DIR}/server/*.h ${PROJECT_SOURCE_DIR}/server/*.cc
     ${PROJECT_SOURCE_DIR}/client/*.h ${PROJECT_SOURCE_DIR}/client/*.cc
     ${PROJECT_SOURCE_DIR}/service/*.h ${PROJECT_SOURCE_DIR}/service/*.cc
     ${PROJECT_SOURCE_DIR}/tests/*.h ${PROJECT_SOURCE_DIR}/tests/*.cc
     ${PROJECT_SOURCE_DIR}/bench/*.h ${PROJECT_SOURCE_DIR}/bench/*.cc)
find_program(CLANG_FORMAT NAMES clang-format clang-format-14)
find_program(CLANG_TIDY NAMES clang-tidy clang-tidy-14)
if(CLANG_FORMAT)
  add_custom_target(format COMMAND ${CLANG_FORMAT} -i --style=file ${TITAN_ALL_SOURCES}
                    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} COMMENT "clang-format -i")
  add_custom_target(format-check
                    COMMAND ${CLANG_FORMAT} --dry-run -Werror --style=file ${TITAN_ALL_SOURCES}
                    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} COMMENT "clang-format --dry-run")
  if(TITAN_BUILD_TESTS)
    # Formatting is checked with the tests.
    add_test(NAME format_check
             COMMAND ${CLANG_FORMAT} --dry-run -Werror --style=file ${TITAN_ALL_SOURCES}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(format_check PROPERTIES LABELS style)
  endif()
endif()
if(CLANG_TIDY)
  set(_titan_tidy_sources ${TITAN_ALL_SOURCES})
  list(FILTER _titan_tidy_sources INCLUDE REGEX "\\.cc$")
  add_custom_target(lint COMMAND ${CLANG_TIDY} -p ${PROJECT_BINARY_DIR} --quiet ${_titan_tidy_sources}
                    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} COMMENT "clang-tidy")
endif()
