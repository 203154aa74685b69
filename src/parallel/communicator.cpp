#include "grainshock/parallel/communicator.hpp"

#include <mpi.h>

#include <chrono>
#include <cstdlib>

namespace grainshock {

namespace {

bool g_started = false;  // this process called MPI_Init
int g_rank = 0, g_size = 1;
double g_reduction_seconds = 0;

// Adds the time from its construction to its end to g_reduction_seconds.
struct ReductionTimer {
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  ~ReductionTimer() { g_reduction_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); }
};

// Launchers that set these start every rank with MPI's environment.
bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE", "MPI_LOCALNRANKS"})
    if (std::getenv(v)) return true;
  return false;
}

}  // namespace

void Communicator::start(int* argc, char*** argv) {
  if (g_started || !launched_by_mpi()) return;
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
  g_started = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_size);
}

void Communicator::stop() {
  if (!g_started) return;
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Finalize();
  g_started = false;
}

void Communicator::abort_all(int code) {
  if (g_started && g_size > 1) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

int Communicator::rank() { return g_rank; }
int Communicator::size() { return g_size; }
double Communicator::reduction_seconds() { return g_reduction_seconds; }

void Communicator::sum(double* values, int n) {
  const ReductionTimer timer;
  if (g_size > 1 && n > 0) MPI_Allreduce(MPI_IN_PLACE, values, n, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
}

void Communicator::max(double* values, int n) {
  const ReductionTimer timer;
  if (g_size > 1 && n > 0) MPI_Allreduce(MPI_IN_PLACE, values, n, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
}

long long Communicator::sum(long long v) {
  const ReductionTimer timer;
  if (g_size > 1) MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
  return v;
}

bool Communicator::any(bool v) {
  if (g_size == 1) return v;
  const ReductionTimer timer;
  int x = v ? 1 : 0;
  MPI_Allreduce(MPI_IN_PLACE, &x, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD);
  return x != 0;
}

namespace {

std::vector<int> gather_counts(int n, std::vector<int>& displs) {
  std::vector<int> counts(g_size);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  displs.assign(g_size, 0);
  for (int r = 1; r < g_size; ++r) displs[r] = displs[r - 1] + counts[r - 1];
  return counts;
}

}  // namespace

std::vector<double> Communicator::all_gather(const std::vector<double>& local) {
  if (g_size == 1) return local;
  const ReductionTimer timer;
  std::vector<int> displs;
  const auto counts = gather_counts(static_cast<int>(local.size()), displs);
  std::vector<double> all(static_cast<size_t>(displs.back() + counts.back()));
  MPI_Allgatherv(local.data(), static_cast<int>(local.size()), MPI_DOUBLE, all.data(), counts.data(), displs.data(),
                 MPI_DOUBLE, MPI_COMM_WORLD);
  return all;
}

std::vector<double> Communicator::gather_to_root(const std::vector<double>& local) {
  if (g_size == 1) return local;
  std::vector<int> displs;
  const auto counts = gather_counts(static_cast<int>(local.size()), displs);
  std::vector<double> all(g_rank == 0 ? static_cast<size_t>(displs.back() + counts.back()) : 0);
  MPI_Gatherv(local.data(), static_cast<int>(local.size()), MPI_DOUBLE, all.data(), counts.data(), displs.data(),
              MPI_DOUBLE, 0, MPI_COMM_WORLD);
  return all;
}

std::string Communicator::broadcast(const std::string& text, int from) {
  if (g_size == 1) return text;
  long long n = static_cast<long long>(text.size());
  MPI_Bcast(&n, 1, MPI_LONG_LONG, from, MPI_COMM_WORLD);
  std::string out = g_rank == from ? text : std::string(static_cast<size_t>(n), '\0');
  MPI_Bcast(out.data(), static_cast<int>(n), MPI_CHAR, from, MPI_COMM_WORLD);
  return out;
}

int Communicator::first_rank_where(bool v) {
  const ReductionTimer timer;
  int r = v ? g_rank : g_size;
  if (g_size > 1) MPI_Allreduce(MPI_IN_PLACE, &r, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  return r == g_size ? -1 : r;
}

void Communicator::barrier() {
  if (g_size > 1) MPI_Barrier(MPI_COMM_WORLD);
}

}  // namespace grainshock
