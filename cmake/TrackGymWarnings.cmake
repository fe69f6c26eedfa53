# Warnings are errors for our own targets only; generated and third-party code
# (fastddsgen output, LibTorch headers) is compiled without -Werror.
function(trackgym_strict_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
endfunction()
