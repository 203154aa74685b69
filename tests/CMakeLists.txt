# Tiers (ctest labels): unit (pure functions, < 1 s each), verification
# (solver runs against exact solutions), system (the installed binary end to
# end: decks, output files, tools), slow (minutes; still run by CI).
include(GoogleTest)

add_library(grainshock_test_main STATIC support/test_main.cpp)
target_link_libraries(grainshock_test_main PUBLIC grainshock_lib GTest::gtest)
target_include_directories(grainshock_test_main PUBLIC ${PROJECT_SOURCE_DIR})

function(grainshock_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE grainshock_test_main)
  target_compile_definitions(${name} PRIVATE
    GRAINSHOCK_BINARY="$<TARGET_FILE:grainshock>"
    GRAINSHOCK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # A device build lists its tests when ctest runs (on the GPU machine), not
  # after linking: listing starts Kokkos, which needs the device.
  if(Kokkos_ENABLE_CUDA OR Kokkos_ENABLE_HIP)
    gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST)
  else()
    gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

file(GLOB unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
grainshock_test(unit_tests unit ${unit_sources})
file(GLOB verification_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/verification/*.cpp)
if(verification_sources)
  grainshock_test(verification_tests verification ${verification_sources})
endif()
file(GLOB regression_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regression/*.cpp)
if(regression_sources)
  grainshock_test(regression_tests slow ${regression_sources})
endif()
file(GLOB system_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/system/*.cpp)
if(system_sources)
  grainshock_test(system_tests system ${system_sources})
  add_dependencies(system_tests grainshock)
  target_include_directories(system_tests SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
  target_link_libraries(system_tests PRIVATE ${HDF5_C_LIBRARIES} MPI::MPI_C)
endif()

# The suite runs one OpenMP thread per test (scripts/run_tests.sh); the
# reductions' joins and the threaded kernels run here on two.
add_test(NAME threads.two_thread_reductions COMMAND verification_tests
         --gtest_filter=MultiphaseConservation.*:CurvilinearConservation.*:SedovBlast.Cylindrical*)
set_tests_properties(threads.two_thread_reductions PROPERTIES LABELS verification ENVIRONMENT OMP_NUM_THREADS=2)
add_test(NAME tools.lineout COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_lineout.sh)
set_tests_properties(tools.lineout PROPERTIES LABELS system)
add_test(NAME tools.xdmf_consistency COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_xdmf.sh $<TARGET_FILE:grainshock>)
set_tests_properties(tools.xdmf_consistency PROPERTIES LABELS system)
add_test(NAME tools.fit_power_law COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_fit_power_law.sh)
set_tests_properties(tools.fit_power_law PROPERTIES LABELS system)
add_test(NAME tools.plots COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_plots.sh $<TARGET_FILE:grainshock>)
set_tests_properties(tools.plots PROPERTIES LABELS system)
add_test(NAME tools.plot_lifting COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_plot_lifting.sh)
set_tests_properties(tools.plot_lifting PROPERTIES LABELS system)
add_test(NAME tools.plot_force_budget COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_plot_force_budget.sh $<TARGET_FILE:grainshock>)
set_tests_properties(tools.plot_force_budget PROPERTIES LABELS system)
add_test(NAME tools.plot_layer COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_plot_layer.sh $<TARGET_FILE:grainshock>)
set_tests_properties(tools.plot_layer PROPERTIES LABELS system)

# Hardening: a fixed-seed deck fuzzer (a few hundred mutated decks through
# --check and a short run) and fault injection on the output (kill -9, a
# full tmpfs, a file-size limit, SIGINT/SIGTERM). Longer fuzzing:
# tests/fuzz/run_long_fuzz.sh.
add_test(NAME fuzz.decks COMMAND ${PROJECT_SOURCE_DIR}/tools/gs_python ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/deck_fuzzer.py
         --binary $<TARGET_FILE:grainshock> --count 300 --seed 1)
set_tests_properties(fuzz.decks PROPERTIES LABELS system TIMEOUT 600)
add_test(NAME faults.output COMMAND ${PROJECT_SOURCE_DIR}/tools/gs_python
         ${CMAKE_CURRENT_SOURCE_DIR}/faults/fault_injection.py --binary $<TARGET_FILE:grainshock> --seed 1)
set_tests_properties(faults.output PROPERTIES LABELS system TIMEOUT 600)

# Batch sweeps (tools/sweep): locally, and as a job array on a real
# single-node Slurm that the test starts (scripts/setup_slurm.sh) and stops;
# the Slurm tier prints SKIP and passes where Slurm cannot be installed.
add_test(NAME tools.sweep COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep/test_sweep.sh $<TARGET_FILE:grainshock>)
set_tests_properties(tools.sweep PROPERTIES LABELS system TIMEOUT 300)
add_test(NAME tools.sweep_slurm COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep/test_slurm.sh $<TARGET_FILE:grainshock>)
set_tests_properties(tools.sweep_slurm PROPERTIES LABELS slurm TIMEOUT 900 SKIP_REGULAR_EXPRESSION "SKIP")

# ParaView tier: the XDMF output opened in ParaView 5.11's three XDMF readers
# by the real pvpython (offscreen under Xvfb); installs ParaView for itself
# (scripts/setup_paraview.sh) and is skipped, with the reason, where it cannot.
add_test(NAME paraview.readers COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/paraview/test_paraview.sh
         $<TARGET_FILE:grainshock> --install)
set_tests_properties(paraview.readers PROPERTIES LABELS paraview TIMEOUT 1200 RUN_SERIAL TRUE
                     SKIP_REGULAR_EXPRESSION "paraview: SKIP")

# MPI: the same decks on 1, 2 and 4 ranks (oversubscribed on small
# machines) write bitwise the same snapshots; a checkpoint restarts on
# another rank count; failures stop every rank (tests/mpi/).
add_test(NAME mpi.rank_independence COMMAND ${PROJECT_SOURCE_DIR}/tools/gs_python
         ${CMAKE_CURRENT_SOURCE_DIR}/mpi/rank_independence.py --binary $<TARGET_FILE:grainshock>
         --source ${PROJECT_SOURCE_DIR} --work ${CMAKE_CURRENT_BINARY_DIR}/mpi_runs)
set_tests_properties(mpi.rank_independence PROPERTIES LABELS mpi TIMEOUT 900)
