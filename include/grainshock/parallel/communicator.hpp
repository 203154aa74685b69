#pragma once
// The processes of one run and what they agree on. A run started without
// mpirun is one rank and never touches MPI (no MPI_Init: it costs ~0.4 s per
// process here and needs nothing); under mpirun every reduction the solver
// makes (time step, totals, admissibility, the retry decision, diagnostics)
// goes through here, so all ranks take the same decisions.
#include <stdexcept>
#include <string>
#include <vector>

#include "grainshock/core/error.hpp"

namespace grainshock {

class Communicator {
 public:
  // Starts MPI where the process was launched by mpirun/srun (their
  // environment says so); otherwise the run is one rank. Call once, first.
  static void start(int* argc, char*** argv);
  // Ends MPI where start() began it.
  static void stop();
  // Stops every rank at once: a failure only this rank saw would otherwise
  // leave the others waiting in a collective.
  [[noreturn]] static void abort_all(int code);

  static int rank();
  static int size();
  static bool root() { return rank() == 0; }
  static bool parallel() { return size() > 1; }

  // In-place reductions over all ranks (identity on one rank). No NaN in a
  // max: MPI leaves its result undefined.
  static void sum(double* values, int n);
  static void max(double* values, int n);
  static double sum(double v) { sum(&v, 1); return v; }
  static double max(double v) { max(&v, 1); return v; }
  static double min(double v) { v = -v; max(&v, 1); return -v; }
  static long long sum(long long v);
  static bool any(bool v);
  // Every rank's `local`, concatenated in rank order, on every rank.
  static std::vector<double> all_gather(const std::vector<double>& local);
  // Every rank's `local`, concatenated in rank order, on rank 0 only (empty elsewhere).
  static std::vector<double> gather_to_root(const std::vector<double>& local);
  // Rank `from`'s text on every rank.
  static std::string broadcast(const std::string& text, int from);
  // The lowest rank for which `v` holds (-1: none).
  static int first_rank_where(bool v);
  static void barrier();
  // Wall seconds this rank spent in the reductions and gathers above, most
  // of it waiting for slower ranks (what a measured load balance leaves
  // out of a rank's compute time, driver/load_balance.hpp).
  static double reduction_seconds();
};

}  // namespace grainshock

namespace grainshock {

// Runs `write` (output files) on rank 0 only; a failure there is thrown on
// every rank as RunError, so that no rank waits for one that stopped. On
// one rank `write` runs as it is.
template <class Write>
void write_on_root(Write&& write) {
  if (!Communicator::parallel()) {
    write();
    return;
  }
  std::string failure;
  if (Communicator::root()) try {
      write();
    } catch (const std::exception& e) {
      failure = e.what();
      if (failure.empty()) failure = "output failed on rank 0";
    }
  failure = Communicator::broadcast(failure, 0);
  if (!failure.empty()) throw RunError(failure);
}

}  // namespace grainshock
