#pragma once
// The mesh of one run: the block tree, one block slot per leaf (slot = the
// leaf's place along the Morton curve), each slot's box and device
// geometry, and what the exchange between blocks needs on the device: who
// lies across each face, edge and corner of a block (ghost fill), and which
// coarse faces take their flux from finer blocks (flux correction). Rebuilt
// as a whole when the tree changes. Knows nothing of what the cells hold.
#include <Kokkos_Core.hpp>
#include <vector>

#include "grainshock/mesh/block_grid.hpp"
#include "grainshock/mesh/block_tree.hpp"
#include "grainshock/mesh/boundary.hpp"
#include "grainshock/mesh/geometry.hpp"

namespace grainshock {

// What lies across offset o of a block (o indexes {-1,0,1}^3 as
// (ox+1) + 3 (oy+1) + 9 (oz+1); 13 is the block itself).
enum NeighborKind : int { kNoNeighbor = -1, kSameLevel = 0, kCoarser = 1, kFiner = 2 };

KOKKOS_INLINE_FUNCTION int offset_index(int ox, int oy, int oz) { return (ox + 1) + 3 * (oy + 1) + 9 * (oz + 1); }

struct BlockNeighbors {
  Kokkos::View<int* [27]> kind;     // (block, offset) NeighborKind
  Kokkos::View<int* [27][8]> slot;  // same level, coarser: [0]; finer: per child cx + 2 cy + 4 cz (-1: none)
};

// One coarse face whose flux the 2^(dim-1) finer faces across it replace:
// the coarse block and its face (local indices, face i = lower face of cell
// i), the fine block and the first of its faces there (the others follow
// along the tangential directions).
struct CoarseFineFace {
  int coarse = 0, fine = 0, dir = 0;
  int coarse_face[3] = {0, 0, 0};  // (i, j, k)
  int fine_face[3] = {0, 0, 0};
};

// The box of the block at `loc` on the root grid `root` (host only).
BlockBox block_box(const BlockGrid& root, const LogicalLocation& loc);

class Mesh {
 public:
  // The root grid refined as `tree` says (tree.root_blocks() must match the grid's).
  Mesh(const BlockGrid& root, const BoundarySet& bc, BlockTree tree);
  // The root grid unrefined, with room for max_level levels.
  static BlockTree root_tree(const BlockGrid& root, const BoundarySet& bc, int max_level);

  const BlockGrid& grid() const { return grid_; }  // shape; num_blocks() = leaves
  const BlockTree& tree() const { return tree_; }
  const BoundarySet& boundary() const { return bc_; }
  const std::vector<BlockBox>& boxes() const { return boxes_; }
  const BlockGeometry& geometry() const { return geometry_; }
  const BlockNeighbors& neighbors() const { return neighbors_; }
  Kokkos::View<const CoarseFineFace*> coarse_fine_faces(int dir) const { return coarse_fine_[dir]; }
  int num_coarse_fine_faces(int dir) const { return static_cast<int>(coarse_fine_[dir].extent(0)); }
  // Whether any two blocks differ in level.
  bool multilevel() const { return multilevel_; }
  // Cell size along d on the finest level present.
  double finest_dx(int d) const;

  // Changes the tree by one adaptation (BlockTree::adapt) and rebuilds the
  // rest; returns where each new block's data comes from.
  std::vector<BlockTree::Origin> adapt(const std::vector<int>& flags);

 private:
  void rebuild();

  BlockGrid grid_;
  BoundarySet bc_;
  BlockTree tree_;
  std::vector<BlockBox> boxes_;
  BlockGeometry geometry_;
  BlockNeighbors neighbors_;
  Kokkos::View<CoarseFineFace*> coarse_fine_[3];
  bool multilevel_ = false;
};

}  // namespace grainshock
