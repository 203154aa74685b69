# A Mach 1.4 shock over two stratified dust layers (thesis Sec. 5.4.1-5.4.2,
# Fig. 5.24-5.25): a 10 mm layer of 80 um grains on the channel floor under
# a 2.7 mm layer of 10 um grains (both 1300 kg/m^3, alpha 0.47, e 0.9), air
# at 67 kPa / 295 K, the shock started at x = 0.05 m; gravity and lift on.
# The thesis finds the 80 um grains of the lower layer lifted higher than
# the 10 um ones above them, far enough behind the shock, after a first
# stage where the top layer is pushed into the bottom one. Edge heights
# (alpha = 5e-5 per bin) above the layers' top, against the distance behind
# the shock, are in NAME.lifting.NNNNN.csv (tools/plot_lifting.py).
#
# Channel: the thesis' 10.2 cm height; 3.06 m long instead of its 7 m (the
# shock reaches ~1.5 m by t_end; the full length: "mesh.upper=[6.97, 0.102]"
# "mesh.cells=[820, 12]"). Mesh as in dust_layer_2d_case1.yaml: 8.5 mm root
# cells, 3 levels (finest 1.06 mm: 9 cells in the bottom layer, 3 in the
# top one, cells filled by their centres, so 9.6 + 3.2 mm), 10 x 4 blocks,
# the layers held on the finest level, the shock and the lifted dust
# refined as they go. The thesis ran 5 levels over 5 mm root cells (156 um
# finest), which do not divide the 10.2 cm height into 4-cell blocks; the
# nearest here, 6 levels (133 um finest):
#   mesh.max_level=6 mesh.refine[0].level=6
# Measured at the default (2 threads): 4242 steps in 8 min, 0.26 of a
# uniform 1.06 mm mesh's cell updates (the finest band is 17 mm of the 10.2
# cm, so no mesh with the layers on the finest level goes below ~0.2), no
# step retried, a clipped mass of 6e-9 of the dust. Behind the shock the 80 um
# edge stands 1.4 mm higher than ahead of it (the 80 um grains mixed up into
# the 10 um layer, the thesis' first stage); the edges do not rise above the
# layers' top within 0.7 m of the shock (the lifting gap of case I, see its
# header); what stands higher further back (to 6 cm at 1.2-1.4 m behind the
# shock by 3 ms) is dust blown off the layers' front end.
#
# Series as overrides:
#   top layer 20 / 40 um (Sec. 5.4.2.2, Fig. 5.26-5.27): granular.bins[1].diameter=20e-6 (40e-6)
#   thin layers (Sec. 5.4.2.3): bottom 3 mm, top 0.32 mm, 1330 kg/m^3;
#     first series (Table 5.7), top 15 um over 15 / 30 / 60 um:
#       "initial.regions[0].upper=[3.06, 0.003]" "initial.regions[1].lower=[0.05, 0.003]"
#       "initial.regions[1].upper=[3.06, 0.00332]" "mesh.refine[0].upper=[3.06, 0.00332]"
#       "output.lifting.layer_top=0.00332" granular.bins[0].density=1330 granular.bins[1].density=1330
#       granular.bins[0].diameter=15e-6 (30e-6, 60e-6) granular.bins[1].diameter=15e-6
#     second series (Table 5.8): the same with the sizes swapped (15 um bottom;
#       top 15 / 30 / 60 um). The 0.32 mm top layer needs the thesis' 5-6
#       levels (it was two cells at 156 um, Sec. 5.4.4); at 1.06 mm it is
#       less than one cell.
#   rock dust on coal dust (Sec. 5.4.3.1): 4 mm of coal (30 um, 1330
#     kg/m^3) under 1 mm of rock (15 um, 2680 kg/m^3):
#       granular.bins[0].name=coal granular.bins[0].kind=coal granular.bins[0].diameter=30e-6
#       granular.bins[0].density=1330 granular.bins[1].name=rock granular.bins[1].kind=rock
#       granular.bins[1].diameter=15e-6 granular.bins[1].density=2680
#       "initial.regions[0].upper=[3.06, 0.004]" "initial.regions[1].lower=[0.05, 0.004]"
#       "initial.regions[1].upper=[3.06, 0.005]" "mesh.refine[0].upper=[3.06, 0.005]"
#       output.lifting.layer_top=0.005 mesh.max_level=4 mesh.refine[0].level=4
#     (rock 2 / 3 mm, Sec. 5.4.3.2: the rock region's upper 0.006 / 0.007,
#     with the zone and layer_top); the three layers of Sec. 5.4.3.3 (coal 1
#     mm on rock 3 mm on coal 4 mm) add a third region of bin 0 on top.
#     The kinds put the total incombustible content above the layer's top
#     (Sec. 5.4.3.2, 80 % wanted) in history.csv as tic_lifted.
#
# The layers start at the shock: behind it their pores would hold unshocked
# gas under the post-shock flow, a corner of three states that at 1.06 mm
# drove one cell's gas pressure negative at step 2 (a step retry; case I's
# 2.08 mm cells take it without one).
# The ends: an inflow of the post-shock state and zero gradient (outflow),
# as in dust_layer_2d_case1.yaml; top and bottom reflecting (the thesis'
# symmetry planes).
problem:
  name: stratified_layers
  t_end: 3.0e-3
mesh:
  dim: 2
  cells: [360, 12]
  block_cells: [10, 4]
  lower: [0.0, 0.0]
  upper: [3.06, 0.102]
  max_level: 3
  refine:
    - {shape: box, lower: [0.0, 0.0], upper: [3.06, 0.0127], level: 3}
  adapt:
    every: 4
    buffer: 1
    criteria:
      - {field: gas.p, method: loehner, refine: 0.3, derefine: 0.1}
      - {field: solid.alpha_total, method: gradient, refine: 1.0e-3, derefine: 2.5e-4}
boundary:
  x_lower: inflow
  x_lower_inflow: {post_shock: true}
  x_upper: outflow
  y_lower: reflecting
  y_upper: reflecting
gas: {gamma: 1.4, molecular_weight: 0.0289647}
granular:
  bins:
    - {name: bottom_d80, diameter: 80.0e-6, density: 1300.0}
    - {name: top_d10, diameter: 10.0e-6, density: 1300.0}
  terms: {gravity: true, lift: true}
  gravity: [0.0, -9.81]
initial:
  state: {T: 295.0, p: 67000.0}
  shock: {mach: 1.4, position: 0.05, axis: x, direction: positive}
  regions:
    - {shape: box, lower: [0.05, 0.0], upper: [3.06, 0.010],
       state: {T: 295.0, p: 67000.0, bins: [{alpha: 0.47}, {alpha: 0.0}]}}
    - {shape: box, lower: [0.05, 0.010], upper: [3.06, 0.0127],
       state: {T: 295.0, p: 67000.0, bins: [{alpha: 0.0}, {alpha: 0.47}]}}
output:
  dir: output/stratified_layers_2d
  dt: 5.0e-4
  lifting: {layer_top: 0.0127}
