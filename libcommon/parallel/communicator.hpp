#pragma once
/// @brief The processes of a run and what they say to each other: Open MPI's communicator in the
/// MPI build (CMake option SOLIDUS_MPI), one process without it. Everything the SPH solver needs
/// of the others is here, so that the physics never calls MPI itself: reductions (min, max, any,
/// integer sums and order-independent real sums), the gather of the occupied cell planes, and
/// the exchange of packed particles (migration, halo, the blocks of ids for output).
///
/// Every call is collective: each process of the communicator makes it, in the same order.
/// A default-constructed Communicator is one process (the tests, the hybrid stage, the serial
/// build); Communicator::world() is every process of the run.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace solidus::parallel {

// GCC and Clang's 128-bit integer (__extension__: -Wpedantic knows it is not ISO C++).
__extension__ typedef __int128 Int128;

/// True in the MPI build.
bool built_with_mpi();

/// MPI for the lifetime of a tool's main() (a no-op without MPI, or when not started by mpirun):
/// initialises it (OpenMP threads stay inside each process and never call MPI), and sends the
/// stderr of processes other than 0 to /dev/null, so that a run reports each message and its
/// progress once (SOLIDUS_MPI_ALL_STDERR=1 keeps every process's).
class Session {
 public:
  Session(int& argc, char**& argv);
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  /// Ends MPI and returns the exit status. A failure every process reports (bad input, a
  /// blow-up: they meet in a barrier) ends as on one process; one that only some processes met
  /// (a write that failed on process 0) aborts the others, which would wait for it for ever.
  int finish(int status);

 private:
  bool active_ = false;
};

class Communicator {
 public:
  Communicator() = default;  // this process alone
  static Communicator world();

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool alone() const { return size_ == 1; }

  double min(double v) const;
  double max(double v) const;
  std::int64_t sum(std::int64_t v) const;
  std::vector<std::int64_t> sum(std::vector<std::int64_t> v) const;  // element-wise
  bool any(bool v) const;
  void barrier() const;
  /// Each process's `v`, in rank order, on every process.
  std::vector<std::int64_t> all_gather(const std::vector<std::int64_t>& v) const;
  /// Element-wise sum of 128-bit integers (ReproducibleSums' fixed-point accumulators).
  void sum_in_place(std::vector<Int128>& v) const;
  /// send[q]: the bytes for process q (send[rank()] too). Returns what each process sent here,
  /// by sender.
  std::vector<std::vector<char>> exchange(const std::vector<std::vector<char>>& send) const;
  /// root's bytes on every process.
  std::vector<char> broadcast(std::vector<char> bytes, int root = 0) const;

 private:
  int rank_ = 0, size_ = 1;
  bool world_ = false;  // MPI_COMM_WORLD (else: this process alone, no MPI call)
};

/// Sums of reals that do not depend on the order of their terms, nor on how they are split over
/// processes: the SPH run's series and probes are then bitwise the same on any number of
/// processes (and threads), as its particles are. Two passes over the terms: the largest
/// magnitude of each sum (a max reduction) sets a binary fixed point, at which every term is
/// added exactly as a 128-bit integer (2^94 for the largest term: 2^32 terms cannot overflow,
/// and each is rounded at 2^-94 of the largest, far below a double's 2^-53 of the sum).
/// Terms that are not finite make the sum NaN or infinite, as a plain sum would.
class ReproducibleSums {
 public:
  explicit ReproducibleSums(std::size_t count)
      : bound_(count, 0.0), exponent_(count, 0), fixed_(count, 0), plain_(count, 0.0), sums_(count, 0.0) {}
  /// Back to no terms (for a sum taken again every step: nothing is allocated then).
  void reset();
  /// First pass: every term of sum k.
  void bound(std::size_t k, double term) {
    const double a = term < 0 ? -term : term;
    if (a > bound_[k] || a != a) bound_[k] = a;
  }
  /// Between the passes (collective): the largest magnitudes over every process.
  void agree_bounds(const Communicator& comm);
  /// Second pass: the same terms again.
  void add(std::size_t k, double term);
  /// The sums over every process (collective); valid until the next reset.
  const std::vector<double>& finish(const Communicator& comm);

 private:
  std::vector<double> bound_;
  std::vector<int> exponent_;
  std::vector<Int128> fixed_;
  std::vector<double> plain_;  // used where the bound is 0, infinite or NaN
  std::vector<double> sums_;
};

}  // namespace solidus::parallel
