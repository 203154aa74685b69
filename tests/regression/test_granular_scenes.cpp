// Regression tests of the 1D granular scenes of thesis section 5.2 (decks in
// inputs/), run in-process at reduced resolution: what the text reports about
// each scene, as assertions that can fail.
//
// Time: "t = 200 us" is simulation time from the start of the deck, the shock
// starting at x = 1 cm and the cloud at 1.5-1.9 cm (it reaches the cloud at
// about 10 us). That is how the text counts: its Fig. 5.3 frame at 17 us shows
// the shock still inside the cloud, and Fig. 5.7's 150 / 30 m/s are read at
// 200 us on the same clock.
//
// Resolution: dilute clouds 300 cells (dx = 0.5 mm, 8 cells across the
// 4 mm cloud; the decks use 1500), dense curtain 200 cells (dx = 1 mm, 20
// cells across the curtain; the deck uses 1000). The bin mean velocities
// change by < 0.2 m/s between these and the deck resolutions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "grainshock/core/config.hpp"
#include "grainshock/core/deck.hpp"
#include "grainshock/diagnostics/run_diagnostics.hpp"
#include "grainshock/driver/simulation.hpp"
#include "grainshock/io/snapshot.hpp"
#include "tests/support/run_helpers.hpp"

namespace gs = grainshock;

namespace {

using Row = std::map<std::string, double>;

Row history(gs::Simulation& sim) {
  const gs::HistoryRow h = gs::history_row(sim, sim.config().output.edge_alpha);
  Row r;
  for (size_t c = 0; c < h.names.size(); ++c) r[h.names[c]] = h.values[c];
  r["time"] = sim.time();
  return r;
}

double at(const Row& r, const std::string& key) {
  const auto it = r.find(key);
  if (it == r.end()) {
    ADD_FAILURE() << "history has no column " << key;
    return std::nan("");
  }
  return it->second;
}

std::string bin(int l, const char* what) { return "bin" + std::to_string(l) + "." + what; }

// One line of the measured values (bin mean velocities and cloud edges) for the log.
void print_bins(const char* scene, const Row& r, int nbins) {
  std::printf("%s t=%.0f us:", scene, at(r, "time") * 1e6);
  for (int l = 1; l <= nbins; ++l)
    std::printf(" bin%d u=%.2f x=[%.5f,%.5f]", l, at(r, bin(l, "u_mean")), at(r, bin(l, "x_min")), at(r, bin(l, "x_max")));
  std::printf("\n");
}

// First non-physical value of a snapshot ("" when none): every field finite,
// gas rho, p, T > 0, each bin's alpha >= 0, Theta >= 0, T > 0, total solids
// fraction < 1.
std::string nonphysical(const gs::Snapshot& s) {
  for (size_t f = 0; f < s.names.size(); ++f) {
    const std::string& n = s.names[f];
    const bool positive = n == "gas.rho" || n == "gas.p" || n == "gas.T" ||
                          (n.rfind("bin", 0) == 0 && n.size() > 2 && n.compare(n.size() - 2, 2, ".T") == 0);
    const bool nonnegative = (n.size() > 6 && n.compare(n.size() - 6, 6, ".alpha") == 0) ||
                             (n.size() > 6 && n.compare(n.size() - 6, 6, ".theta") == 0);
    const bool below_one = n == "solid.alpha_total";
    for (size_t o = 0; o < s.values[f].size(); ++o) {
      const double v = s.values[f][o];
      if (!std::isfinite(v) || (positive && !(v > 0)) || (nonnegative && !(v >= 0)) || (below_one && !(v < 1))) {
        std::ostringstream m;
        m << n << " = " << v << " at x = " << gs::testing::snapshot_center(s, o, 0) << " (step " << s.step
          << ", t = " << s.time << ")";
        return m.str();
      }
    }
  }
  return "";
}

// Gas velocity of the left-most cell; at t = 0 the post-shock state of the
// initial shock (196.8 m/s for Mach 1.4 into 295 K air).
double left_gas_velocity(gs::Simulation& sim) {
  const gs::Snapshot s = gs::take_snapshot(sim);
  const int f = gs::testing::field_index(s, "gas.u");
  size_t first = 0;
  for (size_t o = 1; o < s.values[f].size(); ++o)
    if (gs::testing::snapshot_center(s, o, 0) < gs::testing::snapshot_center(s, first, 0)) first = o;
  return s.values[f][first];
}

// A scene at reduced resolution. advance() steps to t and checks every step:
// stable_dt() throws on a non-physical cell, and here each step's history
// row (totals, bin masses and mean velocities) must be finite and the
// snapshot must pass nonphysical(); the first failure is kept.
class Scene {
 public:
  Scene(const std::string& deck, std::vector<std::string> overrides) {
    gs::Deck d = gs::Deck::load(std::string(GRAINSHOCK_SOURCE_DIR) + "/inputs/" + deck, overrides);
    sim_ = std::make_unique<gs::Simulation>(gs::make_run_config(d));
    nbins_ = sim_->layout().nbins;
    initial_ = history(*sim_);
    u_gas0_ = left_gas_velocity(*sim_);
  }

