# A charge exploding under the surface of comet regolith, 2D axisymmetric
# (thesis Sec. 6.3, Table 6.1, Fig. 6.4-6.9). r-z: r from the axis to 20 m,
# z from 0 (a symmetry plane: slip, adiabatic wall) to 40 m; the surface at
# z = 20 m (the thesis does not give its height: the middle of the domain).
# Below it 1 um grains (2000 kg/m^3, e = 0.01, Cv 2000 J/(kg K)) at alpha
# 0.25 in 10 Pa, 100 K gas; above it that gas alone. The charge is the
# thesis' pocket of argon-like products (W 39.948 g/mol, gamma 1.2) at
# 1.38 GPa, 4020 K whose internal energy is that of 1688 g of TNT (its grid
# study's charge, Sec. 6.3.6: r = 0.0625 m, two cells of the finest level
# here), 1.5 m below the surface.
#
# Mesh: 40 x 80 root cells of 0.5 m and 4 levels, finest 31.25 mm (the
# thesis' coarsest grid-study level had 17.36 mm). The charge's surroundings
# stay at the finest level (mesh.refine) and the compacted regolith
# (total solids fraction above 0.28) is followed by mesh.adapt; the undisturbed
# surface stays on the root level.
#
# history.csv: per ray from the charge's centre (angles from +r towards +z:
# -90 down the axis, -45, 0 along the surface, 45, 90 up the axis)
# granular_shock_radius_<angle>deg (the farthest cell above alpha 0.3) and
# contact_radius_<angle>deg (the cavity's edge: the farthest cell inside that
# front at alpha 0.1 or less), and ejecta_height (the highest cell above
# the surface on the axis above alpha 0.01). Fit R ~ t^n:
#   tools/fit_power_law output/subsurface_explosion_2d/history.csv --column granular_shock_radius_-45deg --t-min 0.02 --t-max 0.08
#
# Measured on this 2-core VM (2 threads): 11 600 steps to 0.2 s in about
# 7.5 min (10 min with a build running beside it), 5 000-13 600 cells, 170 MB.
# The granular shock is 18 % farther along the axis than at 45 degrees at 4 ms (the charge is painted on cells: a short
# cylinder, not a sphere), 4 % at 0.1 s, 2 % at 0.19 s; its exponent over
# 20-80 ms is 0.365 at -45 and 0 degrees, 0.334 down the axis, against
# 0.362 of the 1D spherical run of the same charge and cells. The shock
# reaches the surface at about 0.1 s; gas leaving through the surface lifts
# grains above it from 0.09 s, before the shock arrives (as the thesis finds,
# Sec. 6.4.1); the ejecta front is 0.7 m up at 0.19 s.
#
# Overrides:
#   depth 3 m (Fig. 6.6, 6.7, 6.9):
#     initial.regions[1].center=[0.0,17.0] mesh.refine[0].center=[0.0,17.0] output.blast_center=[0.0,17.0]
#   the thesis' 90 g charge (r = 0.0237 m; needs 6 levels here, 7.8 mm):
#     initial.regions[1].tnt_mass=0.09 mesh.max_level=6 mesh.refine[0].level=6
#   the thesis' finest grid (4.34 mm; Fig. 6.9c): a root of 18 x 36 cells of
#     1.111 m with 8 levels (mesh.cells=[18,36] mesh.block_cells=[9,9]
#     mesh.max_level=8 mesh.refine[0].level=8): check its size with --check
#   alpha_s 0.35 / 0.45 (Fig. 6.7): initial.regions[0].state.bins[0].alpha=0.35
#     and keep output.shock_alpha and the adapt threshold above it
#   background 10 K / 50 K (Fig. 6.8): initial.state.T=10 initial.regions[0].state.T=10
#     initial.regions[0].state.bins[0].T=10
# The thesis used MUSCL/van Albada and RK4 (numerics.limiter=van_albada
# numerics.integrator=rk4).
problem:
  name: subsurface_explosion_2d
  t_end: 0.2
mesh:
  dim: 2
  geometry: axisymmetric
  cells: [40, 80]
  block_cells: [8, 8]
  lower: [0.0, 0.0]
  upper: [20.0, 40.0]
  max_level: 4
  refine:
    - {shape: sphere, center: [0.0, 18.5], radius: 0.5, level: 4}
  adapt:
    every: 4
    buffer: 2
    criteria:
      - {field: solid.alpha_total, method: value, refine: 0.28, derefine: 0.26}
boundary:
  x_lower: axis
  x_upper: outflow
  y_lower: reflecting
  y_upper: outflow
numerics:
  cfl: 0.3
gas:
  gamma: 1.2
  molecular_weight: 0.039948
granular:
  bins:
    - {name: regolith, diameter: 1.0e-6, density: 2000.0, restitution: 0.01, cv: 2000.0}
initial:
  state: {T: 100.0, p: 10.0}
  regions:
    - {shape: box, lower: [0.0, 0.0], upper: [20.0, 20.0], state: {T: 100.0, p: 10.0, bins: [{alpha: 0.25, T: 100.0}]}}
    - {shape: sphere, center: [0.0, 18.5], tnt_mass: 1.688, state: {T: 4020.0, p: 1.38e9}}
output:
  dir: output/subsurface_explosion_2d
  dt: 0.01
  history_every: 20
  shock_alpha: 0.3
  edge_alpha: 1.0e-2
  contact_alpha: 0.1
  blast_center: [0.0, 18.5]
  blast_rays: [-90, -45, 0, 45, 90]
  surface_height: 20.0
