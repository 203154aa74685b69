# A 3D charge (its energy spread over the cells it covers, summed over
# ranks) in a box with a dusty floor: walls below and above, periodic
# along x, outflow along y; a static zone refines the charge's corner, so
# the exchange crosses faces, edges and corners between levels and ranks.
problem: {name: blast_box_3d, t_end: 4.0e-5}
mesh:
  dim: 3
  cells: [16, 16, 16]
  block_cells: [8, 8, 8]
  lower: [0.0, 0.0, 0.0]
  upper: [0.4, 0.4, 0.4]
  max_level: 1
  refine:
    - {shape: box, lower: [0.0, 0.0, 0.0], upper: [0.15, 0.15, 0.15], level: 1}
boundary: {x_lower: periodic, x_upper: periodic, y_lower: outflow, y_upper: outflow, z_lower: reflecting, z_upper: reflecting}
gas: {gamma: 1.4, molecular_weight: 0.0289647}
granular:
  bins: [{diameter: 20.0e-6, density: 2500.0, cv: 800.0}]
initial:
  state: {T: 300.0, p: 101325.0}
  regions:
    - {shape: box, lower: [0.0, 0.0, 0.0], upper: [0.4, 0.4, 0.05], state: {T: 300.0, p: 101325.0, bins: [{alpha: 0.01}]}}
    - {shape: sphere, center: [0.1, 0.1, 0.1], radius: 0.06, energy: 2.0e4}
output: {dir: output/blast_box_3d, dt: 2.0e-5}
