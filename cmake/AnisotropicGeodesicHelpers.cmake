# Helpers shared by the package's CMakeLists files.
include_guard(GLOBAL)

# ag_configure_target(<target>)
#   Warnings (-Wall -Wextra, -Werror with AG_WERROR) for the package's own
#   targets only; the INTERFACE library itself stays warning-neutral so that
#   users' flags are not changed.
function(ag_configure_target target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra)
    if(AG_WERROR)
      target_compile_options(${target} PRIVATE -Werror)
    endif()
  elseif(MSVC)
    target_compile_options(${target} PRIVATE /W4)
    if(AG_WERROR)
      target_compile_options(${target} PRIVATE /WX)
    endif()
  endif()
endfunction()
