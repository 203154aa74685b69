#include "grainshock/core/deck_schema.hpp"

#include <sstream>

namespace grainshock {

namespace {

KeySpec key(std::string path, KeyType type, std::string doc) {
  KeySpec k;
  k.path = std::move(path);
  k.type = type;
  k.doc = std::move(doc);
  return k;
}

struct SchemaBuilder {
  std::vector<KeySpec> keys;
  KeySpec& add(std::string path, KeyType type, std::string doc) {
    keys.push_back(key(std::move(path), type, std::move(doc)));
    return keys.back();
  }
  KeySpec& section(std::string path, std::string doc, bool required = false) {
    KeySpec& k = add(std::move(path), KeyType::Section, std::move(doc));
    k.required = required;
    return k;
  }
  KeySpec& real(std::string path, std::string def, double lo, double hi, std::string doc,
                bool lo_exclusive = false) {
    KeySpec& k = add(std::move(path), KeyType::Real, std::move(doc));
    k.default_yaml = std::move(def);
    k.min = lo;
    k.max = hi;
    k.min_exclusive = lo_exclusive;
    return k;
  }
  KeySpec& integer(std::string path, std::string def, double lo, double hi, std::string doc) {
    KeySpec& k = add(std::move(path), KeyType::Int, std::move(doc));
    k.default_yaml = std::move(def);
    k.min = lo;
    k.max = hi;
    return k;
  }
  KeySpec& choice(std::string path, std::string def, std::vector<std::string> choices,
                  std::string doc) {
    KeySpec& k = add(std::move(path), KeyType::Choice, std::move(doc));
    k.default_yaml = std::move(def);
    k.choices = std::move(choices);
    return k;
  }
  KeySpec& string(std::string path, std::string def, std::string doc) {
    KeySpec& k = add(std::move(path), KeyType::String, std::move(doc));
    k.default_yaml = std::move(def);
    return k;
  }
  KeySpec& boolean(std::string path, std::string def, std::string doc) {
    KeySpec& k = add(std::move(path), KeyType::Bool, std::move(doc));
    k.default_yaml = std::move(def);
    return k;
  }
  KeySpec& list(std::string path, KeyType type, int min_len, int max_len, double lo, double hi,
                std::string doc) {
    KeySpec& k = add(std::move(path), type, std::move(doc));
    k.min_len = min_len;
    k.max_len = max_len;
    k.min = lo;
    k.max = hi;
    return k;
  }

