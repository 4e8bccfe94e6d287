cmake_minimum_required(VERSION 3.25)
project(Easel VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(EASEL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(EASEL_TESTS "Build the test suite" ON)
option(EASEL_BENCHMARKS "Build the benchmarks" ON)
# libFuzzer harnesses (tests/fuzz), with clang only: the model is built with
# -fsanitize=fuzzer-no-link,address,undefined and the build holds only the model and the harnesses.
option(EASEL_FUZZ "Build the fuzz harnesses (needs -DCMAKE_CXX_COMPILER=clang++-14)" OFF)
# The Python module `easel` (app/python, pybind11; docs/python.md). Not built under EASEL_SANITIZE: an
# ASan-instrumented extension cannot be loaded into an uninstrumented python3 (the ASan runtime must be the
# first library of the process), so the sanitizer build tests the C++ code only.
option(EASEL_PYTHON "Build the Python module easel (needs pybind11-dev and python3-dev)" ON)

if(EASEL_SANITIZE)
  # -O1 -g1 after the build type's flags: a sanitized build at -O2 -g compiles 2-3x slower (see
  # third_party/bootstrap.sh test-asan), and -O1 keeps ASan's reports exact.
  add_compile_options(-O1 -g1 -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(EASEL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "EASEL_FUZZ needs clang: -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Our own targets get strict warnings; third-party code never does. Warnings are errors only when asked
# (-DEASEL_WERROR=ON, which CI and `bootstrap.sh test` set): a user's build with another compiler or build
# type must not fail on a new false positive (GCC 12's -Wrestrict inside libstdc++ at -O3, for example).
option(EASEL_WERROR "Treat compiler warnings in Easel's own code as errors" OFF)

function(easel_target_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wshadow)
  if(EASEL_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
      # GCC 12 bug 105329: at -O3, libstdc++'s operator+(const char*, std::string&&) inlines into a memcpy
      # that -Wrestrict reports as overlapping (core/style/param_json.cpp, formerly atomic_file.cpp). It stays
      # a warning; every other warning is an error.
      target_compile_options(${target} PRIVATE -Wno-error=restrict)
    endif()
  endif()
  if(EASEL_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12's -Wmaybe-uninitialized reports false positives inside libstdc++ and OpenMesh templates when
    # ASan instruments them; the normal build keeps the warning as an error.
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
  endif()
endfunction()

include(third_party/dependencies.cmake)

set(EASEL_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
add_subdirectory(core)
if(EASEL_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
set(EASEL_BUILD_PYTHON ${EASEL_PYTHON})
if(EASEL_PYTHON AND EASEL_SANITIZE)
  message(STATUS "EASEL_PYTHON: the Python module is not built under EASEL_SANITIZE (docs/python.md)")
  set(EASEL_BUILD_PYTHON OFF)
endif()
if(EASEL_BUILD_PYTHON)
  # The module is a shared object: the static libraries it links must be position-independent code.
  set_target_properties(easel_model easel_render PROPERTIES POSITION_INDEPENDENT_CODE ON)
endif()
add_subdirectory(ui)
add_subdirectory(app)
if(EASEL_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