  Row advance(double t) {
    gs::testing::run_to(*sim_, t, [&](gs::Simulation& s) {
      if (!first_problem_.empty()) return;
      const Row r = history(s);
      for (const auto& kv : r) {
        const bool edge = kv.first.find(".x_m") != std::string::npos;  // NaN where a bin is nowhere above the edge
        if (!edge && !std::isfinite(kv.second)) {
          first_problem_ = "history " + kv.first + " not finite at step " + std::to_string(s.step());
          return;
        }
      }
      first_problem_ = nonphysical(gs::take_snapshot(s));
    });
    return history(*sim_);
  }

  gs::Simulation& sim() { return *sim_; }
  int nbins() const { return nbins_; }
  const Row& initial() const { return initial_; }
  // Post-shock gas velocity (the initial state at x_lower).
  double post_shock_gas_velocity() const { return u_gas0_; }
  const std::string& first_problem() const { return first_problem_; }

  // The final state is physical, no bad step was seen, and no bin mass left
  // or was created (no particles reach an open boundary in these scenes).
  void expect_physical_and_mass_conserved(const Row& now) const {
    EXPECT_EQ(first_problem_, "") << "first non-physical step";
    EXPECT_EQ(nonphysical(gs::take_snapshot(*sim_)), "") << "final snapshot";
    for (int l = 1; l <= nbins_; ++l)
      EXPECT_NEAR(at(now, bin(l, "mass")), at(initial_, bin(l, "mass")), 1e-9 * at(initial_, bin(l, "mass")))
          << "bin " << l << " mass";
  }

 private:
  std::unique_ptr<gs::Simulation> sim_;
  int nbins_ = 0;
  Row initial_;
  double u_gas0_ = 0;
  std::string first_problem_;
};

const std::vector<std::string> kDiluteReduced = {"mesh.cells=[300]", "mesh.block_cells=[50]"};
const std::vector<std::string> kDenseReduced = {"mesh.cells=[200]", "mesh.block_cells=[50]"};

// Gap between two clouds along x: x_min of the faster minus x_max of the
// slower (cloud edges at the deck's output.edge_alpha); > 0 once apart.
double gap(const Row& r, int fast, int slow) { return at(r, bin(fast, "x_min")) - at(r, bin(slow, "x_max")); }

struct TwoBinRun {
  Row t100, t200;
  double u_gas = 0;
};

// Case I: bin 1 = 80 um, bin 2 = 10 um, both 1300 kg/m^3.
const TwoBinRun& case1_run() {
  static const TwoBinRun run = [] {
    Scene scene("shock_cloud_1d_case1.yaml", kDiluteReduced);
    TwoBinRun r;
    r.t100 = scene.advance(1.0e-4);
    r.t200 = scene.advance(2.0e-4);
    r.u_gas = scene.post_shock_gas_velocity();
    print_bins("case I", r.t100, 2);
    print_bins("case I", r.t200, 2);
    scene.expect_physical_and_mass_conserved(r.t200);
    return r;
  }();
  return run;
}

}  // namespace

// Fig. 5.3 / 5.7: the 10 um bin is accelerated faster than the 80 um bin;
// the clouds are apart by 100 us and completely separated at 200 us.
TEST(GranularScenes, CaseISizeSegregation) {
  const TwoBinRun& r = case1_run();
  for (const Row* row : {&r.t100, &r.t200}) {
    const double u80 = at(*row, "bin1.u_mean"), u10 = at(*row, "bin2.u_mean");
    EXPECT_GT(u80, 0.0);
    // The text: 150 vs 30 m/s at 200 us, a factor 5; here 5.9 (and 8.6 at 100 us).
    EXPECT_GT(u10, 3.0 * u80) << "10 um bin not clearly faster than the 80 um bin";
    EXPECT_LT(u10, r.u_gas) << "particles faster than the post-shock gas";
  }
  // 300 cells: gap 1.5 mm at 100 us, 13.5 mm at 200 us.
  EXPECT_GT(gap(r.t100, 2, 1), 0.0) << "at 100 us the separation should already be apparent";
  EXPECT_GT(gap(r.t200, 2, 1), 5.0e-3) << "at 200 us the clouds should be completely separated";
  EXPECT_NEAR(r.u_gas, 196.8, 1.0);
}

