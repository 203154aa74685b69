# A charge exploding in a granular medium, 1D spherical (thesis Sec. 6.2,
# Table 6.1; Fig. 6.2-6.3): argon-like explosion products at 1.38 GPa,
# 4020 K inside r = 0.02366 m (the energy of ~90 g TNT) drive a granular
# shock into 1 um grains (2000 kg/m^3, e = 0.01, Cv 2000 J/(kg K)) at
# alpha 0.25 in 10 Pa, 100 K gas.
#
# history.csv: granular_shock_radius (front of the compacted region, where
# the total solids fraction first exceeds output.shock_alpha from outside)
# and contact_radius (where the driving gas first meets the particles).
# Fit R ~ t^n and draw Fig. 6.3:
#   tools/fit_power_law output/granular_blast_1d_spherical*/history.csv --column granular_shock_radius
#
# Status: runs at 200, 400 (this default, CFL 0.3; 17 s on one core) and
# 800 cells (94 s). Fitted over 1-9 ms, the granular shock's exponent is
# n = 0.344 / 0.351 / 0.356 at 200 / 400 / 800 cells, and the contact's
# 0.443 (noisy) / 0.357 / 0.357. That is converging near 0.36, not to the
# thesis' 0.4 (the energy-conserving Sedov value 2/5): with e = 0.01 the
# compacted grains dissipate the blast energy, which moves n towards the
# momentum-conserving snowplow value 1/4. 1600 cells spends its first
# millisecond at dt ~ 5e-9 s (the bed at the contact near packing) and
# would need about 12 min on one core. (The 800-cell run failed within
# 50 us until the dense-packing flux displaced gas and entered the step.)
# Overrides for that study and the volume-fraction series 0.25-0.45:
#   grainshock inputs/granular_blast_1d_spherical.yaml mesh.cells=[1600] mesh.block_cells=[100]
#   grainshock inputs/granular_blast_1d_spherical.yaml initial.state.bins[0].alpha=0.45 output.shock_alpha=0.5
# (keep output.shock_alpha above the background volume fraction). The
# thesis used MUSCL/van Albada and RK4 (numerics.limiter=van_albada
# numerics.integrator=rk4).
problem:
  name: granular_blast_1d_spherical
  t_end: 9.0e-3
mesh:
  dim: 1
  geometry: spherical
  cells: [400]
  block_cells: [100]
  lower: [0.0]
  upper: [0.5]
boundary:
  x_lower: axis
  x_upper: outflow
numerics:
  cfl: 0.3
gas:
  gamma: 1.2
  molecular_weight: 0.039948
granular:
  bins:
    - {name: regolith, diameter: 1.0e-6, density: 2000.0, restitution: 0.01, cv: 2000.0}
initial:
  state: {T: 100.0, p: 10.0, bins: [{alpha: 0.25, T: 100.0}]}
  regions:
    - {shape: sphere, center: [0.0], radius: 0.02366, state: {T: 4020.0, p: 1.38e9}}
output:
  dir: output/granular_blast_1d_spherical
  dt: 1.0e-3
  history_every: 5
  shock_alpha: 0.3
  edge_alpha: 1.0e-3
