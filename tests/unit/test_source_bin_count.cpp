// The source kernel compiled for a fixed bin count (GranularSources<NB>,
// what the solver launches for 1..4 bins: cell, frozen state and drag system
// sized to NB) against the run-time count (NB = 0, arrays of kMaxBins), on
// random polydisperse cells from absent bins to near packing, dilute
// (Gidaspow's Wen-Yu branch) and dense (Ergun), in 1D-3D, both Strang
// halves, and each option that changes the code path: pairwise drag, no
// heat transfer, zero granular temperature, Carnahan-Starling g0. The two
// do the same arithmetic in the same order, so they must agree to
// rounding (1e-13 of each component; measured: bit for bit for 2-4 bins,
// up to 6e-16 for one, where GCC contracts a*b+c differently).
#include <gtest/gtest.h>

#include <Kokkos_Core.hpp>
#include <cmath>
#include <random>
#include <string>

#include "grainshock/mesh/cell_policy.hpp"
#include "grainshock/physics/coupling/source_kernel.hpp"
#include "tests/support/kernel_comparison.hpp"

namespace gs = grainshock;

namespace {

using gs::testing::field;
using gs::testing::small_grid;
using gs::testing::worst_component_difference;
using gs::testing::worst_difference_of_component_scale;

gs::SourceModel source_model_of(int n) {
  gs::SourceModel model;
  model.bins.n = n;
  const double diameters[4] = {5e-6, 40e-6, 120e-6, 400e-6};
  for (int l = 0; l < n; ++l) model.bins.mat[l] = {diameters[l], 1500.0 + 400.0 * l, 0.9 - 0.05 * l, 800.0 + 50 * l};
  return model;
}

// Conserved mixture states: one bin in five absent, solids totals up to
// 0.62 (both drag branches), slips of up to 200 m/s, Theta from 0 to 50
// m^2/s^2 and a negative PTE in some cells (the transport step's error the
// integrator repairs), gas and bins at different temperatures.
// dense: every bin present and alpha_total from 0.25 to 0.62 (alpha_g below
// Gidaspow's 0.8 in every cell, so that whole chunks take the Ergun drag).
void fill_random_cells(const gs::FieldView& U, const gs::VariableLayout& vars, const gs::SourceModel& model,
                       unsigned seed, bool dense = false) {
  auto u = Kokkos::create_mirror_view(U);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const gs::gas::IdealGas eos;
  const gs::gas::SpeciesSet species = gs::gas::single_gas(eos);
  gs::testing::for_each_stored_cell(u, [&](size_t b, size_t k, size_t j, size_t i) {
    gs::MixturePrimitive w;
    w.gas.rho = 0.5 + 10 * unit(rng);
    w.gas.p = 1e5 * (0.5 + 50 * unit(rng));
    const double total = dense ? 0.25 + 0.37 * unit(rng) : 0.62 * unit(rng);
    for (int d = 0; d < vars.dim; ++d) w.gas.u[d] = 400 * (unit(rng) - 0.5);
    for (int l = 0; l < vars.nbins; ++l) {
      const bool absent = !dense && unit(rng) < 0.2;
      w.bin[l].alpha = absent ? 0.0 : total / vars.nbins * (dense ? 0.9 + 0.2 * unit(rng) : 0.5 + unit(rng));
      for (int d = 0; d < vars.dim; ++d) w.bin[l].u[d] = w.gas.u[d] + 200 * (unit(rng) - 0.5);
      w.bin[l].theta = unit(rng) < 0.1 ? 0.0 : 50 * unit(rng);
      w.bin[l].T = 300 + 600 * unit(rng);
    }
    double out[gs::kMaxConserved];
    gs::mixture_to_conserved(w, vars, model.bins, species, out);
    for (int c = 0; c < vars.num_conserved(); ++c) u(b, c, k, j, i) = out[c];
    for (int l = 0; l < vars.nbins; ++l)
      if (unit(rng) < 0.05) u(b, vars.bin_pte(l), k, j, i) = -1e-3 * u(b, vars.bin_density(l), k, j, i);
  });
  Kokkos::deep_copy(U, u);
}

template <int NB>
void run_sources(const gs::FieldView& U, const gs::BlockGrid& g, const gs::VariableLayout& vars,
                 const gs::SourceModel& model, double dt, bool pte_first) {
  const gs::gas::IdealGas eos;
  Kokkos::parallel_for("test::sources", gs::interior_cells(g),
                       gs::GranularSources<NB>{U, vars, eos, gs::gas::single_gas(eos), model, dt, pte_first});
  Kokkos::fence();
}

// As the solver launches it on the host: the coefficients of 8 cells on the
// vector lanes (libmvec's pow there), the integration cell by cell.
template <int NB>
void run_sources_in_chunks(const gs::FieldView& U, const gs::CellRange& r, const gs::VariableLayout& vars,
                           const gs::SourceModel& model, double dt, bool pte_first) {
  const gs::gas::IdealGas eos;
  gs::parallel_for_row_chunks("test::sources_in_chunks", r,
                              gs::GranularSources<NB>{U, vars, eos, gs::gas::single_gas(eos), model, dt, pte_first});
  Kokkos::fence();
}

struct Options {
  const char* name;
  void (*apply)(gs::SourceModel&);
};

const Options kOptions[] = {
    {"default", [](gs::SourceModel&) {}},
    {"pairwise drag", [](gs::SourceModel& m) { m.switches.drag_scheme = gs::coupling::DragScheme::PairwiseSequential; }},
    {"no heat transfer", [](gs::SourceModel& m) { m.switches.heat_transfer = false; }},
    {"no gas-bin drag", [](gs::SourceModel& m) { m.switches.drag = false; }},
    {"no bin-bin drag", [](gs::SourceModel& m) { m.switches.bin_drag = false; }},
    {"zero granular temperature", [](gs::SourceModel& m) { m.switches.pte = false; }},
    {"Carnahan-Starling", [](gs::SourceModel& m) { m.switches.rdf = gs::granular::RdfModel::CarnahanStarling; }},
};

template <int NB>
void compare_bin_count(const bool dense = false) {
  for (int dim = 1; dim <= 3; ++dim)
    for (const Options& opt : kOptions)
      for (const bool pte_first : {true, false}) {
        const gs::BlockGrid g = small_grid(dim);
        gs::VariableLayout vars;
        vars.dim = dim;
        vars.nbins = NB;
        gs::SourceModel model = source_model_of(NB);
        opt.apply(model);
        const int ncomp = vars.num_conserved();
        gs::FieldView fixed = field("U_fixed", g, ncomp), general = field("U_general", g, ncomp),
                      chunked = field("U_chunked", g, ncomp);
        fill_random_cells(general, vars, model, 17u * NB + dim, dense);
        Kokkos::deep_copy(fixed, general);
        Kokkos::deep_copy(chunked, general);
        const double dt = 2e-7;  // K dt / m from ~1e-3 (400 um, dilute) to ~1e2 (5 um, dense)
        run_sources<NB>(fixed, g, vars, model, dt, pte_first);
        run_sources<0>(general, g, vars, model, dt, pte_first);
        run_sources_in_chunks<NB>(chunked, gs::interior_range(g), vars, model, dt, pte_first);
        const std::string what = std::to_string(NB) + " bins, " + std::to_string(dim) + "D, " + opt.name +
                                 (dense ? ", dense" : "") +
                                 (pte_first ? ", before transport" : ", after transport");
        std::string where;
        // Dense rows: where the bin-bin drag nearly cancels a momentum the two
        // cell kernels' rounding reached 9.3e-13 of the cell's own value (3
        // bins, 3D); there against each component's scale, as the chunks.
        const double worst = dense ? worst_difference_of_component_scale(fixed, general, ncomp, gs::interior_range(g), where)
                                   : worst_component_difference(fixed, general, ncomp, gs::interior_range(g), where);
        EXPECT_LE(worst, 1e-13) << what << ": " << where;
        // The chunks' lanes: libmvec's pow and expm1 within a few ulp of
        // libm's, and the vectoriser's own contraction of a*b + c, so each
        // cell's rounding differs; against each component's scale (a gas
        // momentum that the drag nearly cancels would show the rounding of
        // its terms relative to a value far below them: measured up to
        // 6.8e-13 of the cell's own value, 3 bins in 3D, and up to 2.1e-15
        // of the component's scale).
        const double worst_chunked =
            worst_difference_of_component_scale(chunked, general, ncomp, gs::interior_range(g), where);
        EXPECT_LE(worst_chunked, 1e-13) << what << ", in chunks: " << where;
      }
}

TEST(SourceBinCount, OneBinMatchesRunTimeCount) { compare_bin_count<1>(); }
TEST(SourceBinCount, TwoBinsMatchRunTimeCount) { compare_bin_count<2>(); }
TEST(SourceBinCount, ThreeBinsMatchRunTimeCount) { compare_bin_count<3>(); }
TEST(SourceBinCount, FourBinsMatchRunTimeCount) { compare_bin_count<4>(); }
// Every cell below alpha_g 0.8: the chunks take the Ergun drag alone
// (GranularSources::ergun_only), the run-time kernel Gidaspow's switch.
TEST(SourceBinCount, DenseChunksMatchRunTimeCount) {
  compare_bin_count<1>(true);
  compare_bin_count<3>(true);
}

// The chunks' coefficients come from libmvec's pow: a cell's result must
// not depend on where it sits in the row range launched (a full chunk, the
// last partial one, a range shorter than a chunk), or it would change with
// the blocks and ranks. Each row holds one random state in every cell;
// every cell of every range must come out bit for bit as the first cell of
// the whole row. (Measured: libmvec's pow gave libm's value for 3072 random
// arguments, unlike its cbrt, so this guards the chunking itself more than
// pow; BinCount.ClosuresOfACellDoNotDependOnWhereItSitsInItsRow is the one
// that fails with a scalar remainder.)
template <int NB>
void expect_sources_independent_of_row_position(bool pte_first) {
  gs::BlockGrid g;
  g.dim = 2;
  g.cells[0] = 21;
  g.cells[1] = 16;
  for (int d = 0; d < 2; ++d) g.dx[d] = 1.0 / g.cells[d];
  gs::VariableLayout vars;
  vars.dim = 2;
  vars.nbins = NB;
  const gs::SourceModel model = source_model_of(NB);
  const int ncomp = vars.num_conserved();
  gs::FieldView start = field("U_start", g, ncomp);
  fill_random_cells(start, vars, model, 29u + NB);
  {  // every cell of a row as the row's first interior cell
    auto u = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), start);
    const int i0 = g.ghosts(0);
    for (int j = 0; j < g.extent(1); ++j)
      for (int i = 0; i < g.extent(0); ++i)
        for (int c = 0; c < ncomp; ++c) u(0, c, 0, j, i) = u(0, c, 0, j, i0);
    Kokkos::deep_copy(start, u);
  }
  const gs::CellRange whole = gs::interior_range(g);
  gs::FieldView reference = field("U_reference", g, ncomp);
  Kokkos::deep_copy(reference, start);
  run_sources_in_chunks<NB>(reference, whole, vars, model, 2e-7, pte_first);
  auto ref = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), reference);
  const int lo = whole.lo[3];
  const int ranges[4][2] = {{lo, lo + 21}, {lo + 3, lo + 16}, {lo + 5, lo + 8}, {lo + 20, lo + 21}};
  for (const auto& range : ranges) {
    gs::FieldView U = field("U", g, ncomp);
    Kokkos::deep_copy(U, start);
    gs::CellRange r = whole;
    r.lo[3] = range[0];
    r.hi[3] = range[1];
    run_sources_in_chunks<NB>(U, r, vars, model, 2e-7, pte_first);
    auto u = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), U);
    for (int j = r.lo[2]; j < r.hi[2]; ++j)
      for (int i = range[0]; i < range[1]; ++i)
        for (int c = 0; c < ncomp; ++c)
          ASSERT_EQ(u(0, c, 0, j, i), ref(0, c, 0, j, lo))
              << NB << " bins, component " << c << ", row " << j << ", cell " << i << " of [" << range[0] << ", "
              << range[1] << ")" << (pte_first ? ", before transport" : ", after transport");
  }
}

TEST(SourceBinCount, ChunkedSourcesOfACellDoNotDependOnWhereItSitsInItsRow) {
  for (const bool pte_first : {true, false}) {
    expect_sources_independent_of_row_position<1>(pte_first);
    expect_sources_independent_of_row_position<2>(pte_first);
  }
}

// The sources change the state: a comparison of two kernels that did
// nothing would pass too.
TEST(SourceBinCount, SourcesChangeTheRandomCells) {
  const gs::BlockGrid g = small_grid(2);
  gs::VariableLayout vars;
  vars.dim = 2;
  vars.nbins = 3;
  const gs::SourceModel model = source_model_of(3);
  const int ncomp = vars.num_conserved();
  gs::FieldView before = field("U_before", g, ncomp), after = field("U_after", g, ncomp);
  fill_random_cells(before, vars, model, 5u);
  Kokkos::deep_copy(after, before);
  run_sources<3>(after, g, vars, model, 2e-7, true);
  std::string where;
  EXPECT_GT(worst_component_difference(after, before, ncomp, gs::interior_range(g), where), 1e-3);
}

}  // namespace