// Fig. 5.7 / section 5.2.5.1: at 200 us the 10 um bin moves at ~150 m/s and
// the 80 um bin at ~30 m/s. The text's numbers are round numbers read off a
// plot: tolerance +-10 m/s on 150 (two significant figures, 5 % of the
// plot's 0-200 m/s scale) and +-5 m/s on 30 (rounded to tens). Measured:
// 157.8 and 26.7 m/s at 300 cells and at 1500 cells alike.
TEST(GranularScenes, CaseIVelocitiesAt200usMatchFig57) {
  const TwoBinRun& r = case1_run();
  EXPECT_NEAR(at(r.t200, "bin2.u_mean"), 150.0, 10.0) << "10 um bin";
  EXPECT_NEAR(at(r.t200, "bin1.u_mean"), 30.0, 5.0) << "80 um bin";
}

// Fig. 5.4: same size, 1300 vs 2700 kg/m^3: the lighter bin is faster, and
// the clouds separate more slowly than by size (case I).
TEST(GranularScenes, CaseIIDensitySegregationSlowerThanCaseI) {
  Scene scene("shock_cloud_1d_case2.yaml", kDiluteReduced);  // bin 1 = 1300, bin 2 = 2700 kg/m^3
  const Row t100 = scene.advance(1.0e-4);
  const Row t200 = scene.advance(2.0e-4);
  scene.expect_physical_and_mass_conserved(t200);
  print_bins("case II", t100, 2);
  print_bins("case II", t200, 2);
  for (const Row* row : {&t100, &t200}) {
    // 300 cells: 112.3 vs 77.1 at 100 us, 155.0 vs 120.4 m/s at 200 us.
    EXPECT_GT(at(*row, "bin1.u_mean"), 1.15 * at(*row, "bin2.u_mean")) << "1300 kg/m^3 bin not faster";
    EXPECT_GT(at(*row, "bin2.u_mean"), 0.0);
  }
  const TwoBinRun& c1 = case1_run();
  // At 100 us case I is apart (gap 1.5 mm) while case II still overlaps (-2.0 mm).
  EXPECT_LT(gap(t100, 1, 2), 0.0) << "case II clouds should still overlap at 100 us";
  EXPECT_GT(gap(c1.t100, 2, 1), gap(t100, 1, 2));
  // At 200 us: case I 13.5 mm apart, case II 1.0 mm.
  EXPECT_LT(gap(t200, 1, 2), gap(c1.t200, 2, 1) - 5.0e-3) << "case II should separate more slowly than case I";
  // The relative velocity of the clouds is smaller than in case I (34.5 vs 131.0 m/s).
  EXPECT_LT(at(t200, "bin1.u_mean") - at(t200, "bin2.u_mean"),
            0.5 * (at(c1.t200, "bin2.u_mean") - at(c1.t200, "bin1.u_mean")));
}

// Fig. 5.5 / Table 5.3: at 200 us the bin velocities are ordered by inertia:
// 1.7 um rock fastest (near the gas velocity) and apart from all other
// bins, then the 10 um coal, then the 8.9, 26, 82 and 171 um rock.
TEST(GranularScenes, SixBinsOrderedByInertia) {
  // bins 1-5: rock 1.685, 8.931, 26.201, 81.633, 171.239 um; bin 6: coal 10 um.
  Scene scene("shock_cloud_1d_six_bins.yaml", kDiluteReduced);
  const Row r = scene.advance(2.0e-4);
  scene.expect_physical_and_mass_conserved(r);
  print_bins("six bins", r, 6);
  const double u_gas = scene.post_shock_gas_velocity();
  auto u = [&](int l) { return at(r, bin(l, "u_mean")); };
  // 300 cells: 195.6, coal 157.2, 130.6, 51.0, 13.8, 6.9 m/s (gas 196.8).
  EXPECT_GT(u(1), 0.95 * u_gas) << "1.7 um rock should approach the gas velocity";
  EXPECT_LT(u(1), 1.01 * u_gas);
  EXPECT_GT(u(1), u(6) + 5.0) << "1.7 um rock faster than coal";
  EXPECT_GT(u(6), u(2) + 5.0) << "coal faster than 8.9 um rock";
  EXPECT_GT(u(2), u(3) + 5.0);
  EXPECT_GT(u(3), u(4) + 5.0);
  EXPECT_GT(u(4), u(5) + 2.0) << "171 um rock slowest";
  EXPECT_GT(u(5), 0.0);
  // Completely separated (edges at alpha = 1e-9, the deck's and Fig. 5.5's):
  // 1.7 um x_min 45.3 mm vs the others' largest x_max 40.8 mm (coal).
  EXPECT_DOUBLE_EQ(scene.sim().config().output.edge_alpha, 1e-9);
  double others_max = -1e300;
  for (int l = 2; l <= 6; ++l) others_max = std::max(others_max, at(r, bin(l, "x_max")));
  EXPECT_GT(at(r, "bin1.x_min"), others_max + 1.0e-3) << "1.7 um rock not apart from the other bins";
}

