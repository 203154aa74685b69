# Explosion products against air, 1D spherical: the charge of
# blast_sphere_1d.yaml (argon-like products, gamma 1.2, 39.948 g/mol, at
# 1.38 GPa and 4020 K inside r = 0.02366 m, ~90 g TNT) in air at 1 atm and
# 300 K (gamma 1.4, 28.96 g/mol). Two gases: the products keep their own
# gamma while they expand behind the air shock (history: gas.mass_products,
# gas.mass_air; snapshots: gas.Y_products, gas.gamma). The air shock leads,
# the products-air contact (the fireball's edge) follows, overshoots and
# falls back. With one gas (gas.species removed, gas.gamma: 1.4) the
# products would expand as air does.
problem:
  name: blast_products_air_1d
  t_end: 1.0e-3
mesh:
  dim: 1
  geometry: spherical
  cells: [1000]
  block_cells: [100]
  lower: [0.0]
  upper: [2.0]
boundary:
  x_lower: axis
  x_upper: outflow
numerics:
  # 0.4 fails in the first step at 16 cells (the fuzz tests shrink every
  # deck so), where the charge spans a cell and a half; 0.3 holds.
  cfl: 0.3
gas:
  species:
    - {name: air, gamma: 1.4, molecular_weight: 0.0289647}
    - {name: products, gamma: 1.2, molecular_weight: 0.039948}
  default_species: air
initial:
  state: {T: 300.0, p: 101325.0}
  regions:
    - {shape: sphere, center: [0.0], radius: 0.02366, state: {T: 4020.0, p: 1.38e9, mass_fractions: {products: 1.0}}}
output:
  dir: output/blast_products_air_1d
  dt: 2.5e-4
  history_every: 10
