#include "grainshock/core/config.hpp"

#include <algorithm>
#include <cmath>
#include <cctype>
#include <cstdio>
#include <filesystem>

#include "grainshock/core/error.hpp"
#include "grainshock/io/output_dir.hpp"
#include "grainshock/mesh/geometry.hpp"
#include "grainshock/physics/granular/max_packing.hpp"
#include "grainshock/problems/shock_jump.hpp"

namespace grainshock {

namespace {

// TNT equivalence: the energy of 1 kg of TNT (the conventional 1 kcal/g).
constexpr double kTntJoulesPerKg = 4.184e6;

int axis_index(const std::string& a) { return a == "x" ? 0 : a == "y" ? 1 : 2; }

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// Index range [first, past) of the cell centres x_i = lower + (i + 1/2) dx
// along d with lo <= x_i < hi (the rule of Region::contains).
void centre_range(double lo, double hi, const BlockGrid& g, int d, long long& first, long long& past) {
  const double n = static_cast<double>(g.total_cells(d));
  first = static_cast<long long>(std::min(std::max(std::ceil((lo - g.lower[d]) / g.dx[d] - 0.5), 0.0), n));
  past = static_cast<long long>(std::min(std::max(std::ceil((hi - g.lower[d]) / g.dx[d] - 0.5), 0.0), n));
  if (past < first) past = first;
}

long long centres_in(double lo, double hi, const BlockGrid& g, int d) {
  long long first, past;
  centre_range(lo, hi, g, d, first, past);
  return past - first;
}

// Volume of the cells of the mesh whose centre the region contains, with the
// mesh's geometry (mesh/geometry.hpp), and how many they are.
struct PaintedCells {
  long long count = 0;
  double volume = 0;
};
PaintedCells painted_cells(const Region& r, const BlockGrid& g);

// How many cell centres of the mesh a region contains.
long long cells_painted(const Region& r, const BlockGrid& g) {
  long long count = 1;
  switch (r.shape) {
    case RegionShape::HalfSpace:
      for (int d = 0; d < g.dim; ++d)
        count *= d != r.axis ? g.total_cells(d)
                 : r.below   ? centres_in(-1e300, r.position, g, d)
                             : centres_in(r.position, 1e300, g, d);
      return count;
    case RegionShape::Box:
      for (int d = 0; d < g.dim; ++d) count *= centres_in(r.lower[d], r.upper[d], g, d);
      return count;
    case RegionShape::Sphere: {
      // The lattice of centres nearest the sphere's centre, axis by axis,
      // is inside it if any centre is.
      double r2 = 0;
      for (int d = 0; d < g.dim; ++d) {
        const double idx = std::floor((r.center[d] - g.lower[d]) / g.dx[d]);
        const double clamped = std::min(std::max(idx, 0.0), static_cast<double>(g.total_cells(d) - 1));
        const double x = g.lower[d] + (clamped + 0.5) * g.dx[d];
        r2 += (x - r.center[d]) * (x - r.center[d]);
      }
      return r2 < r.radius * r.radius ? 1 : 0;  // a lower bound: only "none" is used
    }
    case RegionShape::Cylinder: return painted_cells(r, g).count;
  }
  return 0;
}

PaintedCells painted_cells(const Region& r, const BlockGrid& g) {
  // Bounding box of the region per dimension.
  double lo[3], hi[3];
  for (int d = 0; d < 3; ++d) {
    lo[d] = -1e300;
    hi[d] = 1e300;
    switch (r.shape) {
      case RegionShape::HalfSpace:
        if (d == r.axis) (r.below ? hi[d] : lo[d]) = r.position;
        break;
      case RegionShape::Box: lo[d] = r.lower[d], hi[d] = r.upper[d]; break;
      case RegionShape::Sphere: lo[d] = r.center[d] - r.radius, hi[d] = r.center[d] + r.radius; break;
      case RegionShape::Cylinder: {
        const double h = d == r.axis ? r.half_length : r.radius;
        lo[d] = r.center[d] - h, hi[d] = r.center[d] + h;
        break;
      }
    }
  }
  long long first[3] = {0, 0, 0}, past[3] = {1, 1, 1};
  for (int d = 0; d < g.dim; ++d) centre_range(lo[d], hi[d], g, d, first[d], past[d]);
  double transverse = 1;
  for (int d = 1; d < g.dim; ++d) transverse *= g.dx[d];
  PaintedCells p;
  for (long long k = first[2]; k < past[2]; ++k)
    for (long long j = first[1]; j < past[1]; ++j)
      for (long long i = first[0]; i < past[0]; ++i) {
        const long long idx[3] = {i, j, k};
        double x[3];
        for (int d = 0; d < 3; ++d) x[d] = d < g.dim ? g.lower[d] + (static_cast<double>(idx[d]) + 0.5) * g.dx[d] : 0;
        if (!r.contains(x, g.dim)) continue;
        ++p.count;
        p.volume += radial_cell_volume(g.geometry, g.lower[0] + static_cast<double>(i) * g.dx[0], g.dx[0]) * transverse;
      }
  return p;
}

BoundaryKind boundary_kind(const std::string& s) {
  if (s == "outflow") return BoundaryKind::Outflow;
  if (s == "reflecting" || s == "axis") return BoundaryKind::Reflecting;  // the axis mirrors like a wall
  if (s == "inflow") return BoundaryKind::Inflow;
  if (s == "nonreflecting") return BoundaryKind::NonReflecting;
  return BoundaryKind::Periodic;
}

gas::GasPrimitive gas_state_from_node(const Deck& deck, const YAML::Node& n, const std::string& path,
                                      const gas::IdealGas& eos) {
  const bool has_rho = static_cast<bool>(n["rho"]), has_T = static_cast<bool>(n["T"]);
  if (has_rho == has_T)
    throw InputError(deck.where(n), path, "give exactly one of 'rho' and 'T' (got " +
                                              std::string(has_rho ? "both" : "neither") + ")");
  if (!n["p"]) throw InputError(deck.where(n), path + ".p", "missing required key (expected a number > 0)");
  gas::GasPrimitive w;
  w.p = n["p"].as<double>();
  w.rho = has_rho ? n["rho"].as<double>() : eos.density(w.p, n["T"].as<double>());
  w.u[0] = n["u"].as<double>();
  w.u[1] = n["v"].as<double>();
  w.u[2] = n["w"].as<double>();
  return w;
}

// A state's `mass_fractions`: every name one of gas.species, the sum 1.
// Absent: all the default species.
void read_mass_fractions(const Deck& deck, const YAML::Node& n, const std::string& path, const RunConfig& cfg,
                         double* Y) {
  for (int s = 0; s < gas::kMaxSpecies; ++s) Y[s] = s == 0 ? 1.0 : 0.0;
  const YAML::Node m = n["mass_fractions"];
  if (!m) return;
  const std::string key = path + ".mass_fractions";
  if (!deck.has("gas.species"))
    throw InputError(deck.where(m), key, "a gas composition needs several gases: define them in gas.species");
  Y[0] = 0.0;
  double sum = 0;
  for (auto it = m.begin(); it != m.end(); ++it) {
    const std::string name = it->first.as<std::string>();
    const auto found = std::find(cfg.species_names.begin(), cfg.species_names.end(), name);
    if (found == cfg.species_names.end()) {
      const std::string near = closest_match(name, cfg.species_names);
      std::string known;
      for (const auto& sp : cfg.species_names) known += (known.empty() ? "" : ", ") + sp;
      throw InputError(deck.where(it->first), key + "." + name,
                       "unknown species '" + name + "'" + (near.empty() ? "" : "; did you mean '" + near + "'?") +
                           " (gas.species: " + known + ")");
    }
    const double y = it->second.as<double>();
    Y[found - cfg.species_names.begin()] = y;
    sum += y;
  }
  constexpr double kSumTolerance = 1e-6;
  if (std::fabs(sum - 1.0) > kSumTolerance)
    throw InputError(deck.where(m), key,
                     "the mass fractions sum to " + number(sum) + ", off by " + number(sum - 1.0) +
                         "; expected a sum of 1 (within " + number(kSumTolerance) + ")");
  for (int s = 0; s < cfg.species.n; ++s) Y[s] /= sum;  // round-off of the deck's decimals
}

// A gas state plus its `bins` list: one entry per granular bin, or none.
MixturePrimitive mixture_state_from_node(const Deck& deck, const YAML::Node& n, const std::string& path,
                                         const RunConfig& cfg) {
  MixturePrimitive w;
  read_mass_fractions(deck, n, path, cfg, w.mass_fraction);
  const gas::IdealGas eos = gas::mixture_gas(cfg.species, w.mass_fraction);
  w.gas = gas_state_from_node(deck, n, path, eos);
  const double T_gas = eos.temperature(w.gas.rho, w.gas.p);
  for (auto& b : w.bin) b.T = T_gas;
  const YAML::Node bins = n["bins"];
  if (!bins) return w;
  const int nb = cfg.granular.bins.n;
  if (static_cast<int>(bins.size()) != nb)
    throw InputError(deck.where(bins), path + ".bins",
                     "expected " + std::to_string(nb) + " entries (one per granular.bins entry), got " +
                         std::to_string(bins.size()));
  double alpha[granular::kMaxBins], d[granular::kMaxBins];
  for (int l = 0; l < nb; ++l) {
    const YAML::Node e = bins[l];
    BinPrimitive& b = w.bin[l];
    b.alpha = e["alpha"].as<double>();
    b.u[0] = e["u"].as<double>();
    b.u[1] = e["v"].as<double>();
    b.u[2] = e["w"].as<double>();
    b.theta = e["theta"].as<double>();
    if (e["T"]) b.T = e["T"].as<double>();
    alpha[l] = b.alpha;
    d[l] = cfg.granular.bins.mat[l].diameter;
  }
  const double sum = solids_fraction(w, nb);
  const double limit = nb ? granular::yu_standish_max_packing(alpha, d, cfg.granular.alpha_max_single, nb) : 1.0;
  if (!(sum < limit))
    throw InputError(deck.where(bins), path + ".bins",
                     "the bins' volume fractions sum to " + std::to_string(sum) +
                         ": expected less than the packing limit " + std::to_string(limit) +
                         " (Yu-Standish for these sizes)");
  return w;
}

// The gas: one (gas.gamma, gas.molecular_weight), or the species of
// gas.species with the default one first (species 0).
void read_gas(Deck& deck, RunConfig& cfg) {
  if (!deck.has("gas.species")) {
    if (deck.has("gas.default_species")) deck.fail("gas.default_species", "has no effect without gas.species");
    if (!deck.has("gas.gamma")) deck.set("gas.gamma", YAML::Node(1.4));
    if (!deck.has("gas.molecular_weight")) deck.set("gas.molecular_weight", YAML::Node(0.0289647));
    cfg.eos.gamma = deck.real("gas.gamma");
    cfg.eos.R = gas::kUniversalGasConstant / deck.real("gas.molecular_weight");
    cfg.species = gas::single_gas(cfg.eos);
    cfg.species.viscosity[0] = deck.real("gas.viscosity");
    cfg.species.conductivity[0] = deck.real("gas.conductivity");
    cfg.species_names = {"gas"};
    return;
  }
  for (const char* key : {"gas.gamma", "gas.molecular_weight"})
    if (deck.has(key)) deck.fail(key, "give it per species in gas.species, not here (the gas is a mixture)");
  const YAML::Node list = deck.node("gas.species");
  if (list.size() == 0) deck.fail("gas.species", "expected at least one species (omit gas.species for one gas)");
  if (list.size() > static_cast<size_t>(gas::kMaxSpecies))
    deck.fail("gas.species", "expected at most " + std::to_string(gas::kMaxSpecies) + " species, got " +
                                 std::to_string(list.size()));
  std::vector<std::string> names;
  for (size_t s = 0; s < list.size(); ++s) {
    const std::string name = list[s]["name"].as<std::string>();
    if (name.empty() || std::find(names.begin(), names.end(), name) != names.end())
      throw InputError(deck.where(list[s]), "gas.species[" + std::to_string(s) + "].name",
                       name.empty() ? "expected a non-empty name" : "the name '" + name + "' is given twice");
    names.push_back(name);
  }
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  if (!deck.has("gas.default_species"))
    deck.fail("gas.species", "gas.default_species is missing: name the species that fills a state without "
                             "mass_fractions (one of: " + known + ")");
  const std::string def = deck.string("gas.default_species");
  const auto found = std::find(names.begin(), names.end(), def);
  if (found == names.end()) {
    const std::string near = closest_match(def, names);
    deck.fail("gas.default_species", "expected one of gas.species (" + known + "), got '" + def + "'" +
                                         (near.empty() ? "" : "; did you mean '" + near + "'?"));
  }
  // The default species first, the others in deck order.
  std::vector<size_t> order = {static_cast<size_t>(found - names.begin())};
  for (size_t s = 0; s < names.size(); ++s)
    if (s != order[0]) order.push_back(s);
  gas::SpeciesSet& sp = cfg.species;
  sp.n = static_cast<int>(names.size());
  sp.conservative_energy_factor = deck.string("gas.interface") == "conservative";
  for (int s = 0; s < sp.n; ++s) {
    const YAML::Node e = list[order[s]];
    sp.gamma[s] = e["gamma"].as<double>();
    sp.molar_mass[s] = e["molecular_weight"].as<double>();
    sp.R[s] = gas::kUniversalGasConstant / sp.molar_mass[s];
    sp.viscosity[s] = e["viscosity"] ? e["viscosity"].as<double>() : deck.real("gas.viscosity");
    sp.conductivity[s] = e["conductivity"] ? e["conductivity"].as<double>() : deck.real("gas.conductivity");
    cfg.species_names.push_back(names[order[s]]);
  }
  cfg.eos = sp.species_gas(0);
}

void read_granular(const Deck& deck, RunConfig& cfg) {
  GranularConfig& g = cfg.granular;
  if (!deck.has("granular")) return;
  const YAML::Node bins = deck.node("granular.bins");
  if (bins.size() == 0) deck.fail("granular.bins", "expected at least one bin (omit the granular section for gas only)");
  if (bins.size() > static_cast<size_t>(granular::kMaxBins))
    deck.fail("granular.bins", "expected at most " + std::to_string(granular::kMaxBins) + " bins, got " +
                                   std::to_string(bins.size()));
  g.bins.n = static_cast<int>(bins.size());
  for (int l = 0; l < g.bins.n; ++l) {
    const YAML::Node b = bins[l];
    g.bins.mat[l].diameter = b["diameter"].as<double>();
    g.bins.mat[l].density = b["density"].as<double>();
    g.bins.mat[l].restitution = b["restitution"].as<double>();
    g.bins.mat[l].cv = b["cv"].as<double>();
    const std::string name = b["name"] ? b["name"].as<std::string>() : std::string();
    g.names.push_back(name.empty() ? "bin" + std::to_string(l + 1) : name);
    g.kinds.push_back(b["kind"] ? b["kind"].as<std::string>() : std::string("unmarked"));
  }
  g.alpha_max_single = deck.real("granular.alpha_max_single");
  g.rdf = deck.string("granular.radial_distribution") == "lebowitz" ? granular::RdfModel::Lebowitz
                                                                   : granular::RdfModel::CarnahanStarling;
  g.friction_enabled = deck.boolean("granular.friction.enabled");
  g.friction.Fr = deck.real("granular.friction.coefficient");
  g.friction.alpha_c = deck.real("granular.friction.alpha_c");
  g.friction.delta = deck.real("granular.friction.delta");
  g.dense_dissipation = deck.boolean("granular.dense_packing.dissipation");
  g.dense_modification = deck.boolean("granular.dense_packing.modification");
  g.dense_dissipation_from_onset = deck.string("granular.dense_packing.dissipation_onset") == "friction";
  g.drag = deck.boolean("granular.terms.drag");
  g.bin_drag = deck.boolean("granular.terms.bin_drag");
  g.heat_transfer = deck.boolean("granular.terms.heat_transfer");
  g.pte = deck.boolean("granular.terms.pte");
  g.gravity_on = deck.boolean("granular.terms.gravity");
  g.lift = deck.boolean("granular.terms.lift") && cfg.grid.dim > 1;
  g.lift_coefficient = deck.real("granular.lift_coefficient");
  g.free_surface_alpha = deck.real("granular.free_surface_alpha");
  if (g.gravity_on) {
    if (!deck.has("granular.gravity")) deck.fail("granular.terms.gravity", "needs granular.gravity (one entry per dimension)");
    const auto gv = deck.reals("granular.gravity");
    if (static_cast<int>(gv.size()) != cfg.grid.dim)
      deck.fail("granular.gravity", "expected " + std::to_string(cfg.grid.dim) + " entries (mesh.dim)");
    for (int d = 0; d < cfg.grid.dim; ++d) g.gravity[d] = gv[d];
  }
  g.viscosity = deck.real("gas.viscosity");
  g.conductivity = deck.real("gas.conductivity");
}

GeometryKind geometry_kind(const std::string& s) {
  for (auto g : {GeometryKind::Cylindrical, GeometryKind::Spherical, GeometryKind::Axisymmetric})
    if (s == geometry_name(g)) return g;
  return GeometryKind::Cartesian;
}

void read_mesh(Deck& deck, RunConfig& cfg) {
  BlockGrid& g = cfg.grid;
  g.dim = static_cast<int>(deck.integer("mesh.dim"));
  g.geometry = geometry_kind(deck.string("mesh.geometry"));
  const auto cells = deck.integers("mesh.cells");
  const auto lower = deck.reals("mesh.lower");
  const auto upper = deck.reals("mesh.upper");
  std::vector<long> block = deck.has("mesh.block_cells") ? deck.integers("mesh.block_cells") : cells;
  const auto dimstr = std::to_string(g.dim);
  // Products in 64 bits (with a ceiling far above any mesh that fits in
  // memory): kernels index blocks and the cells of a block with int.
  long long block_count = 1, block_cells_with_ghosts = 1;
  for (const auto& [key, n] : {std::pair<std::string, size_t>{"mesh.cells", cells.size()},
                               {"mesh.block_cells", block.size()},
                               {"mesh.lower", lower.size()},
                               {"mesh.upper", upper.size()}})
    if (static_cast<int>(n) != g.dim)
      deck.fail(key, "expected " + dimstr + " entries (one per dimension, mesh.dim = " + dimstr + "), got " +
                         std::to_string(n));
  for (int d = 0; d < g.dim; ++d) {
    if (!(upper[d] > lower[d]))
      deck.fail("mesh.upper", "expected upper > lower in every dimension (dimension " + std::to_string(d) + ")");
    if (cells[d] % block[d] != 0)
      deck.fail("mesh.block_cells", "expected a divisor of mesh.cells in every dimension (" +
                                        std::to_string(block[d]) + " does not divide " + std::to_string(cells[d]) +
                                        ")");
    if (block[d] < g.ng)
      deck.fail("mesh.block_cells", "expected at least " + std::to_string(g.ng) + " cells per block (the ghost width)");
    g.cells[d] = static_cast<int>(block[d]);
    g.blocks[d] = static_cast<int>(cells[d] / block[d]);
    block_count *= g.blocks[d];
    block_cells_with_ghosts *= block[d] + 2 * g.ng;
    g.lower[d] = lower[d];
    g.upper[d] = upper[d];
    g.dx[d] = (upper[d] - lower[d]) / static_cast<double>(cells[d]);
  }
  constexpr long long kMaxIndex = 2147483647;
  if (block_count > kMaxIndex)
    deck.fail("mesh.block_cells", "expected at most " + std::to_string(kMaxIndex) + " blocks, got " +
                                      std::to_string(block_count) + " (use larger blocks)");
  g.nblocks = static_cast<int>(block_count);
  if (block_cells_with_ghosts > kMaxIndex)
    deck.fail("mesh.block_cells", "expected at most " + std::to_string(kMaxIndex) +
                                      " cells per block including ghosts, got " +
                                      std::to_string(block_cells_with_ghosts) + " (use smaller blocks)");
  std::vector<long> resolved(block.begin(), block.end());
  deck.set("mesh.block_cells", YAML::Node(resolved));
}

// The shape of a deck region (initial.regions[], mesh.refine[]): halfspace,
// box, sphere or cylinder with its keys. A sphere may omit its radius where
// `radius_optional` (a pocket charge sizes itself).
Region region_shape(const Deck& deck, const YAML::Node& n, const std::string& path, int dim, bool radius_optional) {
  auto need = [&](const char* key) {
    if (!n[key])
      throw InputError(deck.where(n), path + "." + key,
                       "missing required key for shape '" + n["shape"].as<std::string>() + "'");
    return n[key];
  };
  auto point = [&](const char* key, double out[3]) {
    const auto v = need(key).as<std::vector<double>>();
    if (static_cast<int>(v.size()) != dim)
      throw InputError(deck.where(n[key]), path + "." + key, "expected " + std::to_string(dim) + " entries (mesh.dim)");
    for (int d = 0; d < dim; ++d) out[d] = v[d];
  };
  Region reg;
  const std::string shape = n["shape"].as<std::string>();
  if (shape == "halfspace") {
    reg.shape = RegionShape::HalfSpace;
    reg.axis = axis_index(n["axis"].as<std::string>());
    if (reg.axis >= dim) throw InputError(deck.where(n["axis"]), path + ".axis", "expected an axis of the mesh (mesh.dim)");
    reg.below = n["side"].as<std::string>() == "below";
    reg.position = need("position").as<double>();
  } else if (shape == "box") {
    reg.shape = RegionShape::Box;
    point("lower", reg.lower);
    point("upper", reg.upper);
  } else if (shape == "cylinder") {
    reg.shape = RegionShape::Cylinder;
    reg.axis = axis_index(n["axis"].as<std::string>());
    point("center", reg.center);
    reg.radius = need("radius").as<double>();
    if (n["length"]) reg.half_length = 0.5 * n["length"].as<double>();
  } else {
    reg.shape = RegionShape::Sphere;
    point("center", reg.center);
    reg.radius = radius_optional && !n["radius"] ? 0.0 : need("radius").as<double>();
  }
  return reg;
}

// Block AMR: mesh.max_level and the zones of mesh.refine. Blocks must split
// in two along every active dimension, with halves at least as wide as the
// ghost layers.
void read_refinement(const Deck& deck, RunConfig& cfg) {
  RefinementConfig& r = cfg.refinement;
  r.max_level = static_cast<int>(deck.integer("mesh.max_level"));
  const BlockGrid& g = cfg.grid;
  if (r.max_level > 0)
    for (int d = 0; d < g.dim; ++d)
      if (g.cells[d] % 2 != 0 || g.cells[d] / 2 < g.ng)
        deck.fail("mesh.block_cells", "expected an even number of cells per block, at least " +
                                          std::to_string(2 * g.ng) + ", with mesh.max_level > 0 (got " +
                                          std::to_string(g.cells[d]) + " along dimension " + std::to_string(d) + ")");
  const YAML::Node zones = deck.node("mesh.refine");
  for (size_t z = 0; zones && z < zones.size(); ++z) {
    const YAML::Node n = zones[z];
    const std::string path = "mesh.refine[" + std::to_string(z) + "]";
    RefinementConfig::Zone zone;
    zone.region = region_shape(deck, n, path, g.dim, false);
    zone.level = n["level"].as<int>();
    if (zone.level > r.max_level)
      throw InputError(deck.where(n["level"]), path + ".level",
                       "expected a level up to mesh.max_level = " + std::to_string(r.max_level) + ", got " +
                           std::to_string(zone.level));
    r.zones.push_back(zone);
  }
  if (!deck.has("mesh.adapt")) return;
  if (r.max_level == 0) deck.fail("mesh.adapt", "adaptive refinement needs mesh.max_level > 0");
  r.every = deck.integer("mesh.adapt.every");
  r.buffer = static_cast<int>(deck.integer("mesh.adapt.buffer"));
  for (int d = 0; d < g.dim; ++d)
    if (r.buffer > g.cells[d])
      deck.fail("mesh.adapt.buffer", "expected at most the cells per block (" + std::to_string(g.cells[d]) + "), got " +
                                         std::to_string(r.buffer));
  const YAML::Node crit = deck.node("mesh.adapt.criteria");
  if (!crit || crit.size() == 0) deck.fail("mesh.adapt.criteria", "expected at least one criterion");
  for (size_t c = 0; c < crit.size(); ++c) {
    const YAML::Node n = crit[c];
    const std::string path = "mesh.adapt.criteria[" + std::to_string(c) + "]";
    RefinementConfig::Criterion k;
    k.field = n["field"].as<std::string>();
    const int nbins = cfg.granular.bins.n;
    bool known = k.field == "gas.rho" || k.field == "gas.p" ||
                 (k.field == "solid.alpha_total" && nbins > 0);
    for (int l = 0; l < nbins; ++l) known = known || k.field == "bin" + std::to_string(l + 1) + ".alpha";
    // With several gases the mass fraction of any but the default species.
    std::string fractions;
    for (int sp = 1; sp < cfg.species.n; ++sp) {
      known = known || k.field == "gas.Y_" + cfg.species_names[sp];
      fractions += ", gas.Y_" + cfg.species_names[sp];
    }
    if (!known)
      throw InputError(deck.where(n["field"]), path + ".field",
                       "expected gas.rho, gas.p" + fractions +
                           std::string(nbins > 0 ? ", solid.alpha_total or bin1.alpha .. bin" + std::to_string(nbins) +
                                                       ".alpha"
                                                 : " (the deck has no particle bins)") +
                           ", got '" + k.field + "'");
    const std::string m = n["method"].as<std::string>();
    k.method = m == "gradient" ? IndicatorMethod::Gradient : m == "value" ? IndicatorMethod::Value : IndicatorMethod::Loehner;
    k.refine = n["refine"].as<double>();
    k.derefine = n["derefine"] ? n["derefine"].as<double>() : 0.5 * k.refine;
    if (!(k.derefine < k.refine))
      throw InputError(deck.where(n), path + ".derefine",
                       "expected a derefine threshold below the refine threshold (" + number(k.refine) + "), got " +
                           number(k.derefine));
    k.max_level = n["max_level"] ? n["max_level"].as<int>() : r.max_level;
    if (k.max_level > r.max_level)
      throw InputError(deck.where(n["max_level"]), path + ".max_level",
                       "expected a level up to mesh.max_level = " + std::to_string(r.max_level) + ", got " +
                           std::to_string(k.max_level));
    r.criteria.push_back(k);
  }
}

// A curvilinear mesh: its dimension, r >= 0, the axis face at r = 0, no
// periodic r, no gravity along r.
void check_geometry(const Deck& deck, const RunConfig& cfg) {
  const BlockGrid& g = cfg.grid;
  const std::string name = deck.string("mesh.geometry");
  const int need_dim = g.geometry == GeometryKind::Axisymmetric ? 2 : 1;
  if (is_curvilinear(g.geometry) && g.dim != need_dim)
    deck.fail("mesh.dim", "mesh.geometry " + name + " needs mesh.dim = " + std::to_string(need_dim) +
                              (need_dim == 1 ? " (x is the radius)" : " (x is the radius r, y the axis z)") + ", got " +
                              std::to_string(g.dim));
  if (is_curvilinear(g.geometry) && !(g.lower[0] >= 0.0))
    deck.fail("mesh.lower", "expected mesh.lower[0] >= 0 (x is the radius in " + name + " geometry), got " +
                                number(g.lower[0]));
  const std::string xlo = deck.string("boundary.x_lower");
  const char* const axis_message =
      "'axis' is the face r = 0 of a curvilinear mesh (mesh.geometry cylindrical, spherical or axisymmetric with "
      "mesh.lower[0] = 0); expected outflow, reflecting, inflow or periodic here";
  if (deck.string("boundary.x_upper") == "axis") deck.fail("boundary.x_upper", axis_message);
  if (xlo == "axis" && (!is_curvilinear(g.geometry) || g.lower[0] != 0.0)) deck.fail("boundary.x_lower", axis_message);
  if (!is_curvilinear(g.geometry)) return;
  if (g.lower[0] == 0.0 && xlo != "axis" && xlo != "reflecting")
    deck.fail("boundary.x_lower", "expected axis (the face r = 0 of a " + name + " mesh is the axis), got " + xlo);
  if (cfg.boundary.kind[0][0] == BoundaryKind::Periodic)
    deck.fail("boundary.x_lower", "expected outflow, reflecting, inflow or axis: the radius cannot be periodic");
  if (cfg.granular.gravity_on && cfg.granular.gravity[0] != 0.0)
    deck.fail("granular.gravity", "expected 0 along x: x is the radius in " + name +
                                      " geometry, where a uniform gravity along r has no meaning");
}

void read_boundaries(const Deck& deck, RunConfig& cfg) {
  const char* names[3][2] = {{"x_lower", "x_upper"}, {"y_lower", "y_upper"}, {"z_lower", "z_upper"}};
  for (int d = 0; d < 3; ++d) {
    for (int s = 0; s < 2; ++s) {
      const std::string key = std::string("boundary.") + names[d][s];
      cfg.boundary.kind[d][s] = boundary_kind(deck.string(key));
      if (d >= cfg.grid.dim) continue;
      const std::string target = key + "_target";
      if (cfg.boundary.kind[d][s] != BoundaryKind::NonReflecting && deck.has(target))
        deck.fail(target, "has no effect: " + key + " is not nonreflecting");
      if (cfg.boundary.kind[d][s] != BoundaryKind::Inflow) continue;
      const std::string sec = key + "_inflow";
      if (!deck.has(sec)) deck.fail(key, "inflow needs the section '" + sec + "' (a gas state or post_shock: true)");
      if (deck.boolean(sec + ".post_shock")) {
        if (!deck.has("initial.shock")) deck.fail(sec + ".post_shock", "needs an initial.shock section");
        continue;  // filled in after the initial condition is known
      }
      cfg.inflow[2 * d + s] = mixture_state_from_node(deck, deck.node(sec), sec, cfg);
    }
    for (int s = 0; s < 2 && d < cfg.grid.dim; ++s) {
      const bool a = cfg.boundary.kind[d][0] == BoundaryKind::Periodic;
      const bool b = cfg.boundary.kind[d][1] == BoundaryKind::Periodic;
      if (a != b)
        deck.fail(std::string("boundary.") + names[d][a ? 1 : 0],
                  std::string("expected periodic (periodic must be set on both ") + names[d][0] + " and " +
                      names[d][1] + ")");
    }
  }
}

// The granular shock and contact radii along rays from a blast centre, and
// the ejecta front above a surface (thesis Sec. 6.2-6.3).
void read_blast_diagnostics(Deck& deck, RunConfig& cfg) {
  OutputConfig& o = cfg.output;
  o.shock_alpha = deck.real("output.shock_alpha");
  o.contact_alpha = deck.has("output.contact_alpha") ? deck.real("output.contact_alpha") : o.edge_alpha;
  if (deck.has("output.contact_alpha") && !(o.contact_alpha < o.shock_alpha))
    deck.fail("output.contact_alpha", "expected a fraction below output.shock_alpha = " + number(o.shock_alpha) +
                                          ", got " + number(o.contact_alpha));
  const int dim = cfg.grid.dim;
  const bool rays = deck.has("output.blast_rays"), center = deck.has("output.blast_center");
  const bool surface = deck.has("output.surface_height");
  if ((rays || center || surface) && cfg.granular.bins.n == 0)
    deck.fail(rays ? "output.blast_rays" : center ? "output.blast_center" : "output.surface_height",
              "needs particle bins (granular.bins): it follows the solids fraction");
  if (o.shock_alpha > 0 && dim == 3)
    deck.fail("output.shock_alpha", "expected 0 on a 3D mesh (the shock and contact radii are measured in 1D and 2D)");
  if (rays && dim != 2) deck.fail("output.blast_rays", "only on 2D meshes (1D measures along +x)");
  if (rays && !(o.shock_alpha > 0))
    deck.fail("output.blast_rays", "needs output.shock_alpha > 0 (the threshold of the granular shock front)");
  if (surface && dim != 2) deck.fail("output.surface_height", "only on 2D meshes (the ejecta rise along y)");
  if (center) {
    const auto c = deck.reals("output.blast_center");
    if (static_cast<int>(c.size()) != dim)
      deck.fail("output.blast_center", "expected " + std::to_string(dim) + " coordinates (one per mesh dimension), got " +
                                           std::to_string(c.size()));
    for (int d = 0; d < dim; ++d) o.blast_center[d] = c[d];
  }
  if (dim == 2 && o.shock_alpha > 0) {
    if (!center) deck.fail("output.blast_center", "missing: a 2D mesh with output.shock_alpha needs the rays' start");
    o.blast_rays = rays ? deck.reals("output.blast_rays") : std::vector<double>{0.0};
    for (size_t a = 0; a < o.blast_rays.size(); ++a)
      for (size_t b = 0; b < a; ++b)
        if (o.blast_rays[a] == o.blast_rays[b])
          deck.fail("output.blast_rays", "expected distinct angles (" + number(o.blast_rays[a]) + " is given twice)");
  }
  o.ejecta = surface;
  if (surface) {
    o.surface_height = deck.real("output.surface_height");
    if (!(o.surface_height > cfg.grid.lower[1] && o.surface_height < cfg.grid.upper[1]))
      deck.fail("output.surface_height", "expected a height inside the domain along y (" + number(cfg.grid.lower[1]) +
                                             " to " + number(cfg.grid.upper[1]) + "), got " + number(o.surface_height));
  }
}

// Refuses a region that paints no cell centre (outside the domain, inverted,
// or smaller than a cell between centres); warns where it paints every cell.
// On a refined mesh a region may be resolved only by finer cells, known once
// the mesh is built: the painting checks there (problems/initial_conditions.cpp).
void check_region_coverage(const Deck& deck, const YAML::Node& n, const std::string& path, const Region& reg,
                           const BlockGrid& g, bool refined) {
  if (reg.shape == RegionShape::Box)
    for (int d = 0; d < g.dim; ++d)
      if (!(reg.upper[d] > reg.lower[d]))
        throw InputError(deck.where(n), path + ".upper",
                         "expected upper > lower in every dimension (dimension " + std::to_string(d) + ": " +
                             number(reg.lower[d]) + " to " + number(reg.upper[d]) + ")");
  const long long painted = cells_painted(reg, g);
  if (painted == 0 && !refined)
    throw InputError(deck.where(n), path,
                     "the region covers no cell centre of the mesh (it lies outside the domain or between cell "
                     "centres); move it inside the domain or remove it");
  if (reg.shape != RegionShape::Sphere && painted == g.interior_cells())
    std::fprintf(stderr, "grainshock: warning: %s: %s covers the whole domain, so the background state is unused\n",
                 deck.where(n).c_str(), path.c_str());
}

// A sphere of gas at the region's state whose internal energy p V/(gamma-1)
// equals the charge's energy (how the thesis models a charge: Sec. 6.2-6.3).
// Only where a sphere of the mesh's coordinates has a volume that means one:
// 1D spherical, r-z centred on the axis and 3D (4/3 pi R^3); 1D cylindrical
// and 2D planar (pi R^2 per unit length).
double pocket_radius(const Deck& deck, const YAML::Node& n, const std::string& path, const RunConfig& cfg,
                     const Region& reg, double energy) {
  const BlockGrid& g = cfg.grid;
  const double gamma = gas::mixture_gas(cfg.species, reg.state.mass_fraction).gamma;
  const double volume = energy * (gamma - 1.0) / reg.state.gas.p;
  const bool ball = (g.geometry == GeometryKind::Spherical) || (g.geometry == GeometryKind::Cartesian && g.dim == 3) ||
                    (g.geometry == GeometryKind::Axisymmetric && reg.center[0] == 0.0);
  const bool disk = (g.geometry == GeometryKind::Cylindrical) || (g.geometry == GeometryKind::Cartesian && g.dim == 2);
  if (ball) return std::cbrt(3.0 * volume / (4.0 * kPi));
  if (disk) return std::sqrt(volume / kPi);
  throw InputError(deck.where(n), path + ".radius",
                   "missing required key: a pocket's radius follows from its energy only in 1D spherical or "
                   "cylindrical, 2D planar, 3D, or r-z with the centre on the axis (center[0] = 0)");
}

// initial.hydrostatic: on by default under gravity, refused without it.
void read_hydrostatic(const Deck& deck, RunConfig& cfg) {
  HydrostaticGas& h = cfg.initial.hydrostatic;
  const bool gravity = cfg.granular.gravity_on;
  h.on = deck.has("initial.hydrostatic") ? deck.boolean("initial.hydrostatic") : gravity;
  if (h.on && !gravity)
    deck.fail("initial.hydrostatic", "expected false: a hydrostatic gas needs granular.terms.gravity true");
  for (int d = 0; d < 3; ++d) {
    h.g[d] = cfg.granular.gravity[d];
    h.reference[d] = d < cfg.grid.dim ? cfg.grid.lower[d] : 0.0;
  }
  for (int d = 0; h.on && d < cfg.grid.dim; ++d)
    if (h.g[d] != 0.0 && cfg.boundary.kind[d][0] == BoundaryKind::Periodic)
      deck.fail("initial.hydrostatic", std::string("expected false: the mesh is periodic along ") + "xyz"[d] +
                                           ", where gravity acts, and a hydrostatic gas cannot be");
  if (deck.has("initial.hydrostatic_reference")) {
    if (!h.on) deck.fail("initial.hydrostatic_reference", "has no effect: initial.hydrostatic is false");
    const auto ref = deck.reals("initial.hydrostatic_reference");
    if (static_cast<int>(ref.size()) != cfg.grid.dim)
      deck.fail("initial.hydrostatic_reference", "expected " + std::to_string(cfg.grid.dim) + " entries (mesh.dim)");
    for (int d = 0; d < cfg.grid.dim; ++d) h.reference[d] = ref[d];
  }
}

// Targets of the non-reflecting faces: their own state, or the initial
// background (the undisturbed gas the waves leave into).
void read_nonreflecting_targets(const Deck& deck, RunConfig& cfg) {
  const char* names[6] = {"x_lower", "x_upper", "y_lower", "y_upper", "z_lower", "z_upper"};
  cfg.nonreflecting_relaxation = deck.real("boundary.nonreflecting_relaxation");
  for (int f = 0; f < 6; ++f) {
    const std::string sec = std::string("boundary.") + names[f] + "_target";
    cfg.nonreflecting_target[f] =
        deck.has(sec) ? mixture_state_from_node(deck, deck.node(sec), sec, cfg) : cfg.initial.background;
  }
}

void read_initial(const Deck& deck, RunConfig& cfg) {
  cfg.initial.background = mixture_state_from_node(deck, deck.node("initial.state"), "initial.state", cfg);
  read_hydrostatic(deck, cfg);
  if (deck.has("initial.shock")) {
    Region shock;
    shock.shape = RegionShape::HalfSpace;
    shock.axis = axis_index(deck.string("initial.shock.axis"));
    const int sign = deck.string("initial.shock.direction") == "positive" ? 1 : -1;
    if (shock.axis >= cfg.grid.dim) deck.fail("initial.shock.axis", "expected an axis of the mesh (mesh.dim)");
    shock.below = sign > 0;  // the shocked gas is behind the front
    shock.position = deck.real("initial.shock.position");
    const double lo = cfg.grid.lower[shock.axis], hi = cfg.grid.upper[shock.axis];
    if (!(shock.position > lo && shock.position < hi))
      deck.fail("initial.shock.position", "expected a position inside the domain along " +
                                              deck.string("initial.shock.axis") + " (" + number(lo) + " < position < " +
                                              number(hi) + "), got " + number(shock.position));
    // Only the gas is shocked; particles behind the front keep the background state.
    shock.state = cfg.initial.background;
    shock.state.gas = post_shock_state(gas::mixture_gas(cfg.species, cfg.initial.background.mass_fraction),
                                       cfg.initial.background.gas, deck.real("initial.shock.mach"), shock.axis, sign);
    cfg.initial.regions.push_back(shock);
    for (int f = 0; f < 6; ++f) {
      const char* names[6] = {"x_lower", "x_upper", "y_lower", "y_upper", "z_lower", "z_upper"};
      const std::string sec = std::string("boundary.") + names[f] + "_inflow.post_shock";
      if (deck.has(sec) && deck.boolean(sec)) cfg.inflow[f] = shock.state;
    }
  }
  const YAML::Node regions = deck.node("initial.regions");
  for (size_t r = 0; regions && r < regions.size(); ++r) {
    const YAML::Node n = regions[r];
    const std::string path = "initial.regions[" + std::to_string(r) + "]";
    const std::string shape = n["shape"].as<std::string>();
    const bool has_energy = static_cast<bool>(n["energy"]), has_tnt = static_cast<bool>(n["tnt_mass"]);
    if (has_energy && has_tnt)
      throw InputError(deck.where(n), path, "give at most one of 'energy' and 'tnt_mass' (got both)");
    const bool charge = has_energy || has_tnt;
    const double energy = has_energy ? n["energy"].as<double>() : has_tnt ? n["tnt_mass"].as<double>() * kTntJoulesPerKg : 0;
    const bool pocket = charge && n["state"] && shape == "sphere" && !n["radius"];
    Region reg = region_shape(deck, n, path, cfg.grid.dim, pocket);
    if (!n["state"] && !charge)
      throw InputError(deck.where(n), path + ".state",
                       "missing required key: a region needs a state, or an energy or tnt_mass (a charge)");
    if (n["state"]) reg.state = mixture_state_from_node(deck, n["state"], path + ".state", cfg);
    if (pocket) reg.radius = pocket_radius(deck, n, path, cfg, reg, energy);
    check_region_coverage(deck, n, path, reg, cfg.grid, cfg.refinement.max_level > 0);
    if (charge && !pocket) {
      if (n["state"])
        throw InputError(deck.where(n), path + ".state",
                         "a charge adds its energy to the state already there: give a state or an energy, not both "
                         "(a sphere with a state, an energy and no radius is a pocket of that gas holding the energy)");
      // On a refined mesh the cells are known only once the mesh is built:
      // the painting checks there (problems/initial_conditions.cpp).
      const PaintedCells painted = painted_cells(reg, cfg.grid);
      if (cfg.refinement.max_level == 0 && (painted.count == 0 || !(painted.volume > 0)))
        throw InputError(deck.where(n), path, "the charge covers no cell centre (it is smaller than one cell or "
                                              "outside the domain); enlarge it or refine the mesh");
      reg.deposit = true;
      reg.energy = energy;
      reg.energy_density = energy / painted.volume;
    }
    cfg.initial.regions.push_back(reg);
  }
}

// Output file names are built from the basename: a name that is safe in a
// path, in XDMF, and within the 255-byte file-name limit with its suffixes.
void check_output_name(const Deck& deck, const std::string& key, const std::string& name) {
  constexpr size_t kMaxName = 200;  // leaves room for ".00000.h5.tmp" and ".deck.yaml.tmp"
  const bool safe_chars = std::all_of(name.begin(), name.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '_' || c == '-' || c == '.' || c == '+';
  });
  if (name.empty() || name.front() == '.' || name.size() > kMaxName || !safe_chars)
    deck.fail(key, "expected a name of 1 to " + std::to_string(kMaxName) +
                       " letters, digits and _ - . + not starting with '.' (it names the output files), got '" +
                       name + "'");
}

void check_output_dir(const Deck& deck, const std::string& dir) {
  constexpr size_t kMaxComponent = 255, kMaxPath = 3800;
  bool long_component = false;
  for (const auto& part : std::filesystem::path(dir)) long_component |= part.string().size() > kMaxComponent;
  if (dir.empty() || dir.size() > kMaxPath || long_component)
    deck.fail("output.dir", "expected a directory path of at most " + std::to_string(kMaxPath) +
                                " bytes with no name in it longer than 255 bytes");
}

// Limits on the step and output count: past them a run never ends.
void check_step_bounds(const Deck& deck, const RunConfig& cfg) {
  constexpr double kMaxSteps = 1e9, kMaxOutputs = 1e5;
  if (cfg.dt_max > 0 && cfg.t_end / cfg.dt_max > kMaxSteps)
    deck.fail("numerics.dt_max", "expected a bound that allows problem.t_end in at most " + number(kMaxSteps) +
                                     " steps (t_end / dt_max = " + number(cfg.t_end / cfg.dt_max) + ")");
  if (cfg.output.dt > 0 && cfg.t_end / cfg.output.dt > kMaxOutputs)
    deck.fail("output.dt", "expected at most " + number(kMaxOutputs) + " snapshots (t_end / output.dt = " +
                               number(cfg.t_end / cfg.output.dt) + "); write fewer, larger intervals");
}

}  // namespace

