# The helium/nitrogen dusty shock tube of Houim & Oran (2016): a 1 m closed
# tube, diaphragm at 0.5 m, helium at 10 atm | nitrogen at 1 atm, 300 K both
# sides. The nitrogen side holds alpha = 4.555e-4 of 10 um grains of
# 2500 kg/m^3 (25 um by override: granular.bins[0].diameter=25e-6). The
# shock leaves the dust behind it, which then drags the gas to rest; the
# helium-nitrogen contact follows. Plot p, T and alpha along the tube:
#   tools/plot_profiles.py output/he_n2_dusty_tube/he_n2_dusty_tube.xdmf --fields gas.p,gas.T,bin1.alpha
problem:
  name: he_n2_dusty_tube
  t_end: 4.0e-4
mesh:
  dim: 1
  cells: [2000]
  block_cells: [100]
  lower: [0.0]
  upper: [1.0]
boundary:
  x_lower: reflecting
  x_upper: reflecting
gas:
  species:
    - {name: N2, gamma: 1.4, molecular_weight: 0.0280134, viscosity: 1.79e-5, conductivity: 0.0258}
    - {name: He, gamma: 1.6667, molecular_weight: 0.0040026, viscosity: 1.99e-5, conductivity: 0.1513}
  default_species: N2
granular:
  bins:
    - {name: grains_10um, diameter: 10.0e-6, density: 2500.0, restitution: 0.9, cv: 1000.0}
initial:
  state: {T: 300.0, p: 101325.0, bins: [{alpha: 4.555e-4}]}
  regions:
    - {shape: halfspace, axis: x, side: below, position: 0.5,
       state: {T: 300.0, p: 1013250.0, mass_fractions: {He: 1.0}}}
output:
  dir: output/he_n2_dusty_tube
  dt: 1.0e-4
  history_every: 10
