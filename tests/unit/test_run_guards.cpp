// The pure guards around a run: Kokkos arguments, the stall detector, the
// admissibility check and the memory estimate (issue: hardening).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "grainshock/core/deck.hpp"
#include "grainshock/core/kokkos_arguments.hpp"
#include "grainshock/driver/memory_estimate.hpp"
#include "grainshock/driver/simulation.hpp"
#include "grainshock/driver/stall_detector.hpp"
#include "grainshock/numerics/admissibility.hpp"

namespace gs = grainshock;

TEST(KokkosArguments, ThreadCountsOutsideKokkosTableAreRefused) {
  EXPECT_EQ(gs::check_kokkos_arguments({"--kokkos-threads=2"}, nullptr), "");
  EXPECT_EQ(gs::check_kokkos_arguments({"--kokkos-threads=512", "--kokkos-disable-warnings"}, "4,2"), "");
  for (const char* bad : {"--kokkos-threads=600", "--kokkos-threads=0", "--kokkos-threads=abc", "--kokkos-threads=",
                          "--kokkos-threads", "--kokkos-threads=2x", "--kokkos-threads=99999999999999999999"})
    EXPECT_NE(gs::check_kokkos_arguments({bad}, nullptr).find("expected --kokkos-threads=N with N an integer"),
              std::string::npos)
        << bad;
  EXPECT_NE(gs::check_kokkos_arguments({"--kokkos-thread=2"}, nullptr).find("unknown Kokkos argument"),
            std::string::npos);
  for (const char* bad : {"1000", "abc", "0", "-1", "600,2"})
    EXPECT_NE(gs::check_kokkos_arguments({}, bad).find("environment OMP_NUM_THREADS='"), std::string::npos) << bad;
  EXPECT_EQ(gs::check_kokkos_arguments({}, ""), "");
}

TEST(StallDetector, NoProgressStopsAtOnce) {
  gs::StallDetector s;
  EXPECT_NE(s.observe(1e6, 1e6, 1e-12, 1e12).find("does not advance t"), std::string::npos);
}

TEST(StallDetector, ManyTinyStepsStopOnlyAfterPatience) {
  gs::StallDetector s;
  double t = 0;
  const double dt = 1e-10, t_end = 1.0;  // 1e10 steps to go
  for (long n = 1; n < gs::StallDetector::kPatience; ++n, t += dt) ASSERT_EQ(s.observe(t, t + dt, dt, t_end), "") << n;
  EXPECT_NE(s.observe(t, t + dt, dt, t_end).find("the run has stalled"), std::string::npos);
}

TEST(StallDetector, AnOrdinaryRunNeverStalls) {
  gs::StallDetector s;
  double t = 0;
  // One slow stretch shorter than the patience, then normal steps.
  for (int n = 0; n < 900; ++n, t += 1e-12) ASSERT_EQ(s.observe(t, t + 1e-12, 1e-12, 1.0), "");
  for (int n = 0; n < 5000; ++n, t += 1e-4) ASSERT_EQ(s.observe(t, t + 1e-4, 1e-4, 1.0), "");
}

namespace {

// One cell of W and C on the host, filled with an admissible two-bin state.
struct OneCell {
  gs::VariableLayout v{2, 2};
  Kokkos::View<double*****, Kokkos::LayoutRight, Kokkos::HostSpace> W{"W", 1, 20, 1, 1, 1}, C{"C", 1, 8, 1, 1, 1};
  OneCell() {
    W(0, v.prim_density(), 0, 0, 0) = 1.2;
    W(0, v.prim_pressure(), 0, 0, 0) = 1e5;
    for (int l = 0; l < 2; ++l) {
      W(0, v.prim_alpha(l), 0, 0, 0) = 0.1;
      W(0, v.prim_theta(l), 0, 0, 0) = 1.0;
      W(0, v.prim_temperature(l), 0, 0, 0) = 300;
    }
    C(0, v.closure_compaction_speed(), 0, 0, 0) = 50;
  }
  gs::Violation check(int& bin) const { return gs::first_violation(W, C, v, 0, 0, 0, 0, bin); }
};

}  // namespace