namespace {

// Dense-curtain profile split into the dense core (solid.alpha_total > 0.1)
// and the dilute tail upstream of it (x below the core, 1e-6 < alpha_total
// <= 0.1): each bin's mass-weighted (here alpha-weighted: one density per
// bin) velocity in each part.
struct CurtainParts {
  std::vector<double> core_u, tail_u;
  double max_alpha_total = 0;
};

CurtainParts curtain_parts(gs::Simulation& sim) {
  const gs::Snapshot s = gs::take_snapshot(sim);
  const int nb = sim.layout().nbins;
  const int ft = gs::testing::field_index(s, "solid.alpha_total");
  const size_t n = s.values[ft].size();
  double core_lo = 1e300;
  CurtainParts p;
  for (size_t o = 0; o < n; ++o) {
    p.max_alpha_total = std::max(p.max_alpha_total, s.values[ft][o]);
    if (s.values[ft][o] > 0.1) core_lo = std::min(core_lo, gs::testing::snapshot_center(s, o, 0));
  }
  for (int l = 1; l <= nb; ++l) {
    const int fa = gs::testing::field_index(s, bin(l, "alpha"));
    const int fu = gs::testing::field_index(s, bin(l, "u"));
    double cw = 0, cu = 0, tw = 0, tu = 0;
    for (size_t o = 0; o < n; ++o) {
      const double a = s.values[fa][o], at_ = s.values[ft][o];
      if (at_ > 0.1) {
        cw += a;
        cu += a * s.values[fu][o];
      } else if (at_ > 1e-6 && gs::testing::snapshot_center(s, o, 0) < core_lo) {
        tw += a;
        tu += a * s.values[fu][o];
      }
    }
    p.core_u.push_back(cw > 0 ? cu / cw : std::nan(""));
    p.tail_u.push_back(tw > 0 ? tu / tw : std::nan(""));
  }
  return p;
}

double relative_spread(const std::vector<double>& v) {
  const auto mm = std::minmax_element(v.begin(), v.end());
  return (*mm.second - *mm.first) / (0.5 * (*mm.second + *mm.first));
}

}  // namespace

// Fig. 5.6 / section 5.2.4: the 100 atm driver compacts the alpha = 0.4
// curtain and drives it right; the bins do not segregate, moving together
// (coal slightly faster) except at the dilute tail, where each follows its
// own drag and the tail separates by size.
TEST(GranularScenes, DenseCurtainBinsMoveTogetherExceptTail) {
  Scene scene("dense_curtain_1d.yaml", kDenseReduced);  // bin 1 coal 10 um, bins 2-3 rock 50, 120 um
  const Row r200 = scene.advance(2.0e-4);
  const CurtainParts p200 = curtain_parts(scene.sim());
  const Row r400 = scene.advance(4.0e-4);
  const CurtainParts p400 = curtain_parts(scene.sim());
  scene.expect_physical_and_mass_conserved(r400);
  print_bins("dense curtain", r200, 3);
  print_bins("dense curtain", r400, 3);
  for (const CurtainParts* p : {&p200, &p400})
    std::printf("dense curtain: max alpha_total %.3f, core u %.1f %.1f %.1f, tail u %.1f %.1f %.1f\n",
                p->max_alpha_total, p->core_u[0], p->core_u[1], p->core_u[2], p->tail_u[0], p->tail_u[1],
                p->tail_u[2]);

  // Compaction: 0.4 -> 0.76 at 200 us (the mixture's packing limit is near 0.78).
  EXPECT_GT(p200.max_alpha_total, 0.6) << "the curtain should be compacted";

  for (const Row* r : {&r200, &r400}) {
    const std::vector<double> u = {at(*r, "bin1.u_mean"), at(*r, "bin2.u_mean"), at(*r, "bin3.u_mean")};
    // Whole-bin mean velocities within 10 % of each other (200 cells: 4.3 %
    // at 200 us, 5.2 % at 400 us: 154.8, 149.5, 147.1 m/s), where in dilute
    // case I a 10 um and an 80 um bin differ by a factor 6.
    EXPECT_GT(u[2], 50.0) << "the curtain should be driven to the right";
    EXPECT_LT(relative_spread(u), 0.10) << "bins should move together";
    EXPECT_GT(u[0], u[1]) << "coal slightly faster than rock";
    EXPECT_GT(u[0], u[2]) << "coal slightly faster than rock";
  }
  for (const CurtainParts* p : {&p200, &p400}) {
    // Dense core: bin velocities within 5 % (200 cells: 3.6 % at 200 us,
    // 2.8 % at 400 us). Tail: apart by more than 10 % and 3 times the core
    // spread (200 cells: 24 % and 25 %).
    EXPECT_LT(relative_spread(p->core_u), 0.05) << "core bins should move together";
    EXPECT_GT(relative_spread(p->tail_u), 0.10) << "tail bins should not travel as a group";
    EXPECT_GT(relative_spread(p->tail_u), 3.0 * relative_spread(p->core_u));
    EXPECT_GT(p->tail_u[0], p->tail_u[2]) << "in the tail the coal follows the gas faster than 120 um rock";
  }
  // The tail separates by size: upstream edges (alpha = 1e-9) of coal, 50 um
  // and 120 um rock at 83.5, 72.5 and 66.5 mm at 400 us (200 cells).
  EXPECT_GT(at(r400, "bin1.x_min"), at(r400, "bin2.x_min") + 2.0e-3);
  EXPECT_GT(at(r400, "bin2.x_min"), at(r400, "bin3.x_min") + 2.0e-3);
}

