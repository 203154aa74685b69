# The spherical twin of blast_tube_1d.yaml: the same gas states (thesis
# Table 6.1: 1.38 GPa, 4020 K argon-like products against 10 Pa, 100 K) in
# a sphere of radius 0.02366 m, the energy of ~90 g TNT (p V/(gamma-1) =
# 3.83e5 J; inputs may give it as {shape: sphere, center: [0.0],
# tnt_mass: 0.09, state: {...}} instead, radius from the energy). A
# positivity stress test with the hoop term and the axis: density and
# pressure must stay positive as the blast expands and the centre empties.
problem:
  name: blast_sphere_1d
  t_end: 2.0e-4
mesh:
  dim: 1
  geometry: spherical
  cells: [1000]
  block_cells: [100]
  lower: [0.0]
  upper: [0.5]
boundary:
  x_lower: axis
  x_upper: outflow
numerics:
  # The hoop term 2 p/r of the first cells limits positivity where the charge
  # spans only a cell or two (coarse overrides); 0.8 fails at 16 cells.
  cfl: 0.4
gas:
  gamma: 1.2
  molecular_weight: 0.039948
initial:
  state: {T: 100.0, p: 10.0}
  regions:
    - {shape: sphere, center: [0.0], radius: 0.02366, state: {T: 4020.0, p: 1.38e9}}
output:
  dir: output/blast_sphere_1d
  dt: 5.0e-5
