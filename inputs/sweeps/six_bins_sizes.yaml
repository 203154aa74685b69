# Sweep of inputs/shock_cloud_1d_six_bins.yaml (Mach 1.4 shock through five
# rock bins and coal): the size of the 81.6 um rock bin (bin 4), zipped with
# its label, at two resolutions. Collects the bin velocities at 100 and
# 200 us from history.csv and the cloud's leading edge (bin 1, the 1.7 um
# rock, and bin 4) at 200 us. Six runs of a second or two each:
#   tools/sweep run inputs/shock_cloud_1d_six_bins.yaml inputs/sweeps/six_bins_sizes.yaml \
#     --out sweeps/six_bins_sizes -j 2
# summary.png: bin 4's velocity at 200 us against its diameter, one line per mesh.
base_overrides:
  - mesh.block_cells=[50]
  - output.dt=5.0e-5
  - output.history_every=2
zip:
  granular.bins[3].diameter: [40.0e-6, 81.633e-6, 160.0e-6]
  granular.bins[3].name: [rock_40um, rock_81.633um, rock_160um]
product:
  mesh.cells: [[150], [300]]
collect:
  u4_100us: {history: {column: bin4.u_mean, at: 1.0e-4}}
  u4_200us: {history: {column: bin4.u_mean, at: 2.0e-4}}
  u1_200us: {history: {column: bin1.u_mean, at: 2.0e-4}}
  u5_200us: {history: {column: bin5.u_mean, at: 2.0e-4}}
  u6_coal_200us: {history: {column: bin6.u_mean, at: 2.0e-4}}
  front1_200us: {front: {field: bin1.alpha, threshold: 1.0e-9, at: 2.0e-4}}
  front4_200us: {front: {field: bin4.alpha, threshold: 1.0e-9, at: 2.0e-4}}
  x4_max_200us: {history: {column: bin4.x_max, at: 2.0e-4}}
plot:
  x: "granular.bins[3].diameter"
  y: u4_200us
name: "d4-{granular.bins[3].diameter}_n{mesh.cells}"
