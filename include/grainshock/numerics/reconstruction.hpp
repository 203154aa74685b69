#pragma once
// MUSCL face values from four cell values along a line (thesis 4.2): the
// kappa scheme of van Leer, limited per slope. With minmod the slopes are
// bounded by the compression factor b = (3-kappa)/(1-kappa), which keeps the
// scheme TVD and the face value between the neighbouring cell values;
// unlimited (none) gives the plain kappa scheme (third order for kappa = 1/3)
// for smooth problems. van Albada is a smooth symmetric slope (second order).
#include <Kokkos_Core.hpp>
#include <cmath>

namespace grainshock {

enum class Limiter : int { Minmod = 0, VanAlbada = 1, None = 2 };
enum class Reconstruction : int { FirstOrder = 0, Muscl = 1 };

KOKKOS_FORCEINLINE_FUNCTION double minmod(double a, double b) {
  if (a * b <= 0.0) return 0.0;
  return std::fabs(a) < std::fabs(b) ? a : b;
}

KOKKOS_FORCEINLINE_FUNCTION double van_albada_slope(double a, double b) {
  if (a * b <= 0.0) return 0.0;
  return a * b * (a + b) / (a * a + b * b);
}

// Limited backward and forward differences of a cell with differences dm, dp.
template <Limiter LIM>
KOKKOS_FORCEINLINE_FUNCTION void limited_slopes(double kappa, double dm, double dp, double& sm, double& sp) {
  if constexpr (LIM == Limiter::Minmod) {
    const double b = (3.0 - kappa) / (1.0 - kappa);
    sm = minmod(dm, b * dp);
    sp = minmod(dp, b * dm);
  } else if constexpr (LIM == Limiter::VanAlbada) {
    sm = sp = van_albada_slope(dm, dp);
  } else {
    sm = dm;
    sp = dp;
  }
}

// The limiter as a compile-time choice (kernels that vectorise over faces)
// or a run-time one (MusclScheme, which switches to these).
template <Limiter LIM>
struct LimitedMuscl {
  double kappa = 1.0 / 3.0;

  // Value of cell c on its upper face, given its neighbours m (lower) and p (upper).
  KOKKOS_FORCEINLINE_FUNCTION double upper_face(double m, double c, double p) const {
    double sm = 0, sp = 0;
    limited_slopes<LIM>(kappa, c - m, p - c, sm, sp);
    return c + 0.25 * ((1.0 - kappa) * sm + (1.0 + kappa) * sp);
  }
  // Value of cell c on its lower face.
  KOKKOS_FORCEINLINE_FUNCTION double lower_face(double m, double c, double p) const {
    double sm = 0, sp = 0;
    limited_slopes<LIM>(kappa, c - m, p - c, sm, sp);
    return c - 0.25 * ((1.0 - kappa) * sp + (1.0 + kappa) * sm);
  }
};

struct MusclScheme {
  Limiter limiter = Limiter::Minmod;
  double kappa = 1.0 / 3.0;

  template <Limiter LIM>
  KOKKOS_INLINE_FUNCTION LimitedMuscl<LIM> with() const {
    return LimitedMuscl<LIM>{kappa};
  }
  KOKKOS_INLINE_FUNCTION double upper_face(double m, double c, double p) const {
    switch (limiter) {
      case Limiter::Minmod: return with<Limiter::Minmod>().upper_face(m, c, p);
      case Limiter::VanAlbada: return with<Limiter::VanAlbada>().upper_face(m, c, p);
      default: return with<Limiter::None>().upper_face(m, c, p);
    }
  }
  KOKKOS_INLINE_FUNCTION double lower_face(double m, double c, double p) const {
    switch (limiter) {
      case Limiter::Minmod: return with<Limiter::Minmod>().lower_face(m, c, p);
      case Limiter::VanAlbada: return with<Limiter::VanAlbada>().lower_face(m, c, p);
      default: return with<Limiter::None>().lower_face(m, c, p);
    }
  }
};

}  // namespace grainshock
