#pragma once
// The mesh of one run: the block tree (replicated on every rank), its leaves
// in Morton order split into contiguous ranges, one per rank, and, for this
// rank, its stored blocks: its own blocks (stored index 0..num_blocks()-1,
// in global slot order) and then a halo copy of every block of another rank
// that one of its own touches. For the stored blocks it holds their boxes and
// device geometry; for its own blocks, who lies across each face, edge and
// corner (ghost fill), which coarse faces take their flux from finer blocks
// (flux correction), and what the ranks exchange to fill the halo copies
// (mesh/block_exchange.hpp). Rebuilt as a whole when the tree changes.
// Knows nothing of what the cells hold.
#include <Kokkos_Core.hpp>
#include <array>
#include <map>
#include <set>
#include <vector>

#include "grainshock/mesh/block_exchange.hpp"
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
  Kokkos::View<int* [27][8]> slot;  // stored index; same level, coarser: [0]; finer: per child cx + 2 cy + 4 cz (-1: none)
};

// One coarse face whose flux the 2^(dim-1) finer faces across it replace:
// the coarse block (one of this rank's) and its face (local indices, face i
// = lower face of cell i), the fine block (stored index: its own or a halo
// copy) and the first of its faces there (the others follow along the
// tangential directions).
struct CoarseFineFace {
  int coarse = 0, fine = 0, dir = 0;
  int coarse_face[3] = {0, 0, 0};  // (i, j, k)
  int fine_face[3] = {0, 0, 0};
};

// The box of the block at `loc` on the root grid `root` (host only).
BlockBox block_box(const BlockGrid& root, const LogicalLocation& loc);

class Mesh {
 public:
  // The root grid refined as `tree` says (tree.root_blocks() must match the
  // grid's), its blocks split over the ranks of the run (parallel/communicator.hpp).
  Mesh(const BlockGrid& root, const BoundarySet& bc, BlockTree tree);
  // The root grid unrefined, with room for max_level levels.
  static BlockTree root_tree(const BlockGrid& root, const BoundarySet& bc, int max_level);

  // Shape; num_blocks() = this rank's blocks, num_halo() = its halo copies.
  const BlockGrid& grid() const { return grid_; }
  const BlockTree& tree() const { return tree_; }
  const BoundarySet& boundary() const { return bc_; }
  // The box of every leaf of the tree, in global slot order.
  const std::vector<BlockBox>& boxes() const { return boxes_; }
  // Global slot of stored block b, and its box.
  int global_slot(int b) const { return stored_[b]; }
  const BlockBox& stored_box(int b) const { return boxes_[stored_[b]]; }
  // Global slot of this rank's first block (its blocks are consecutive).
  int first_block() const { return first_[rank_]; }
  int num_global_blocks() const { return tree_.num_leaves(); }
  // Interior cells of the whole mesh (all ranks).
  long long global_cells() const {
    return static_cast<long long>(num_global_blocks()) * grid_.cells[0] * grid_.cells[1] * grid_.cells[2];
  }
  // Rank r owns global slots [partition()[r], partition()[r + 1]).
  const std::vector<int>& partition() const { return first_; }
  int owner(int global_slot) const;
  // Stored blocks' geometry (own blocks, then halo copies).
  const BlockGeometry& geometry() const { return geometry_; }
  const BlockExchange& exchange() const { return exchange_; }
  const BlockNeighbors& neighbors() const { return neighbors_; }
  Kokkos::View<const CoarseFineFace*> coarse_fine_faces(int dir) const { return coarse_fine_[dir]; }
  int num_coarse_fine_faces(int dir) const { return static_cast<int>(coarse_fine_[dir].extent(0)); }
  // Whether any two blocks of the tree differ in level.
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
  int rank_ = 0, ranks_ = 1;
  std::vector<int> first_;   // partition (ranks + 1)
  std::vector<int> stored_;  // stored index -> global slot
  std::vector<BlockBox> boxes_;
  BlockExchange exchange_;
  BlockGeometry geometry_;
  BlockNeighbors neighbors_;
  Kokkos::View<CoarseFineFace*> coarse_fine_[3];
  bool multilevel_ = false;
};

}  // namespace grainshock
