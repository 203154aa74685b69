#include "grainshock/io/field_descriptions.hpp"

#include <map>
#include <stdexcept>

namespace grainshock {

namespace {

// "bin3.theta" -> ("bin3", "theta"); the bin part is empty for other names.
std::pair<std::string, std::string> split_bin(const std::string& name) {
  if (name.rfind("bin", 0) != 0) return {"", name};
  const auto dot = name.find('.');
  const std::string number = name.substr(3, dot == std::string::npos ? std::string::npos : dot - 3);
  if (dot == std::string::npos || number.empty() || number.find_first_not_of("0123456789") != std::string::npos)
    return {"", name};
  return {name.substr(0, dot), name.substr(dot + 1)};
}

// Totals over the domain carry the inactive dimensions' unit length or area.
std::string per_inactive(const std::string& units, int dim) {
  if (dim == 3) return units;
  const std::string u = units.find(' ') == std::string::npos ? units : "(" + units + ")";
  return u + (dim == 2 ? "/m" : "/m^2");
}

}  // namespace

Described describe_field(const std::string& name) {
  static const std::map<std::string, Described> gas = {
      {"gas.rho", {"kg/m^3", "gas density (per unit volume of gas)"}},
      {"gas.u", {"m/s", "gas velocity, x component"}},
      {"gas.v", {"m/s", "gas velocity, y component"}},
      {"gas.w", {"m/s", "gas velocity, z component"}},
      {"gas.p", {"Pa", "gas pressure"}},
      {"gas.T", {"K", "gas temperature"}},
      {"solid.alpha_total", {"1", "volume fraction of all particle bins together"}},
  };
  static const std::map<std::string, Described> bin = {
      {"alpha", {"1", "volume fraction of the bin"}},
      {"u", {"m/s", "bin velocity, x component"}},
      {"v", {"m/s", "bin velocity, y component"}},
      {"w", {"m/s", "bin velocity, z component"}},
      {"theta", {"m^2/s^2", "granular temperature Theta of the bin"}},
      {"T", {"K", "grain temperature of the bin"}},
      {"p_s", {"Pa", "kinetic-collisional solids pressure of the bin"}},
      {"p_fric", {"Pa", "solids pressure of the bin including friction"}},
  };
  if (name.rfind("gas.Y_", 0) == 0 && name.size() > 6)
    return {"1", "mass fraction of gas species " + name.substr(6)};
  if (name == "gas.gamma") return {"1", "ratio of specific heats of the local gas mixture"};
  const auto [b, key] = split_bin(name);
  static const std::map<std::string, std::string> force_terms = {
      {"drag", "gas-particle drag K (v_g - v)"},
      {"lift", "Magnus lift"},
      {"archimedes", "the gas pressure gradient, -alpha grad p"},
      {"stress", "intergranular stress (the bin's collisional and frictional pressure)"},
      {"hindrance", "bin-bin drag (particle hindrance) sum_m K_lm (v_m - v)"},
      {"gravity", "gravity"},
  };
  if (!b.empty() && key.rfind("accel_", 0) == 0 && key.size() > 8 && key[key.size() - 2] == '_') {
    const auto term = force_terms.find(key.substr(6, key.size() - 8));
    if (term != force_terms.end())
      return {"m/s^2", b + ": acceleration of the bin's grains from " + term->second + ", " +
                           key.substr(key.size() - 1) + " component (output.force_budget; 0 where the bin is absent)"};
  }
  const auto& table = b.empty() ? gas : bin;
  const auto it = table.find(key);
  if (it == table.end()) throw std::invalid_argument("no description of output field '" + name + "'");
  return b.empty() ? it->second : Described{it->second.units, b + ": " + it->second.description};
}

Described describe_history_column(const std::string& name, int dim) {
  static const std::map<std::string, Described> plain = {
      {"step", {"1", "time step number"}},
      {"time", {"s", "simulated time"}},
      {"dt", {"s", "the step just taken (0 in the first row)"}},
      {"retried_steps", {"1", "steps retried with a smaller dt so far"}},
      {"mesh.blocks", {"1", "blocks on the mesh (with mesh.max_level > 0)"}},
      {"mesh.cells", {"1", "interior cells on the mesh, all levels (with mesh.max_level > 0)"}},
      {"mesh.finest_level", {"1", "finest refinement level present (with mesh.max_level > 0)"}},
      {"mesh.fallback_cells",
       {"1", "coarse cells whose prolonged children took the coarse state at a regrid because a prolonged state "
             "was not admissible, so far (with mesh.adapt)"}},
      {"granular_shock_radius",
       {"m", "largest x (the radius on curvilinear meshes) where the total solids fraction exceeds output.shock_alpha: "
             "the granular shock front (nan: nowhere)"}},
      {"contact_radius",
       {"m", "largest x (radius) inside the granular shock where the total solids fraction is at most "
             "output.contact_alpha: the cavity's edge, where the driving gas meets the particles (nan: no shock, or "
             "no cavity inside it)"}},
      {"ejecta_height",
       {"m", "height above output.surface_height of the highest cell on the line x = output.blast_center[0] whose "
             "total solids fraction exceeds output.edge_alpha: the ejecta front (0: none above the surface)"}},
      {"tic_lifted",
       {"1", "total incombustible content of the dust above output.lifting.layer_top: rock mass / (rock + coal) "
             "mass of the bins marked kind rock or coal (nan: none lifted)"}},
  };
  static const std::map<std::string, Described> totals = {
      {"mass", {"kg", "total mass of gas and particles"}},
      {"momentum_x", {"kg m/s", "total momentum of gas and particles, x"}},
      {"momentum_y", {"kg m/s", "total momentum of gas and particles, y"}},
      {"momentum_z", {"kg m/s", "total momentum of gas and particles, z"}},
      {"energy", {"J", "total energy: gas, granular (kinetic, pseudo-thermal, internal)"}},
      {"solid.clipped_mass", {"kg", "particle mass added back where a stage left it negative, so far"}},
  };
  static const std::map<std::string, Described> bin = {
      {"mass", {"kg", "mass of the bin"}},
      {"u_mean", {"m/s", "mass-weighted mean x velocity of the bin"}},
      {"x_min", {"m", "smallest x where the bin's volume fraction exceeds output.edge_alpha (nan: nowhere)"}},
      {"x_max", {"m", "largest x where the bin's volume fraction exceeds output.edge_alpha (nan: nowhere)"}},
      {"lifted_mass", {"kg", "mass of the bin in cells above output.lifting.layer_top"}},
  };
  if (const auto p = plain.find(name); p != plain.end()) return p->second;
  if (const auto t = totals.find(name); t != totals.end())
    return {per_inactive(t->second.units, dim), t->second.description};
  for (const std::string stem : {"granular_shock_radius_", "contact_radius_"})
    if (name.rfind(stem, 0) == 0 && name.size() > stem.size() + 3 && name.compare(name.size() - 3, 3, "deg") == 0) {
      const std::string angle = name.substr(stem.size(), name.size() - stem.size() - 3);
      const Described along = plain.at(stem.substr(0, stem.size() - 1));
      return {along.units, "along the ray from output.blast_center at " + angle +
                               " degrees from +x towards +y, " +
                               (stem[0] == 'g' ? "the largest distance where the total solids fraction exceeds "
                                                 "output.shock_alpha: the granular shock front (nan: nowhere)"
                                               : "the largest distance inside the granular shock where the total "
                                                 "solids fraction is at most output.contact_alpha: the cavity's edge "
                                                 "(nan: no shock, or no cavity inside it)")};
    }
  if (name.rfind("gas.mass_", 0) == 0 && name.size() > 9)
    return {per_inactive("kg", dim), "mass of gas species " + name.substr(9)};
  const auto [b, key] = split_bin(name);
  const auto it = bin.find(key);
  if (b.empty() || it == bin.end()) throw std::invalid_argument("no description of history column '" + name + "'");
  const bool total = key == "mass" || key == "lifted_mass";
  return {total ? per_inactive(it->second.units, dim) : it->second.units, b + ": " + it->second.description};
}

}  // namespace grainshock
