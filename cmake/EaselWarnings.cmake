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
