#pragma once
// glibc's vector math library (libmvec) on the host's vector lanes. GCC
// vectorises no loop that calls libm's scalar cbrt, pow or expm1; declared
// SIMD here, a vectorised loop calls libmvec's versions for whole vectors.
// libmvec rounds differently from libm (both within a few ulp), so a loop
// that calls them must put every cell on a vector lane (no scalar
// remainder): parallel_for_vectorised_whole_rows in mesh/cell_policy.hpp.
// Otherwise a cell's value would depend on where its row starts and ends,
// and so on the blocks and ranks (mpi.rank_independence).
// Only GCC on x86-64 with glibc (libm's link script pulls libmvec in);
// device compilers and every other host compiler see plain libm.
#include <cmath>

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__GLIBC__) && \
    !defined(__CUDACC__) && !defined(__HIPCC__) && !defined(GS_NO_HOST_VECTOR_MATH)
extern "C" {
__attribute__((simd("notinbranch"))) double cbrt(double) noexcept;
__attribute__((simd("notinbranch"))) double pow(double, double) noexcept;
#if __GLIBC_PREREQ(2, 35)  // libmvec's expm1
__attribute__((simd("notinbranch"))) double expm1(double) noexcept;
#endif
}
#endif

#include <Kokkos_Macros.hpp>

namespace grainshock {

// pow(x, y) of a base x >= 0 whose value at x = 0 the caller selects away.
// libmvec's pow takes a scalar path for a lane with x = 0, 4x slower; a
// guard `pow(x > 0 ? x : 1, y)` does not keep it off, since GCC splits
// the call over the select into x > 0 ? pow(x, y) : pow(1, y), folds the
// constant arm and calls pow on the raw x. A shift by 1e-300 it cannot
// split: the same bits for every x above 1e-284, the base 1e-300 at 0.
KOKKOS_FORCEINLINE_FUNCTION double pow_of_nonneg_base(double x, double y) { return pow(x + 1e-300, y); }

}  // namespace grainshock
