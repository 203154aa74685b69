# The shock-over-cylinder scene of shock_cylinder_2d.yaml on an adaptive
# mesh: 96 x 32 root cells and 2 levels, so the finest cells are those of the
# uniform 384 x 128 deck, placed where the density's second difference
# (Loehner) asks. Measured on 2 cores (perf/run_amr.sh): the density field at
# t = 1.2 ms differs from the uniform run's by 0.3 % (relative L1 on the fine
# grid) for 0.53 of its cell updates; the wake and the reflected shocks fill
# most of the channel by then, so the saving is modest in this scene.
problem:
  name: shock_cylinder_2d_amr
  t_end: 1.2e-3
mesh:
  dim: 2
  cells: [96, 32]
  block_cells: [16, 16]
  max_level: 2
  adapt:
    every: 4
    buffer: 2
    criteria:
      - {field: gas.rho, method: loehner, refine: 0.6, derefine: 0.3}
  lower: [0.0, 0.0]
  upper: [0.6, 0.2]
boundary:
  x_lower: inflow
  x_lower_inflow: {post_shock: true}
  x_upper: outflow
  y_lower: reflecting
  y_upper: reflecting
gas:
  gamma: 1.4
  molecular_weight: 0.0289647
initial:
  state: {T: 300.0, p: 101325.0}
  shock: {mach: 2.0, position: 0.05, axis: x, direction: positive}
  regions:
    - {shape: sphere, center: [0.15, 0.1], radius: 0.04, state: {T: 100.0, p: 101325.0}}
output:
  dir: output/shock_cylinder_2d_amr
  dt: 2.0e-4
