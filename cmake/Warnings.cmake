# Warnings as errors for the project's own targets only (third-party headers are
# included as SYSTEM so their warnings do not count).
function(atmosphere_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion -Werror)
endfunction()
