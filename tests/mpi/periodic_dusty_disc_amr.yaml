# A dusty disc carried diagonally across a doubly periodic box, refined
# where the grains are (adaptive, two levels): blocks move between ranks at
# every regrid and the halo copies wrap around both periodic directions.
problem: {name: periodic_dusty_disc_amr, t_end: 0.012}
mesh:
  dim: 2
  cells: [32, 32]
  block_cells: [8, 8]
  lower: [0.0, 0.0]
  upper: [1.0, 1.0]
  max_level: 2
  adapt:
    every: 3
    criteria:
      - {field: solid.alpha_total, method: value, refine: 1.0e-3, derefine: 1.0e-4}
boundary: {x_lower: periodic, x_upper: periodic, y_lower: periodic, y_upper: periodic}
granular:
  bins: [{diameter: 50.0e-6, density: 2500.0, cv: 800.0}, {diameter: 20.0e-6, density: 1300.0, cv: 1000.0}]
initial:
  state: {rho: 1.0, p: 2.5, u: 20.0, v: 10.0}
  regions:
    - {shape: sphere, center: [0.85, 0.8], radius: 0.12,
       state: {rho: 4.0, p: 2.5, u: 20.0, v: 10.0, bins: [{alpha: 0.05, u: 20.0, v: 10.0}, {alpha: 0.02, u: 20.0, v: 10.0}]}}
output: {dir: output/periodic_dusty_disc_amr, dt: 0.004}
