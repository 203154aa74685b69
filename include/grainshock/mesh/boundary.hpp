#pragma once
// Physical boundary conditions per domain face. The mesh maps a ghost cell to
// its source cell; what the source values mean (which components flip at a
// wall, what the inflow state is) is given by the state layer.
namespace grainshock {

// NonReflecting: the mesh fills its ghosts as Outflow (zero gradient); the
// gas then replaces its part of them (physics/coupling/nonreflecting_boundary.hpp).
enum class BoundaryKind : int { Outflow = 0, Reflecting = 1, Inflow = 2, Periodic = 3, NonReflecting = 4 };

struct BoundarySet {
  BoundaryKind kind[3][2] = {{BoundaryKind::Outflow, BoundaryKind::Outflow},
                             {BoundaryKind::Outflow, BoundaryKind::Outflow},
                             {BoundaryKind::Outflow, BoundaryKind::Outflow}};  // [dim][lower/upper]
};

}  // namespace grainshock