RunConfig make_run_config(Deck& deck) {
  RunConfig cfg;
  cfg.name = deck.string("problem.name");
  cfg.t_end = deck.real("problem.t_end");
  cfg.max_steps = deck.integer("problem.max_steps");
  cfg.wall_time = deck.real("problem.wall_time");
  read_gas(deck, cfg);
  read_mesh(deck, cfg);
  read_granular(deck, cfg);
  read_refinement(deck, cfg);
  read_boundaries(deck, cfg);
  check_geometry(deck, cfg);
  read_initial(deck, cfg);
  read_nonreflecting_targets(deck, cfg);

  cfg.reconstruction = deck.string("numerics.reconstruction") == "muscl" ? Reconstruction::Muscl
                                                                          : Reconstruction::FirstOrder;
  const std::string lim = deck.string("numerics.limiter");
  cfg.muscl.limiter = lim == "minmod" ? Limiter::Minmod : lim == "van_albada" ? Limiter::VanAlbada : Limiter::None;
  cfg.muscl.kappa = deck.real("numerics.kappa");
  cfg.integrator = deck.string("numerics.integrator") == "rk4" ? Integrator::Rk4 : Integrator::SspRk3;
  // 0.8 with bins too, now that the dense-packing dissipation F is part of
  // the signal rate (numerics/cfl.hpp; docs/model.md, "Time step").
  if (!deck.has("numerics.cfl")) deck.set("numerics.cfl", YAML::Node(0.8));
  cfg.cfl = deck.real("numerics.cfl");
  cfg.dt_max = deck.real("numerics.dt_max");

  cfg.output.dir = expand_output_dir(deck.string("output.dir"), [&](const std::string& key) {
    const YAML::Node n = deck.node(key == "name" ? "problem.name" : key);
    if (!n || !n.IsScalar())
      deck.fail("output.dir", "the template names '{" + key + "}', which is not a key with a value in the deck "
                              "(expected {timestamp}, {name} or a deck key such as {granular.bins[0].diameter})");
    return n.Scalar();
  });
  cfg.output.basename = deck.has("output.basename") ? deck.string("output.basename") : "";
  if (cfg.output.basename.empty()) {
    cfg.output.basename = cfg.name;
    deck.set("output.basename", YAML::Node(cfg.name));
  }
  cfg.output.dt = deck.real("output.dt");
  cfg.output.history_every = deck.integer("output.history_every");
  cfg.output.checkpoint_dt = deck.real("output.checkpoint_dt");
  cfg.output.checkpoint_every = deck.integer("output.checkpoint_every");
  cfg.output.log_every = deck.integer("output.log_every");
  cfg.output.edge_alpha = deck.real("output.edge_alpha");
  cfg.output.lifting = deck.has("output.lifting");
  if (cfg.output.lifting) {
    if (cfg.grid.dim < 2 || cfg.granular.bins.n == 0)
      deck.fail("output.lifting", "needs a 2D or 3D mesh with particle bins (heights are along y)");
    cfg.output.lifting_layer_top = deck.real("output.lifting.layer_top");
    cfg.output.lifting_shock_fraction = deck.real("output.lifting.shock_fraction");
  }
  read_blast_diagnostics(deck, cfg);
  cfg.output.force_budget = deck.boolean("output.force_budget");
  if (cfg.output.force_budget && cfg.granular.bins.n == 0)
    deck.fail("output.force_budget", "needs particle bins (granular.bins): it is the bins' force budget");
  if (cfg.output.force_budget && cfg.species.n > 1)
    deck.fail("output.force_budget", "is not available with several gases (gas.species) yet: the drag rates would "
                                     "take one gas's viscosity");
  check_output_name(deck, "problem.name", cfg.name);
  if (cfg.output.basename != cfg.name) check_output_name(deck, "output.basename", cfg.output.basename);
  check_output_dir(deck, cfg.output.dir);
  check_step_bounds(deck, cfg);
  return cfg;
}

}  // namespace grainshock