TEST(Admissibility, EveryQuantityTheRetryReliesOnIsChecked) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  int bin = 0;
  EXPECT_EQ(OneCell().check(bin), gs::Violation::None);
  struct Case {
    int component;
    bool closure;
    double value;
    gs::Violation expected;
    int bin;
  };
  const gs::VariableLayout v{2, 2};
  const Case cases[] = {
      {v.prim_density(), false, -1.0, gs::Violation::GasDensityOrPressure, -1},
      {v.prim_pressure(), false, nan, gs::Violation::GasDensityOrPressure, -1},
      {v.prim_velocity(1), false, inf, gs::Violation::GasVelocity, -1},
      {v.prim_alpha(1), false, -1e-3, gs::Violation::BinVolumeFraction, 1},
      {v.prim_alpha(0), false, 0.95, gs::Violation::SolidsFraction, -1},
      // A NaN bin velocity used to pass (the rate comparison was false for NaN).
      {v.prim_bin_velocity(1, 0), false, nan, gs::Violation::BinVelocity, 1},
      {v.prim_theta(0), false, nan, gs::Violation::BinTheta, 0},
      {v.prim_theta(1), false, -1.0, gs::Violation::BinTheta, 1},
      {v.prim_temperature(1), false, 0.0, gs::Violation::BinTemperature, 1},
      {v.closure_compaction_speed(), true, nan, gs::Violation::CompactionSpeed, -1},
  };
  for (const Case& c : cases) {
    OneCell cell;
    (c.closure ? cell.C : cell.W)(0, c.component, 0, 0, 0) = c.value;
    EXPECT_EQ(cell.check(bin), c.expected) << "component " << c.component << " = " << c.value;
    EXPECT_EQ(bin, c.bin) << "component " << c.component;
  }
  // An absent bin carries no velocity, Theta or temperature of its own.
  OneCell empty;
  empty.W(0, v.prim_alpha(1), 0, 0, 0) = 0.0;
  empty.W(0, v.prim_bin_velocity(1, 0), 0, 0, 0) = nan;
  EXPECT_EQ(empty.check(bin), gs::Violation::None);
}

namespace {

gs::RunConfig config_of(const std::string& yaml) {
  gs::Deck deck = gs::Deck::from_string(yaml, "deck.yaml");
  return gs::make_run_config(deck);
}

const char* kGas2d =
    "problem: {t_end: 0.1}\n"
    "mesh: {dim: 2, cells: [32, 16], block_cells: [16, 8], lower: [0, 0], upper: [1, 0.5]}\n"
    "initial: {state: {rho: 1.0, p: 1.0}}\n";

const char* kTwoBins1d =
    "problem: {t_end: 0.1}\n"
    "mesh: {dim: 1, cells: [40], block_cells: [10], lower: [0], upper: [1]}\n"
    "granular: {bins: [{diameter: 1e-5, density: 1300}, {diameter: 8e-5, density: 1300}]}\n"
    "initial: {state: {T: 300, p: 1e5, bins: [{alpha: 0.01}, {alpha: 0.01}]}}\n";

}  // namespace

TEST(MemoryEstimate, FieldBytesMatchWhatTheSolverAllocates) {
  for (const auto& [yaml, rk4] : {std::pair<const char*, bool>{kGas2d, false}, {kGas2d, true}, {kTwoBins1d, false}}) {
    std::string deck = yaml;
    if (rk4) deck += "numerics: {integrator: rk4}\n";
    const gs::RunConfig cfg = config_of(deck);
    const gs::MemoryEstimate e = gs::estimate_memory(cfg);
    gs::Simulation sim(cfg);
    // The retry copy of granular runs is allocated on the first step.
    if (cfg.granular.bins.n > 0) sim.advance_with_retry(sim.stable_dt());
    const long long retry = cfg.granular.bins.n > 0 ? sim.layout().num_conserved() * e.cells_with_ghosts : 0;
    EXPECT_DOUBLE_EQ(e.field_bytes, 8.0 * (sim.fields().allocated_doubles() + retry)) << deck;
  }
}

TEST(MemoryEstimate, AShortfallNamesTheFiguresAndTheOverride) {
  gs::MemoryEstimate need;
  need.host_bytes = 3e12;
  need.field_bytes_per_cell = 240;
  need.cells_with_ghosts = 12500000000LL;
  const std::string m = gs::memory_shortfall(need, 2.0e10, "MemAvailable in /proc/meminfo");
  EXPECT_NE(m.find("needs about 3.0 TB"), std::string::npos) << m;
  EXPECT_NE(m.find("but 20.0 GB is available"), std::string::npos) << m;
  EXPECT_NE(m.find("--ignore-memory-limit"), std::string::npos) << m;
  EXPECT_EQ(gs::memory_shortfall(need, 4e12, "x"), "");
  EXPECT_GT(gs::available_host_memory(), 0.0);
}

TEST(MemoryEstimate, DeviceCheckAppliesOnlyWhereFieldsLiveOnADevice) {
  gs::MemoryEstimate need;
  need.field_bytes = 1e15;
  const bool fields_on_host =
      std::is_same<Kokkos::DefaultExecutionSpace::memory_space, Kokkos::HostSpace>::value;
  if (fields_on_host) {
    EXPECT_EQ(gs::available_device_memory(), -1.0);
    EXPECT_EQ(gs::device_memory_shortfall(need, 1e9), "");
  } else {
    EXPECT_GT(gs::available_device_memory(), 0.0);
    EXPECT_NE(gs::device_memory_shortfall(need, 1e9).find("of device memory"), std::string::npos);
  }
}
