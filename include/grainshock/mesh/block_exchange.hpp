#pragma once
// What ranks send each other so that every rank's blocks see their
// neighbours as if all blocks were its own. A rank keeps, after its own
// blocks, a halo copy of each block of another rank that one of its blocks
// touches (mesh/mesh.hpp: stored blocks). Three kinds of round fill those
// copies, each a set of boxes of cells per peer rank, packed into one
// buffer per peer by one kernel and sent without blocking:
//   interiors     the interior cells of every halo block, before the first
//                 ghost pass (same-level copies and restriction read them);
//   coarse blocks every cell of the halo blocks that are coarser than a
//                 block they touch, after the first pass (prolonged ghosts'
//                 slopes read the coarse block's own ghosts);
//   fine faces    per direction, the face values of a finer halo block on
//                 its face toward a coarser block of this rank (flux
//                 correction, mesh/flux_correction.hpp).
// Both sides derive every list from the replicated tree and partition, in
// global slot order, so no list is ever sent. On one rank every round is
// empty and costs nothing.
#include <Kokkos_Core.hpp>
#include <memory>
#include <vector>

#include "grainshock/state/fields.hpp"

namespace grainshock {

// One box of one stored block: local (with-ghost) cell ranges [lo, hi) and
// where its cells start in the peer's buffer (in cells: times the
// components of the field exchanged).
struct ExchangeBox {
  int block = 0;
  int lo[3] = {0, 0, 0}, hi[3] = {1, 1, 1};
  long long offset = 0;
};

// The boxes one round sends and receives, grouped by peer rank.
struct ExchangeRound {
  std::vector<int> peers;                   // ranks, ascending
  std::vector<long long> send_first, recv_first;  // per peer: first cell in the buffer (size peers + 1)
  Kokkos::View<ExchangeBox*> send, recv;    // boxes in buffer order
  int send_extent[3] = {1, 1, 1}, recv_extent[3] = {1, 1, 1};  // largest box per direction
  // The message buffers, kept from one exchange of this round to the next
  // and grown when a field with more components comes (a device allocation
  // per ghost fill costs more than the copy on a GPU). Mutable: a cache, not
  // part of what the round is.
  mutable Kokkos::View<double*> send_buffer, recv_buffer;
  mutable Kokkos::View<double*, Kokkos::HostSpace> send_staging, recv_staging;
  bool empty() const { return peers.empty(); }
  // Cells sent in one round (communication volume, for perf/).
  long long cells_sent() const { return send_first.empty() ? 0 : send_first.back(); }
};

// Message tags of the rounds (fine faces: + direction).
enum ExchangeTag : int { kTagInteriors = 101, kTagCoarseBlocks = 102, kTagFineFaces = 110, kTagMigration = 120 };

struct BlockExchange {
  ExchangeRound interiors, coarse_blocks, fine_faces[3];
};

// What this rank's exchanges cost so far (perf/, the run's summary).
struct ExchangeStatistics {
  double seconds = 0;      // packing, messages, unpacking
  double wait_seconds = 0; // of those, waiting for messages (a slower peer)
  long long bytes_sent = 0;
  long long messages = 0;
};
const ExchangeStatistics& exchange_statistics();

// Where messages are staged: false (default) copies device buffers to host
// memory for MPI; true hands MPI the device buffers (an MPI built
// GPU-aware, e.g. Open MPI with UCX and CUDA). No difference on host builds.
void set_gpu_aware_mpi(bool on);

// One round's messages in flight, from start_exchange to finish(). Work
// that reads neither the halo copies nor anything finish() writes may run
// in between: the interior primitives do (driver/simulation.cpp), so that a
// rank computes instead of waiting for a slower peer, and on a GPU the
// device computes while the host drives MPI.
class ExchangeInFlight {
 public:
  ExchangeInFlight();
  ExchangeInFlight(ExchangeInFlight&&) noexcept;
  ExchangeInFlight& operator=(ExchangeInFlight&&) noexcept;
  // Waits for what is still in flight (an exception between start and
  // finish must not leave MPI writing into freed buffers); unpacks nothing.
  ~ExchangeInFlight();
  // Lets MPI move messages while this rank computes (tests the requests);
  // call it between kernels of the overlapped work.
  void progress();
  // Waits for every message and unpacks what came into the halo copies.
  void finish();

 private:
  friend ExchangeInFlight start_exchange(const ExchangeRound&, const FieldView&, const FieldView&, int);
  struct Messages;  // the MPI requests and what finish() unpacks (block_exchange.cpp)
  std::unique_ptr<Messages> messages_;
};

// Packs what this rank sends of `from` and posts every message of the round;
// the returned handle's finish() unpacks into `into`. `tag` separates
// rounds that could overlap. An empty round returns a handle with nothing
// pending.
ExchangeInFlight start_exchange(const ExchangeRound& round, const FieldView& from, const FieldView& into, int tag);

// Runs one round on field F: packs what this rank sends, exchanges the
// buffers with its peers, unpacks what it receives into the halo blocks.
void exchange(const ExchangeRound& round, const FieldView& F, int tag);

// A round from its boxes per peer (offsets are filled in here); both sides
// must list a peer's boxes in the same order.
ExchangeRound make_round(const std::vector<int>& peers, const std::vector<std::vector<ExchangeBox>>& send,
                         const std::vector<std::vector<ExchangeBox>>& recv);

// The round that moves whole stored blocks: `send[p]` (stored indices on
// this rank) to peers[p], `recv[p]` (stored indices in `into`) from it.
ExchangeRound whole_block_round(const std::vector<int>& peers, const std::vector<std::vector<int>>& send,
                                const std::vector<std::vector<int>>& recv, const int extent[3]);
// Runs a round that reads `from` and writes `into` (regrid migration).
void exchange(const ExchangeRound& round, const FieldView& from, const FieldView& into, int tag);

}  // namespace grainshock
