# Sod's shock tube on an adaptive mesh: 100 root cells and 2 levels (the
# finest spacing of a 400-cell run), refined where the density's second
# difference (Loehner) is large: the shock, the contact and the rarefaction's
# edges; blocks coarsen behind them. Against the exact solution its density
# error equals the uniform 400-cell run's within 1 % for 0.45 of its cell
# updates (tests/verification/test_amr.cpp).
problem:
  name: sod_amr
  t_end: 0.2
mesh:
  dim: 1
  cells: [100]
  block_cells: [10]
  lower: [0.0]
  upper: [1.0]
  max_level: 2
  adapt:
    every: 2
    criteria:
      - {field: gas.rho, method: loehner, refine: 0.3, derefine: 0.1}
gas:
  gamma: 1.4
initial:
  state: {rho: 0.125, p: 0.1}
  regions:
    - {shape: halfspace, axis: x, side: below, position: 0.5, state: {rho: 1.0, p: 1.0}}
output:
  dir: output/sod_amr
  dt: 0.05
