# The dense granular shock tube of Houim & Oran (2016): a closed tube of
# 0.06 m, air at 300 K on both sides of a diaphragm at 0.03 m, 100 atm on
# the left and 1 atm on the right, where the air holds alpha = 0.4 of 5 um
# grains (1470 kg/m^3, e = 0.999, alpha_max 0.65, Johnson-Jackson friction
# with Fr = 0.1 Pa and alpha_c = 0.5). The driver gas compacts the bed into
# a packed front near alpha_max and pushes it along the tube; 100 us.
# 1200 cells (50 um) as the paper and the performance issue use, in two
# blocks (one per thread of two; 100-cell blocks gave the same fields bit
# for bit, 6 % slower on one core: 10.57 s against 9.89 s).
# With the dense-packing terms off (granular.dense_packing.dissipation=false
# granular.dense_packing.modification=false) see tests/regression.
problem:
  name: dense_tube_ho16
  t_end: 1.0e-4
mesh:
  dim: 1
  cells: [1200]
  block_cells: [600]
  lower: [0.0]
  upper: [0.06]
boundary:
  x_lower: reflecting
  x_upper: reflecting
granular:
  alpha_max_single: 0.65
  bins:
    - {name: grains_5um, diameter: 5.0e-6, density: 1470.0, restitution: 0.999}
  friction: {enabled: true, coefficient: 0.1, alpha_c: 0.5}
initial:
  state: {T: 300.0, p: 101325.0, bins: [{alpha: 0.4}]}
  regions:
    - shape: halfspace
      axis: x
      side: below
      position: 0.03
      state: {T: 300.0, p: 10132500.0}
output:
  dir: output/dense_tube_ho16
  dt: 2.5e-5