// Packed-bed stability with the dense-packing terms (PHYSICS.md asks for a
// case): the HO16 dense tube (inputs/dense_tube_ho16.yaml) at 600 cells to
// 10 us. The driver gas compacts the alpha 0.4 bed against its packing limit
// (0.65). With F the bed stays below it (max alpha 0.641) and the run gets
// there in ~700 steps; without F the compaction front overshoots past the
// limit (0.70-0.74), the bin velocity rings at +-300 m/s and the step
// collapses to 1e-17 s within 1.4 us (G off) or 2.3 us (G on) at 1200 cells,
// and within 10 us at 600. At 300 cells F off with G off still gets through
// (alpha 0.6405): G without F is the more fragile combination. At 1200
// cells the full 100 us run with F takes 23 000 steps.
TEST(GranularScenes, DenseTubeStaysBelowPackingOnlyWithTheDensePackingFlux) {
  auto run = [](bool F, bool G, double& alpha_max_seen) {
    gs::Deck deck = gs::Deck::load(std::string(GRAINSHOCK_SOURCE_DIR) + "/inputs/dense_tube_ho16.yaml",
                                   {"mesh.cells=[600]", "problem.t_end=1.0e-5",
                                    std::string("granular.dense_packing.dissipation=") + (F ? "true" : "false"),
                                    std::string("granular.dense_packing.modification=") + (G ? "true" : "false")});
    gs::Simulation sim(gs::make_run_config(deck));
    alpha_max_seen = 0;
    try {
      while (sim.time() < 1.0e-5 * (1 - 1e-12) && sim.step() < 3000) {
        sim.advance_with_retry(std::min(sim.stable_dt(), 1.0e-5 - sim.time()));
        const auto s = gs::take_snapshot(sim);
        const auto& a = gs::testing::field_values(s, "bin1.alpha");
        alpha_max_seen = std::max(alpha_max_seen, *std::max_element(a.begin(), a.end()));
      }
    } catch (const std::exception&) {
      return -1.0;  // stopped non-physical
    }
    return sim.time();
  };
  double a_on = 0, a_off = 0, a_off_g = 0;
  const double t_on = run(true, true, a_on), t_off = run(false, false, a_off), t_off_g = run(false, true, a_off_g);
  std::printf("dense tube to 10 us: F on: t %.3e, max alpha %.4f; F off: t %.3e, max alpha %.4f; F off G on: t %.3e, "
              "max alpha %.4f\n",
              t_on, a_on, t_off, a_off, t_off_g, a_off_g);
  EXPECT_GE(t_on, 1.0e-5 * (1 - 1e-12));
  EXPECT_LT(a_on, 0.65);
  EXPECT_GT(a_on, 0.55);  // the bed really was compacted towards packing
  for (const auto& [t, a] : {std::pair{t_off, a_off}, std::pair{t_off_g, a_off_g}}) {
    EXPECT_LT(t, 1.0e-5 * 0.9);  // stalled or stopped
    EXPECT_GT(a, 0.65);          // past the packing limit
  }
}
