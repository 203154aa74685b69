#include "grainshock/mesh/block_exchange.hpp"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>

namespace grainshock {

namespace {

using Buffer = Kokkos::View<double*>;

// Buffer index of component c of cell (k, j, i) of box e: the box's cells
// per component, components outermost, i fastest.
KOKKOS_INLINE_FUNCTION long long buffer_index(const ExchangeBox& e, int ncomp, int c, int k, int j, int i) {
  const long long ni = e.hi[0] - e.lo[0], nj = e.hi[1] - e.lo[1], nk = e.hi[2] - e.lo[2];
  return e.offset * ncomp + ((c * nk + (k - e.lo[2])) * nj + (j - e.lo[1])) * ni + (i - e.lo[0]);
}

// Box cells of each item into (pack) or out of (unpack) the buffer;
// (n, kk, jj, ii) runs over the largest box, cells outside item n's box skip.
template <bool PACK>
struct CopyBoxes {
  FieldView F;
  Kokkos::View<const ExchangeBox*> boxes;
  Buffer buf;
  int ncomp;
  KOKKOS_INLINE_FUNCTION void operator()(const int n, const int kk, const int jj, const int ii) const {
    const ExchangeBox e = boxes(n);
    const int i = e.lo[0] + ii, j = e.lo[1] + jj, k = e.lo[2] + kk;
    if (i >= e.hi[0] || j >= e.hi[1] || k >= e.hi[2]) return;
    for (int c = 0; c < ncomp; ++c) {
      const long long at = buffer_index(e, ncomp, c, k, j, i);
      if (PACK)
        buf(at) = F(e.block, c, k, j, i);
      else
        F(e.block, c, k, j, i) = buf(at);
    }
  }
};

template <bool PACK>
void copy_boxes(const Kokkos::View<ExchangeBox*>& boxes, const int extent[3], const FieldView& F, const Buffer& buf) {
  const int n = static_cast<int>(boxes.extent(0));
  if (n == 0) return;
  Kokkos::parallel_for(PACK ? "mesh::exchange_pack" : "mesh::exchange_unpack",
                       Kokkos::MDRangePolicy<Kokkos::Rank<4>>({0, 0, 0, 0}, {n, extent[2], extent[1], extent[0]}),
                       CopyBoxes<PACK>{F, boxes, buf, static_cast<int>(F.extent(1))});
}

void check(int rc, const char* what) {
  if (rc == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int len = 0;
  MPI_Error_string(rc, text, &len);
  throw std::runtime_error(std::string("MPI ") + what + " failed: " + std::string(text, len));
}

// Makes `view` hold at least n values (its contents are not kept).
template <class View>
void grow(View& view, size_t n, const char* label) {
  if (view.extent(0) < n) view = View(Kokkos::view_alloc(Kokkos::WithoutInitializing, std::string(label)), n);
}

ExchangeStatistics g_stats;
bool g_gpu_aware = false;

}  // namespace

const ExchangeStatistics& exchange_statistics() { return g_stats; }
void set_gpu_aware_mpi(bool on) { g_gpu_aware = on; }

struct ExchangeInFlight::Messages {
  const ExchangeRound* round = nullptr;
  FieldView into;
  size_t recv_size = 0;
  long long sent = 0;  // values
  std::vector<MPI_Request> requests;
  double seconds = 0;  // in start and finish, not in between
};

ExchangeInFlight::ExchangeInFlight() = default;
ExchangeInFlight::ExchangeInFlight(ExchangeInFlight&&) noexcept = default;
ExchangeInFlight& ExchangeInFlight::operator=(ExchangeInFlight&&) noexcept = default;

ExchangeInFlight::~ExchangeInFlight() {
  if (messages_) MPI_Waitall(static_cast<int>(messages_->requests.size()), messages_->requests.data(), MPI_STATUSES_IGNORE);
}

void ExchangeInFlight::progress() {
  if (!messages_) return;
  int done = 0;
  check(MPI_Testall(static_cast<int>(messages_->requests.size()), messages_->requests.data(), &done,
                    MPI_STATUSES_IGNORE),
        "Testall");
}

void ExchangeInFlight::finish() {
  if (!messages_) return;
  const auto start = std::chrono::steady_clock::now();
  Messages& m = *messages_;
  const ExchangeRound& round = *m.round;
  check(MPI_Waitall(static_cast<int>(m.requests.size()), m.requests.data(), MPI_STATUSES_IGNORE), "Waitall");
  g_stats.wait_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto head = [](const auto& view, size_t n) { return Kokkos::subview(view, std::make_pair(size_t(0), n)); };
  if (!g_gpu_aware) Kokkos::deep_copy(head(round.recv_buffer, m.recv_size), head(round.recv_staging, m.recv_size));
  copy_boxes<false>(round.recv, round.recv_extent, m.into, round.recv_buffer);
  Kokkos::fence();
  m.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  g_stats.seconds += m.seconds;
  g_stats.bytes_sent += m.sent * static_cast<long long>(sizeof(double));
  g_stats.messages += static_cast<long long>(m.requests.size()) / 2;
  messages_.reset();
}

ExchangeInFlight start_exchange(const ExchangeRound& round, const FieldView& from, const FieldView& into, int tag) {
  ExchangeInFlight in_flight;
  if (round.empty()) return in_flight;
  const auto start = std::chrono::steady_clock::now();
  const long long nc = static_cast<long long>(from.extent(1));
  const size_t send_size = static_cast<size_t>(round.send_first.back() * nc);
  const size_t recv_size = static_cast<size_t>(round.recv_first.back() * nc);
  grow(round.send_buffer, send_size, "mesh::exchange_send");
  grow(round.recv_buffer, recv_size, "mesh::exchange_recv");
  const Buffer send = round.send_buffer, recv = round.recv_buffer;
  copy_boxes<true>(round.send, round.send_extent, from, send);
  Kokkos::fence();
  // Host buffers for the messages (the same memory on host builds), or
  // the device buffers themselves where MPI reads device memory.
  using Unmanaged = Kokkos::View<double*, Kokkos::HostSpace, Kokkos::MemoryTraits<Kokkos::Unmanaged>>;
  const auto head = [](const auto& view, size_t n) { return Kokkos::subview(view, std::make_pair(size_t(0), n)); };
  if (!g_gpu_aware) {
    grow(round.send_staging, send_size, "mesh::exchange_send_host");
    grow(round.recv_staging, recv_size, "mesh::exchange_recv_host");
    Kokkos::deep_copy(head(round.send_staging, send_size), head(send, send_size));
  }
  auto send_host = g_gpu_aware ? Unmanaged(send.data(), send_size) : Unmanaged(round.send_staging.data(), send_size);
  auto recv_host = g_gpu_aware ? Unmanaged(recv.data(), recv_size) : Unmanaged(round.recv_staging.data(), recv_size);
  in_flight.messages_ = std::make_unique<ExchangeInFlight::Messages>();
  ExchangeInFlight::Messages& m = *in_flight.messages_;
  m.round = &round;
  m.into = into;
  m.recv_size = recv_size;
  m.sent = static_cast<long long>(send_size);
  const int np = static_cast<int>(round.peers.size());
  m.requests.reserve(2 * np);
  for (int p = 0; p < np; ++p) {
    const long long n = (round.recv_first[p + 1] - round.recv_first[p]) * nc;
    if (n == 0) continue;
    m.requests.emplace_back();
    check(MPI_Irecv(recv_host.data() + round.recv_first[p] * nc, static_cast<int>(n), MPI_DOUBLE, round.peers[p], tag,
                    MPI_COMM_WORLD, &m.requests.back()),
          "Irecv");
  }
  for (int p = 0; p < np; ++p) {
    const long long n = (round.send_first[p + 1] - round.send_first[p]) * nc;
    if (n == 0) continue;
    m.requests.emplace_back();
    check(MPI_Isend(send_host.data() + round.send_first[p] * nc, static_cast<int>(n), MPI_DOUBLE, round.peers[p], tag,
                    MPI_COMM_WORLD, &m.requests.back()),
          "Isend");
  }
  m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return in_flight;
}

void exchange(const ExchangeRound& round, const FieldView& from, const FieldView& into, int tag) {
  start_exchange(round, from, into, tag).finish();
}

void exchange(const ExchangeRound& round, const FieldView& F, int tag) { exchange(round, F, F, tag); }

ExchangeRound make_round(const std::vector<int>& peers, const std::vector<std::vector<ExchangeBox>>& send,
                         const std::vector<std::vector<ExchangeBox>>& recv) {
  ExchangeRound r;
  auto build = [](const std::vector<std::vector<ExchangeBox>>& lists, std::vector<long long>& first, int extent[3],
                  const char* label) {
    std::vector<ExchangeBox> boxes;
    first.assign(1, 0);
    for (const auto& list : lists) {
      long long at = first.back();
      for (ExchangeBox e : list) {
        e.offset = at;
        long long cells = 1;
        for (int d = 0; d < 3; ++d) {
          cells *= e.hi[d] - e.lo[d];
          extent[d] = std::max(extent[d], e.hi[d] - e.lo[d]);
        }
        at += cells;
        boxes.push_back(e);
      }
      first.push_back(at);
    }
    Kokkos::View<ExchangeBox*> d(std::string(label), boxes.size());
    auto h = Kokkos::create_mirror_view(d);
    for (size_t n = 0; n < boxes.size(); ++n) h(n) = boxes[n];
    Kokkos::deep_copy(d, h);
    return d;
  };
  r.send = build(send, r.send_first, r.send_extent, "mesh::exchange_send_boxes");
  r.recv = build(recv, r.recv_first, r.recv_extent, "mesh::exchange_recv_boxes");
  r.peers = peers;
  if (r.send_first.back() == 0 && r.recv_first.back() == 0) r.peers.clear();
  return r;
}

ExchangeRound whole_block_round(const std::vector<int>& peers, const std::vector<std::vector<int>>& send,
                                const std::vector<std::vector<int>>& recv, const int extent[3]) {
  auto boxes = [&](const std::vector<std::vector<int>>& lists) {
    std::vector<std::vector<ExchangeBox>> out(lists.size());
    for (size_t p = 0; p < lists.size(); ++p)
      for (int b : lists[p]) {
        ExchangeBox e;
        e.block = b;
        for (int d = 0; d < 3; ++d) e.lo[d] = 0, e.hi[d] = extent[d];
        out[p].push_back(e);
      }
    return out;
  };
  return make_round(peers, boxes(send), boxes(recv));
}

}  // namespace grainshock
