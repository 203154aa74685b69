# A Mach 1.4 shock over a layer of mixed dust on a channel floor (thesis
# Sec. 5.3, Tables 5.4-5.5, case I; the experiments of Chowdhury et al.):
# a 3 m x 0.2 m channel in air at 67 kPa / 295 K, a 1.27 cm layer of 80 um
# and 10 um grains (1300 kg/m^3, alpha 0.235 each) on the floor, gravity on,
# the shock started at x = 0.1 m and run until it is near x = 2.2 m. The
# layer edge (alpha = 5e-5 per bin) above the initial top, against the
# distance behind the shock, is in NAME.lifting.NNNNN.csv; plot it with
#   tools/gs_python tools/plot_lifting.py OUT/*.lifting.00008.csv --out lift.png
#
# Mesh: 180 x 12 root cells (1.67 cm) and 3 levels (finest 2.08 mm, six
# cells across the layer); the layer stays on the finest level, the shock
# and the lifted dust refine as they go. Blocks are 10 x 4 cells, flat on
# purpose: refining a block refines its whole height, so the finest level
# covers at least its parent block's height (8 finest cells, here 1.67 cm
# for the 1.27 cm layer), and narrow, so that the shock's full-height
# column of finest blocks is 4 cm wide, not 8 (20 x 4 blocks: 0.200 of the
# uniform cell updates, 6 x 4: 0.157 but 1.3x slower per cell for their
# ghosts); buffer 1, since a buffer of 2 or more cells of a 4-cell-tall
# block would refine the row above the layer too (the shock moves ~2 cells
# in the 4 steps between regrids, but its Loehner indicator flags enough
# cells ahead: every 2 gives the same to 1.5 ms); the solids criterion at
# 1e-3 (chosen when the dense-packing flux F still acted below the
# friction onset and crept the layer's top up ahead of the shock, alpha
# 5e-4 in the empty cell above it by 3 ms, which at 2e-4 refined the whole
# row above the layer after 2 ms; F now starts at alpha_c, docs/model.md,
# and the top stays put). Over the whole run (3071 steps, as on the
# uniform mesh): 0.176 of the cell updates of the same run on a uniform
# 2.08 mm mesh (5.7x fewer; history.csv mesh.cells), with the density
# within 6.8e-4 and the solids fraction within 7.2e-4 of the uniform
# run's at 4.4 ms (relative L1, perf/amr_compare.py), the shock in the
# same cell at every output and the mean edge heights of the dust blown
# off the front end 1.4-1.8 m behind the shock within 1.6 % (80 um) and
# 3.8 % (10 um) of the uniform run's (20 x 4 blocks: 1.0 %, 4.0 %); to
# 1.5 ms, perf/run_amr.sh. 2-4 minutes on 2 cores (the uniform run: 12).
# Cheaper, at a small cost in fidelity: mesh.adapt.criteria[0].max_level=2
# keeps the gas shock above the layer at 4.2 mm (measured on 20 x 4 blocks
# while F still crept the top up, to 1.5 ms: 0.16 of the uniform cell
# updates; density within 6.7e-4, solids within 2.6e-4; the mean 80 um edge
# height 0.3-0.7 m behind the shock, there the dust blown off the layer's
# front end, 5.37 mm against the uniform run's 5.62, the 10 um one 4.06
# against 3.96). The thesis' resolution, 5 levels over 5 mm root cells
# (156 um finest):
#   "mesh.cells=[600, 40]" mesh.max_level=5 mesh.refine[0].level=5
# --check: 1.8 million cells at the start (5.1 million with ghosts, about
# 5.3 GB) against 24.6 million uniform; some 4e4 steps of 2-3e6 cells,
# ~1e11 cell updates: 50-100 hours on 2 cores at 3-6e5 cell updates/s,
# i.e. a cluster run (mpirun -np N; the deck does not change).
#
# Lifting near the shock needs finer cells than this deck's (docs/model.md,
# "Lifting and resolution"): the layer edge within a metre behind the shock
# does not rise here (2.08 mm) nor at 1.04 mm (mesh.max_level=4
# mesh.refine[0].level=4; 0.1-0.2 mm for 80 um), where the thesis (Fig.
# 5.10, 625-156 um cells) shows centimetres. Lift raises the grains, and it
# grows with the shear the cells resolve at the layer's top: on the short
# deck at 1 ms, 0.1-0.2 m behind the shock, the dispersed 80 um grains feel
# 4.3e3 m/s^2 of lift at 0.635 mm and 7.4e3 at 0.32 mm (none dispersed at
# 1.27 mm), and their edge stands 0.56 mm up 0.2-0.3 m behind the shock at
# 0.32 mm, 0.05 mm at 0.635 mm, not at all at 1.27 mm; the 10 um edge does
# not rise at any of them. What rises here (to 2-14 cm, 1-1.5 m behind the
# shock) is the dust blown off the layer's front end at the inflow face.
# Behind the shock the gas flows down into the layer's pores and compacts
# it 4.4 mm below its initial top; ~1 ms later the pore gas flows back out
# and lifts the compacted bed at ~2 m/s (docs/model.md "The shocked layer").
#
# Variants (overrides):
#   case II (Table 5.5):        granular.bins[0].diameter=120e-6
#   Table 5.6, both 80 um, 1000/1500 kg/m^3: granular.bins[1].diameter=80e-6
#                                granular.bins[0].density=1000 granular.bins[1].density=1500
#                                (case II: granular.bins[1].density=3000)
#   zero granular temperature (Fig. 5.19): granular.terms.pte=false
#   lift coefficient (Fig. 5.21):          granular.lift_coefficient=0.25 (or granular.terms.lift=false)
# The ends are zero-gradient (outflow) and an inflow of the post-shock state;
# boundary.x_upper=nonreflecting gives the thesis' kind (docs/model.md,
# "Non-reflecting boundaries"); the shock stays well clear of the right end.
problem:
  name: dust_layer_case1
  t_end: 4.4e-3
mesh:
  dim: 2
  cells: [180, 12]
  block_cells: [10, 4]
  lower: [0.0, 0.0]
  upper: [3.0, 0.2]
  max_level: 3
  refine:
    - {shape: box, lower: [0.0, 0.0], upper: [3.0, 0.0127], level: 3}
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
    - {name: d80, diameter: 80.0e-6, density: 1300.0}
    - {name: d10, diameter: 10.0e-6, density: 1300.0}
  terms: {gravity: true, lift: true}
  gravity: [0.0, -9.81]
initial:
  state: {T: 295.0, p: 67000.0}
  shock: {mach: 1.4, position: 0.1, axis: x, direction: positive}
  regions:
    - {shape: box, lower: [0.0, 0.0], upper: [3.0, 0.0127],
       state: {T: 295.0, p: 67000.0, bins: [{alpha: 0.235}, {alpha: 0.235}]}}
output:
  dir: output/dust_layer_2d_case1
  dt: 5.0e-4
  lifting: {layer_top: 0.0127}
