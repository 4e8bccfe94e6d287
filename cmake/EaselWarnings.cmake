# Our own targets get strict warnings; third-party code never does.
function(easel_target_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wshadow -Werror)
endfunction()
