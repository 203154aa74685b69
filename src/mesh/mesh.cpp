#include "grainshock/mesh/mesh.hpp"

#include <stdexcept>
#include <utility>

namespace grainshock {

namespace {

bool periodic_along(const BoundarySet& bc, int d) {
  return bc.kind[d][0] == BoundaryKind::Periodic && bc.kind[d][1] == BoundaryKind::Periodic;
}

}  // namespace

BlockBox block_box(const BlockGrid& g, const LogicalLocation& loc) {
  BlockBox box;
  box.level = loc.level;
  const double scale = 1.0 / static_cast<double>(1LL << loc.level);
  for (int d = 0; d < 3; ++d) {
    box.lx[d] = loc.lx[d];
    if (d < g.dim) {
      box.dx[d] = g.dx[d] * scale;
      box.lower[d] = g.lower[d] + static_cast<double>(loc.lx[d]) * g.cells[d] * box.dx[d];
    } else {
      box.dx[d] = g.dx[d];
      box.lower[d] = g.lower[d];
    }
  }
  return box;
}

BlockTree Mesh::root_tree(const BlockGrid& root, const BoundarySet& bc, int max_level) {
  const std::array<int, 3> blocks = {root.blocks[0], root.blocks[1], root.blocks[2]};
  const std::array<bool, 3> periodic = {periodic_along(bc, 0), periodic_along(bc, 1), periodic_along(bc, 2)};
  return BlockTree(root.dim, blocks, periodic, max_level);
}

Mesh::Mesh(const BlockGrid& root, const BoundarySet& bc, BlockTree tree) : grid_(root), bc_(bc), tree_(std::move(tree)) {
  for (int d = 0; d < root.dim; ++d)
    if (tree_.root_blocks()[d] != root.blocks[d]) throw std::invalid_argument("Mesh: tree and grid root blocks differ");
  rebuild();
}

double Mesh::finest_dx(int d) const {
  const int finest = tree_.finest_level();
  return d < grid_.dim ? grid_.dx[d] / static_cast<double>(1LL << finest) : grid_.dx[d];
}

std::vector<BlockTree::Origin> Mesh::adapt(const std::vector<int>& flags) {
  auto origins = tree_.adapt(flags);
  rebuild();
  return origins;
}

void Mesh::rebuild() {
  const auto& leaves = tree_.leaves();
  const int nb = tree_.num_leaves();
  grid_.nblocks = nb;
  boxes_.clear();
  multilevel_ = false;
  for (const auto& loc : leaves) {
    boxes_.push_back(block_box(grid_, loc));
    if (loc.level != leaves.front().level) multilevel_ = true;
  }
  geometry_ = make_block_geometry(grid_, boxes_);

  // Neighbour table: every offset in {-1,0,1}^dim, the block itself included.
  neighbors_.kind = Kokkos::View<int* [27]>("mesh::neighbor_kind", nb);
  neighbors_.slot = Kokkos::View<int* [27][8]>("mesh::neighbor_slot", nb);
  auto kind = Kokkos::create_mirror_view(neighbors_.kind);
  auto slot = Kokkos::create_mirror_view(neighbors_.slot);
  const int dim = grid_.dim;
  std::vector<CoarseFineFace> faces[3];
  for (int b = 0; b < nb; ++b)
    for (int oz = -1; oz <= 1; ++oz)
      for (int oy = -1; oy <= 1; ++oy)
        for (int ox = -1; ox <= 1; ++ox) {
          const int o = offset_index(ox, oy, oz);
          kind(b, o) = kNoNeighbor;
          for (int c = 0; c < 8; ++c) slot(b, o, c) = -1;
          const std::array<int, 3> off = {ox, oy, oz};
          bool valid = true;
          for (int d = dim; d < 3; ++d) valid = valid && off[d] == 0;
          if (!valid) continue;
          if (!ox && !oy && !oz) {
            kind(b, o) = kSameLevel;
            slot(b, o, 0) = b;
            continue;
          }
          const NeighborSet n = tree_.neighbors(b, off);
          switch (n.kind) {
            case NeighborSet::Kind::Boundary: break;
            case NeighborSet::Kind::SameLevel:
            case NeighborSet::Kind::Coarser:
              kind(b, o) = n.kind == NeighborSet::Kind::SameLevel ? kSameLevel : kCoarser;
              slot(b, o, 0) = n.leaves.front();
              break;
            case NeighborSet::Kind::Finer: {
              kind(b, o) = kFiner;
              for (int f : n.leaves) {
                int c = 0;
                for (int d = 0; d < dim; ++d) c |= static_cast<int>(leaves[f].lx[d] & 1) << d;
                slot(b, o, c) = f;
                // Faces (one non-zero offset) carry fluxes to correct.
                int dir = -1, nonzero = 0;
                for (int d = 0; d < dim; ++d)
                  if (off[d]) dir = d, ++nonzero;
                if (nonzero != 1) continue;
                const int side = off[dir] > 0;
                const int half[3] = {dim > 0 ? grid_.cells[0] / 2 : 1, dim > 1 ? grid_.cells[1] / 2 : 1,
                                     dim > 2 ? grid_.cells[2] / 2 : 1};
                int range[3];
                for (int d = 0; d < 3; ++d) range[d] = d == dir || d >= dim ? 1 : half[d];
                for (int t2 = 0; t2 < range[2]; ++t2)
                  for (int t1 = 0; t1 < range[1]; ++t1)
                    for (int t0 = 0; t0 < range[0]; ++t0) {
                      const int t[3] = {t0, t1, t2};
                      CoarseFineFace e;
                      e.coarse = b;
                      e.fine = f;
                      e.dir = dir;
                      for (int d = 0; d < 3; ++d) {
                        const int ng = grid_.ghosts(d);
                        if (d == dir) {
                          e.coarse_face[d] = side ? ng + grid_.cells[d] : ng;
                          e.fine_face[d] = side ? ng : ng + grid_.cells[d];
                        } else if (d < dim) {
                          const int child = static_cast<int>(leaves[f].lx[d] & 1);
                          e.coarse_face[d] = ng + child * half[d] + t[d];
                          e.fine_face[d] = ng + 2 * t[d];
                        }
                      }
                      faces[dir].push_back(e);
                    }
              }
              break;
            }
          }
        }
  Kokkos::deep_copy(neighbors_.kind, kind);
  Kokkos::deep_copy(neighbors_.slot, slot);
  for (int d = 0; d < 3; ++d) {
    coarse_fine_[d] = Kokkos::View<CoarseFineFace*>("mesh::coarse_fine_faces", faces[d].size());
    auto h = Kokkos::create_mirror_view(coarse_fine_[d]);
    for (size_t n = 0; n < faces[d].size(); ++n) h(n) = faces[d][n];
    Kokkos::deep_copy(coarse_fine_[d], h);
  }
}

}  // namespace grainshock