  // A gas state: density or temperature (exactly one), pressure, velocity.
  void gas_state(const std::string& p, const std::string& what, bool p_required = true) {
    real(p + ".rho", "", 0, 1e300, "gas density of " + what + " [kg/m^3] (give rho or T)", true);
    real(p + ".T", "", 0, 1e300, "gas temperature of " + what + " [K] (give rho or T)", true);
    real(p + ".p", "", 0, 1e300, "gas pressure of " + what + " [Pa]", true).required = p_required;
    real(p + ".u", "0", -1e300, 1e300, "gas x-velocity of " + what + " [m/s]");
    real(p + ".v", "0", -1e300, 1e300, "gas y-velocity of " + what + " [m/s]");
    real(p + ".w", "0", -1e300, 1e300, "gas z-velocity of " + what + " [m/s]");
    list(p + ".mass_fractions", KeyType::RealMap, 0, 1000, 0, 1,
         "gas composition of " + what + ": mass fraction per gas.species name, summing to 1 (default: all "
         "gas.default_species; species not named are 0)");
    add(p + ".bins", KeyType::SectionList,
        "particle state of " + what + ", one entry per granular.bins entry, in order (default: no particles)");
    const std::string b = p + ".bins[]";
    real(b + ".alpha", "0", 0, 1, "volume fraction of the bin");
    real(b + ".u", "0", -1e300, 1e300, "bin x-velocity [m/s]");
    real(b + ".v", "0", -1e300, 1e300, "bin y-velocity [m/s]");
    real(b + ".w", "0", -1e300, 1e300, "bin z-velocity [m/s]");
    real(b + ".theta", "0", 0, 1e300, "granular temperature Theta [m^2/s^2]");
    real(b + ".T", "", 0, 1e300, "bin temperature [K] (default: the gas temperature)", true);
  }
};

std::vector<KeySpec> build_schema() {
  SchemaBuilder s;
  const std::vector<std::string> bc = {"outflow", "reflecting", "inflow", "periodic", "axis", "nonreflecting"};

  s.section("problem", "what is run and for how long", true);
  s.string("problem.name", "run", "name of the run; default output basename");
  s.real("problem.t_end", "", 0, 1e300, "end time [s]", true).required = true;
  s.integer("problem.max_steps", "0", 0, 1e15, "stop after this many steps (0: no limit)");
  s.real("problem.wall_time", "0", 0, 1e300,
         "wall-clock seconds after which the run writes a checkpoint and stops cleanly, for batch jobs (0: no limit)");

  s.section("mesh", "domain and blocks", true);
  s.integer("mesh.dim", "", 1, 3, "number of space dimensions").required = true;
  s.choice("mesh.geometry", "cartesian", {"cartesian", "cylindrical", "spherical", "axisymmetric"},
           "coordinate system: cartesian (1-3D), cylindrical or spherical (1D, x = r), axisymmetric (2D r-z, "
           "x = r, y = z); curvilinear meshes need mesh.lower[0] >= 0 and the axis boundary at r = 0");
  s.list("mesh.cells", KeyType::IntList, 1, 3, 1, 1e9, "cells per dimension (one entry per dimension)")
      .required = true;
  s.list("mesh.block_cells", KeyType::IntList, 1, 3, 1, 1e9,
         "interior cells per block per dimension; must divide mesh.cells (default: mesh.cells, one block)");
  s.list("mesh.lower", KeyType::RealList, 1, 3, -1e300, 1e300, "lower domain corner [m]").required = true;
  s.list("mesh.upper", KeyType::RealList, 1, 3, -1e300, 1e300, "upper domain corner [m]").required = true;
  s.integer("mesh.max_level", "0", 0, 12,
            "block AMR: refinement levels above the root grid (0: one uniform level); each level halves the cell "
            "size, and blocks that touch differ by at most one level");
  s.add("mesh.refine", KeyType::SectionList,
        "refinement zones: blocks that overlap a zone are kept at its level at least (shapes as in "
        "initial.regions)");
  s.choice("mesh.refine[].shape", "", {"halfspace", "box", "sphere", "cylinder"}, "zone shape").required = true;
  s.choice("mesh.refine[].axis", "x", {"x", "y", "z"}, "halfspace: normal axis; cylinder: its axis");
  s.choice("mesh.refine[].side", "below", {"below", "above"}, "halfspace: the side of `position` the zone covers");
  s.real("mesh.refine[].position", "", -1e300, 1e300, "halfspace: plane position [m]");
  s.list("mesh.refine[].lower", KeyType::RealList, 1, 3, -1e300, 1e300, "box: lower corner [m]");
  s.list("mesh.refine[].upper", KeyType::RealList, 1, 3, -1e300, 1e300, "box: upper corner [m]");
  s.list("mesh.refine[].center", KeyType::RealList, 1, 3, -1e300, 1e300, "sphere, cylinder: centre [m]");
  s.real("mesh.refine[].radius", "", 0, 1e300, "sphere, cylinder: radius [m]", true);
  s.real("mesh.refine[].length", "", 0, 1e300, "cylinder: length along its axis [m] (default: unbounded)", true);
  s.integer("mesh.refine[].level", "", 1, 12, "the level blocks in the zone are kept at (up to mesh.max_level)")
      .required = true;
  s.section("mesh.adapt", "adaptive refinement: criteria evaluated every `every` steps").only_if_given = true;
  s.integer("mesh.adapt.every", "4", 1, 1e9,
            "steps between regrids (a feature moves at most every x CFL cells between two: keep buffer above that)");
  s.integer("mesh.adapt.buffer", "2", 0, 64,
            "cells around a flagged cell that are refined too (across block boundaries; at most mesh.block_cells)");
  s.add("mesh.adapt.criteria", KeyType::SectionList,
        "refinement criteria: a block refines where any criterion exceeds its refine threshold in or within "
        "buffer cells of it, and coarsens where every criterion is below its derefine threshold (and no zone "
        "holds it)");
  s.string("mesh.adapt.criteria[].field", "",
           "the field: gas.rho, gas.p, solid.alpha_total (all bins), binN.alpha (N = 1, 2, ...), or gas.Y_NAME "
           "(several gases: a species other than the default)")
      .required = true;
  s.choice("mesh.adapt.criteria[].method", "loehner", {"loehner", "gradient", "value"},
           "loehner: Loehner's normalised second difference (0..1; refine ~0.8, derefine ~0.2); gradient: the "
           "largest change per cell |q+ - q-|/2 (field units); value: the field itself (field units)");
  s.real("mesh.adapt.criteria[].refine", "", -1e300, 1e300, "refine where the indicator exceeds this").required = true;
  s.real("mesh.adapt.criteria[].derefine", "", -1e300, 1e300,
         "coarsen where the indicator stays below this (default: half the refine threshold)", true);
  s.integer("mesh.adapt.criteria[].max_level", "", 1, 12,
            "the finest level this criterion refines to; it neither refines nor holds blocks finer than that "
            "(default: mesh.max_level)");

  s.section("boundary", "boundary condition per domain face");
  for (const char* face : {"x_lower", "x_upper", "y_lower", "y_upper", "z_lower", "z_upper"}) {
    const std::string f = std::string("boundary.") + face;
    s.choice(f, "outflow", bc,
             std::string("condition at the ") + face +
                 " face: outflow (zero gradient), reflecting (symmetry wall), inflow (fixed state), "
                 "periodic (both faces of the axis), axis (r = 0 of a curvilinear mesh: symmetric ghosts, "
                 "a face of zero area), nonreflecting (characteristic: leaving waves pass, entering ones come "
                 "from the target state; bins zero gradient)");
    s.section(f + "_target", std::string("target gas state of a nonreflecting ") + face +
                                 " face (default: initial.state)")
        .only_if_given = true;
    s.gas_state(f + "_target", std::string("the target at ") + face);
    s.section(f + "_inflow", std::string("fixed gas state for an inflow ") + face + " face")
        .only_if_given = true;
    s.boolean(f + "_inflow.post_shock", "false",
              "use the post-shock state of initial.shock instead of an explicit state");
    // Pressure is checked when the face is inflow without post_shock.
    s.gas_state(f + "_inflow", std::string("the inflow at ") + face, false);
  }

  s.real("boundary.nonreflecting_relaxation", "0.25", 0, 10,
         "nonreflecting faces: sigma of the entering acoustic wave, which pulls the mean state to the target "
         "over ~L/(sigma c) (Poinsot-Lele; 0: never, pure zero gradient for that wave)");

  s.section("gas", "ideal-gas properties");
  s.real("gas.gamma", "", 1.0, 3.0, "ratio of specific heats (default 1.4; with gas.species give it per species)",
         true);
  s.real("gas.molecular_weight", "", 0, 1e3,
         "molecular weight [kg/mol] (default 0.0289647, air; with gas.species give it per species)", true);
  s.add("gas.species", KeyType::SectionList,
        "several ideal gases (absent: one gas, gas.gamma and gas.molecular_weight); states give their mass "
        "fractions (docs/model.md, \"Several gases\"); at most 8");
  s.string("gas.species[].name", "", "the species' name, used in mass_fractions and the output fields").required = true;
  s.real("gas.species[].gamma", "", 1.0, 3.0, "ratio of specific heats", true).required = true;
  s.real("gas.species[].molecular_weight", "", 0, 1e3, "molecular weight [kg/mol]", true).required = true;
  s.real("gas.species[].viscosity", "", 0, 1e300, "dynamic viscosity [Pa s] (default: gas.viscosity)", true);
  s.real("gas.species[].conductivity", "", 0, 1e300, "thermal conductivity [W/(m K)] (default: gas.conductivity)",
         true);
  s.string("gas.default_species", "",
           "with gas.species: the species a state without mass_fractions holds (required there)");
  s.choice("gas.interface", "quasi_conservative", {"quasi_conservative", "conservative"},
           "with gas.species: quasi_conservative advects 1/(gamma-1), keeping p and u uniform across a material "
           "interface; conservative takes gamma from the mass fractions (pressure oscillates there; for comparison)");

  s.real("gas.viscosity", "1.8e-5", 0, 1e300, "dynamic viscosity [Pa s] (drag, heat transfer, PTE)", true);
  s.real("gas.conductivity", "0.026", 0, 1e300, "thermal conductivity [W/(m K)] (heat transfer)", true);

  s.section("granular", "particle bins and the granular model (absent: gas only)").only_if_given = true;
  s.add("granular.bins", KeyType::SectionList, "particle bins, each with its own material; at most 16").required = true;
  s.string("granular.bins[].name", "", "label used in logs (fields are named bin1, bin2, ... in deck order)");
  s.real("granular.bins[].diameter", "", 0, 1, "grain diameter [m]", true).required = true;
  s.real("granular.bins[].density", "", 0, 1e6, "grain material density [kg/m^3]", true).required = true;
  s.real("granular.bins[].restitution", "0.9", 0, 1, "coefficient of restitution e");
  s.real("granular.bins[].cv", "1000", 0, 1e6, "specific heat of the grain material [J/(kg K)]", true);
  s.choice("granular.bins[].kind", "unmarked", {"unmarked", "coal", "rock"},
           "coal (combustible) or rock (incombustible): with output.lifting, history.csv gets tic_lifted, the "
           "rock share of the marked dust above the layer top");
  s.real("granular.alpha_max_single", "0.65", 0, 1, "packing limit of one size (Yu-Standish mixes it)", true);
  s.choice("granular.radial_distribution", "lebowitz", {"lebowitz", "carnahan_starling"},
           "radial distribution function g0");
  s.section("granular.friction", "Johnson-Jackson frictional pressure");
  s.boolean("granular.friction.enabled", "true", "add frictional pressure above alpha_c");
  s.real("granular.friction.coefficient", "0.1", 0, 1e300, "Fr [Pa]");
  s.real("granular.friction.alpha_c", "0.5", 0, 1, "total solids fraction where friction starts");
  s.real("granular.friction.delta", "1e-3", 0, 1, "floor of (alpha_max - alpha_t) in the friction law", true);
  s.section("granular.dense_packing", "stabilisation of AUSM+-up near the packing limit (HO16)");
  s.boolean("granular.dense_packing.dissipation", "true", "extra mass-flux dissipation F");
  s.boolean("granular.dense_packing.modification", "true", "packing-dependent Kp, Ku, sigma (G)");
  s.choice("granular.dense_packing.dissipation_onset", "friction", {"friction", "none"},
           "friction: F only on faces where the larger total solids fraction exceeds the friction onset alpha_c "
           "(where G acts too); none: F at any alpha, the literal form (a resting layer's top then creeps "
           "upward)");
  s.section("granular.terms", "which coupling terms a scene turns on");
  s.boolean("granular.terms.drag", "true", "gas-particle drag (Gidaspow)");
  s.boolean("granular.terms.bin_drag", "true", "particle-particle drag between bins (Syamlal)");
  s.boolean("granular.terms.heat_transfer", "true", "gas-particle convective heat transfer (Gunn)");
  s.boolean("granular.terms.pte", "true",
            "pseudo-thermal energy sources; false: the zero-granular-temperature model (Theta = 0)");
  s.boolean("granular.terms.gravity", "false", "gravity on gas and particles");
  s.boolean("granular.terms.lift", "true", "Magnus lift C_l alpha rho_g (v_g - v_s) x curl v_g (2D and 3D; none in 1D)");
  s.real("granular.lift_coefficient", "0.5", 0, 10, "lift coefficient C_l");
  s.real("granular.free_surface_alpha", "1e-6", 0, 1,
         "below this volume fraction on either side of a face a bin's pressure fades from that face's momentum "
         "flux (the free surface of a cloud or layer, docs/model.md)");
  s.list("granular.gravity", KeyType::RealList, 1, 3, -1e300, 1e300, "gravitational acceleration [m/s^2] per dimension");

  s.section("numerics", "discretisation");
  s.choice("numerics.reconstruction", "muscl", {"muscl", "first_order"},
           "face states: MUSCL on primitives, or cell values (first order)");
  s.choice("numerics.limiter", "minmod", {"minmod", "van_albada", "none"},
           "slope limiter for MUSCL (none: the unlimited kappa scheme, for smooth problems only)");
  s.real("numerics.kappa", "0.3333333333333333", -1, 0.9, "MUSCL kappa (1/3: third-order upwind-biased slope)");
  s.choice("numerics.riemann_solver", "hllc", {"hllc"}, "gas Riemann solver");
  s.choice("numerics.integrator", "ssprk3", {"ssprk3", "rk4"},
           "time integrator: SSP-RK3 (Shu-Osher), or classical fourth-order RK");
  s.real("numerics.cfl", "", 0.01, 1, "Courant number (default 0.8)");
  s.real("numerics.dt_max", "0", 0, 1e300, "upper bound on the time step [s] (0: none)");

  s.section("initial", "initial condition", true);
  s.section("initial.state", "background gas state filling the domain", true);
  s.gas_state("initial.state", "the background");
  s.section("initial.shock", "a planar gas shock given by its Mach number into the background state")
      .only_if_given = true;
  s.real("initial.shock.mach", "", 1, 1e3, "shock Mach number relative to the gas ahead", true)
      .required = true;
  s.real("initial.shock.position", "", -1e300, 1e300, "shock position along its axis [m]").required = true;
  s.choice("initial.shock.axis", "x", {"x", "y", "z"}, "axis the shock travels along");
  s.choice("initial.shock.direction", "positive", {"positive", "negative"},
           "direction of travel; the shocked gas lies behind");
  s.boolean("initial.hydrostatic", "",
            "start the gas in isothermal hydrostatic balance, p = p_state exp(g . (x - reference)/(R T)) "
            "(default: true when granular.terms.gravity is on)");
  s.list("initial.hydrostatic_reference", KeyType::RealList, 1, 3, -1e300, 1e300,
         "point where the given gas pressures hold (default: mesh.lower, the floor)");
  s.add("initial.regions", KeyType::SectionList,
        "regions painted over the background, in order (later regions win)");
  s.choice("initial.regions[].shape", "", {"halfspace", "box", "sphere", "cylinder"}, "region shape").required = true;
  s.choice("initial.regions[].axis", "x", {"x", "y", "z"},
           "halfspace: normal axis; cylinder: the cylinder's axis (y is the symmetry axis in axisymmetric r-z)");
  s.choice("initial.regions[].side", "below", {"below", "above"},
           "halfspace: the side of `position` the region covers");
  s.real("initial.regions[].position", "", -1e300, 1e300, "halfspace: plane position [m]");
  s.list("initial.regions[].lower", KeyType::RealList, 1, 3, -1e300, 1e300, "box: lower corner [m]");
  s.list("initial.regions[].upper", KeyType::RealList, 1, 3, -1e300, 1e300, "box: upper corner [m]");
  s.list("initial.regions[].center", KeyType::RealList, 1, 3, -1e300, 1e300, "sphere, cylinder: centre [m]");
  s.real("initial.regions[].radius", "", 0, 1e300,
         "sphere, cylinder: radius [m] (a sphere with a state and an energy may omit it: see energy)", true);
  s.real("initial.regions[].length", "", 0, 1e300, "cylinder: length along its axis, centred on center [m] (default: "
         "unbounded)", true);
  s.real("initial.regions[].energy", "", 0, 1e300,
         "a charge [J; per unit length in 1D cylindrical and 2D planar, per unit area in 1D planar]: without a "
         "state, added as gas internal energy spread evenly over the region's cells; with a state and no radius, "
         "a sphere (or circle) of that gas whose internal energy p V/(gamma-1) is this energy", true);
  s.real("initial.regions[].tnt_mass", "", 0, 1e300,
         "the charge's energy given as a TNT mass [kg], at 4.184e6 J per kg of TNT (units as for energy)", true);
  s.section("initial.regions[].state", "gas state inside the region (omit for a charge that adds energy)");
  s.gas_state("initial.regions[].state", "the region");

  s.section("output", "files written");
  s.string("output.dir", "output", "directory for all output (created if missing)");
  s.string("output.basename", "", "file name stem (default: problem.name)");
  s.real("output.dt", "0", 0, 1e300, "simulated time between field outputs [s] (0: first and last only)");
  s.integer("output.history_every", "10", 1, 1e9, "steps between rows of history.csv");
  s.section("output.lifting", "dust-lifting heights per output time (2D/3D with bins): NAME.lifting.NNNNN.csv")
      .only_if_given = true;
  s.real("output.lifting.layer_top", "", -1e300, 1e300, "initial top of the dust layer along y [m]").required = true;
  s.real("output.lifting.shock_fraction", "0.05", 0, 1e3,
         "the gas shock is the largest x where p exceeds the initial background pressure by this fraction");
  s.boolean("output.force_budget", "false",
            "snapshots gain each bin's acceleration from drag, lift, archimedes (the gas pressure gradient), stress "
            "(intergranular), hindrance (bin-bin drag) and gravity: binN.accel_TERM_x (_y, _z); needs bins and one gas");
  s.real("output.checkpoint_dt", "0", 0, 1e300,
         "simulated time between checkpoints [s] (0: none; SIGINT/SIGTERM and problem.wall_time always write one)");
  s.integer("output.checkpoint_every", "0", 0, 1e15, "steps between checkpoints (0: none)");
  s.integer("output.log_every", "100", 1, 1e9, "steps between log lines when not on a terminal");
  s.real("output.edge_alpha", "5e-5", 0, 1,
         "volume fraction that marks a cloud edge (binN.x_min, binN.x_max; the total solids fraction for "
         "contact_radius)", true);
  s.real("output.shock_alpha", "0", 0, 1,
         "total solids fraction that marks the granular shock front: history.csv gets granular_shock_radius "
         "(the largest distance from output.blast_center along a ray where the total exceeds it) and "
         "contact_radius (the largest distance inside that front where the total is at most output.contact_alpha: "
         "the cavity's edge); in 1D along +x (the radius on curvilinear meshes), in 2D one pair of columns per "
         "output.blast_rays angle; 0: neither");
  s.real("output.contact_alpha", "", 0, 1,
         "total solids fraction at or below which a cell inside the granular shock is in the cavity (contact_radius; "
         "default: output.edge_alpha); between the cavity's dust haze and the compacted shell");
  s.list("output.blast_center", KeyType::RealList, 1, 3, -1e300, 1e300,
         "where the rays of granular_shock_radius and contact_radius start [m] (default: the origin; in 2D give "
         "the charge's centre)");
  s.list("output.blast_rays", KeyType::RealList, 1, 8, -180, 180,
         "2D: the rays' directions in degrees from +x towards +y (in r-z, 90 is up the axis and -90 down it); "
         "columns granular_shock_radius_<angle>deg and contact_radius_<angle>deg (default [0])");
  s.real("output.surface_height", "", -1e300, 1e300,
         "2D: y of the initial granular surface [m]: history.csv gets ejecta_height, the height above it of the "
         "highest cell on the vertical line x = output.blast_center[0] (the axis in r-z) whose total solids "
         "fraction exceeds output.edge_alpha (0 while none)");
  return std::move(s.keys);
}

std::string type_name(const KeySpec& k) {
  switch (k.type) {
    case KeyType::Bool: return "bool";
    case KeyType::Int: return "integer";
    case KeyType::Real: return "real";
    case KeyType::String: return "string";
    case KeyType::Choice: return "one of";
    case KeyType::IntList: return "list of integers";
    case KeyType::RealList: return "list of reals";
    case KeyType::Section: return "section";
    case KeyType::SectionList: return "list of sections";
    case KeyType::RealMap: return "map of names to reals";
  }
  return "?";
}

}  // namespace

const std::vector<KeySpec>& deck_schema() {
  static const std::vector<KeySpec> schema = build_schema();
  return schema;
}

const KeySpec* find_key(const std::string& path) {
  for (const auto& k : deck_schema())
    if (k.path == path) return &k;
  return nullptr;
}

std::string deck_reference_markdown() {
  std::ostringstream out;
  out << "# Deck key reference\n\n"
      << "Generated by `grainshock --keys` from the schema in `src/core/deck_schema.cpp`; "
      << "do not edit by hand. Units are SI. `[]` marks an element of a list.\n\n"
      << "| key | type | default | range | meaning |\n|---|---|---|---|---|\n";
  for (const auto& k : deck_schema()) {
    std::string type = type_name(k);
    if (k.type == KeyType::Choice) {
      type += " ";
      for (size_t i = 0; i < k.choices.size(); ++i) type += (i ? ", " : "") + k.choices[i];
    }
    std::string def = k.required ? "**required**" : (k.default_yaml.empty() ? "-" : "`" + k.default_yaml + "`");
    std::string range = "-";
    if (k.type == KeyType::Int || k.type == KeyType::Real || k.type == KeyType::IntList ||
        k.type == KeyType::RealList || k.type == KeyType::RealMap) {
      std::ostringstream r;
      if (k.min > -1e299) r << (k.min_exclusive ? "> " : ">= ") << k.min;
      if (k.max < 1e299) r << (k.min > -1e299 ? ", " : "") << "<= " << k.max;
      if (!r.str().empty()) range = r.str();
    }
    out << "| `" << k.path << "` | " << type << " | " << def << " | " << range << " | " << k.doc << " |\n";
  }
  return out.str();
}

}  // namespace grainshock
