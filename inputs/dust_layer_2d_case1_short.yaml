# The first 1.2 m of the dust-layer case I (inputs/dust_layer_2d_case1.yaml:
# thesis Sec. 5.3, Tables 5.4-5.5; Mach 1.4 into air at 67 kPa / 295 K over
# a 1.27 cm layer of 80 + 10 um grains, 1300 kg/m^3, alpha 0.235 each,
# gravity and lift on) on one uniform level of 1.27 mm cells, ten across the
# layer, under a 5.08 cm lid: a study deck for what the layer does in the
# first 2 ms behind the shock (docs/model.md, "The shocked layer"), about a
# minute on 2 cores. The lid is closer than the thesis' 20 cm channel top;
# the shock is planar, so what comes back from it is the layer's own
# disturbance. output.force_budget=true adds each force per bin.
problem:
  name: dust_layer_case1_short
  t_end: 2.3e-3
mesh:
  dim: 2
  cells: [960, 40]
  block_cells: [40, 40]
  lower: [0.0, 0.0]
  upper: [1.2192, 0.0508]
boundary:
  x_lower: inflow
  x_lower_inflow: {post_shock: true}
  x_upper: outflow
  y_lower: reflecting
  y_upper: reflecting
gas: {gamma: 1.4, molecular_weight: 0.0289647}
granular:
  bins:
    - {name: d80, diameter: 80.0e-6, density: 1300.0}
    - {name: d10, diameter: 10.0e-6, density: 1300.0}
  terms: {gravity: true, lift: true}
  gravity: [0.0, -9.81]
initial:
  state: {T: 295.0, p: 67000.0}
  shock: {mach: 1.4, position: 0.05, axis: x, direction: positive}
  regions:
    - {shape: box, lower: [0.0, 0.0], upper: [1.2192, 0.0127],
       state: {T: 295.0, p: 67000.0, bins: [{alpha: 0.235}, {alpha: 0.235}]}}
output:
  dir: output/dust_layer_2d_case1_short
  dt: 2.0e-4
  lifting: {layer_top: 0.0127}
