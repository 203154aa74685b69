# Compiler flags for grainshock targets (not for dependencies).
# -fno-math-errno lets pow/sqrt vectorise without giving up NaN checks, which
# -ffast-math (-ffinite-math-only) would remove. -fno-trapping-math lets the
# vectoriser evaluate a comparison that the scalar code would have skipped
# (the branch-free Riemann solver's selects); no code here traps on FP
# exceptions, and results are unchanged (it licenses no reassociation).
add_library(grainshock_flags INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND NOT Kokkos_ENABLE_CUDA)
  target_compile_options(grainshock_flags INTERFACE -Wall -Wextra -Wno-unused-parameter
                         $<$<CONFIG:Release>:-fno-math-errno -fno-trapping-math>)
  if(GRAINSHOCK_NATIVE)
    target_compile_options(grainshock_flags INTERFACE $<$<CONFIG:Release>:-march=native>)
  endif()
endif()
if(GRAINSHOCK_SANITIZE)
  target_compile_options(grainshock_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(grainshock_flags INTERFACE -fsanitize=address,undefined)
endif()
