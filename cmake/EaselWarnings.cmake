# Our own targets get strict warnings; third-party code never does.
function(easel_target_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wshadow -Werror)
  if(EASEL_SANITIZE)
    # GCC 12's -Wmaybe-uninitialized reports false positives inside libstdc++ and OpenMesh templates when
    # ASan instruments them; the normal build keeps the warning as an error.
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
  endif()
endfunction()
