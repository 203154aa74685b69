add_library(grainshock_lib STATIC
  core/config.cpp
  core/deck.cpp
  core/deck_schema.cpp
  core/kokkos_arguments.cpp
  core/progress.cpp
  diagnostics/conserved_totals.cpp
  diagnostics/lifting_height.cpp
  diagnostics/run_diagnostics.cpp
  driver/banner.cpp
  driver/interrupt.cpp
  driver/memory_estimate.cpp
  driver/refinement.cpp
  driver/run_loop.cpp
  driver/force_budget.cpp
  driver/stall_detector.cpp
  driver/simulation.cpp
  driver/load_meter.cpp
  io/checkpoint.cpp
  io/hdf5_util.cpp
  io/hdf5_writer.cpp
  io/durable_file.cpp
  io/field_descriptions.cpp
  io/history_csv.cpp
  io/output_dir.cpp
  io/snapshot.cpp
  io/xdmf_writer.cpp
  mesh/block_exchange.cpp
  mesh/block_tree.cpp
  mesh/geometry.cpp
  mesh/ghost_fill.cpp
  mesh/mesh.cpp
  mesh/regrid_transfer.cpp
  parallel/communicator.cpp
  physics/bin_face_flux.cpp
  physics/mixture_cell_kernels.cpp
  physics/source_kernels.cpp
  problems/initial_conditions.cpp
  state/fields.cpp
)
target_include_directories(grainshock_lib PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_compile_definitions(grainshock_lib PUBLIC GRAINSHOCK_VERSION="${PROJECT_VERSION}")
target_include_directories(grainshock_lib SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(grainshock_lib
  PUBLIC Kokkos::kokkos yaml-cpp grainshock_flags
  PRIVATE ${HDF5_C_LIBRARIES} MPI::MPI_C)
# MPI is used through its C API only.
target_compile_definitions(grainshock_lib PRIVATE ${HDF5_DEFINITIONS} OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)

add_executable(grainshock app/main.cpp)
target_link_libraries(grainshock PRIVATE grainshock_lib CLI11::CLI11)
