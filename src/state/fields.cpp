#include "grainshock/state/fields.hpp"

namespace grainshock {

std::vector<std::string> VariableLayout::conserved_names() const {
  std::vector<std::string> names = {"gas.mass"};
  const char* axes[3] = {"x", "y", "z"};
  for (int d = 0; d < dim; ++d) names.push_back(std::string("gas.momentum_") + axes[d]);
  names.push_back("gas.energy");
  return names;
}

FieldView make_field(const char* label, const BlockGrid& g, int ncomp) {
  return FieldView(std::string(label), g.num_stored(), ncomp, g.extent(2), g.extent(1), g.extent(0));
}

void SolutionFields::allocate(const BlockGrid& grid, const VariableLayout& layout, bool need_accumulator) {
  const int nc = layout.num_conserved();
  U = make_field("U", grid, nc);
  U0 = make_field("U0", grid, nc);
  dU = make_field("dU", grid, nc);
  W = make_field("W", grid, layout.num_primitive());
  if (need_accumulator) Uacc = make_field("Uacc", grid, nc);
  const bool granular = layout.nbins > 0;
  C = granular ? make_field("closures", grid, layout.num_closures()) : FieldView(std::string("closures_unused"), 0, 0, 0, 0, 0);
  for (int d = 0; d < 3; ++d) {
    const bool active = d < grid.dim;
    flux[d] = active ? make_field("flux", grid, nc) : FieldView(std::string("flux_unused"), 0, 0, 0, 0, 0);
    A[d] = active && layout.needs_face_quantities() ? make_field("face", grid, layout.num_face())
                              : FieldView(std::string("face_unused"), 0, 0, 0, 0, 0);
  }
}

long long SolutionFields::components_per_cell(int dim, const VariableLayout& layout, bool need_accumulator) {
  const long long nc = layout.num_conserved();
  const bool granular = layout.nbins > 0;
  long long n = 3 * nc + layout.num_primitive() + dim * nc;  // U, U0, dU, W, fluxes
  if (need_accumulator) n += nc;
  if (granular) n += layout.num_closures();
  if (layout.needs_face_quantities()) n += dim * layout.num_face();
  return n;
}

long long SolutionFields::allocated_doubles() const {
  long long n = static_cast<long long>(U.span() + U0.span() + Uacc.span() + dU.span() + W.span() + C.span());
  for (int d = 0; d < 3; ++d) n += static_cast<long long>(flux[d].span() + A[d].span());
  return n;
}

}  // namespace grainshock
