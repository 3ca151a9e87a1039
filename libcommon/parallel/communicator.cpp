#include "parallel/communicator.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#ifdef SOLIDUS_WITH_MPI
#include <fcntl.h>
#include <mpi.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <thread>
#endif

namespace solidus::parallel {

bool built_with_mpi() {
#ifdef SOLIDUS_WITH_MPI
  return true;
#else
  return false;
#endif
}

#ifdef SOLIDUS_WITH_MPI
namespace {
void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}
// 128-bit integers travel as 16 bytes; the sum is ours.
void add_int128(void* in, void* inout, int* len, MPI_Datatype*) {
  auto* a = static_cast<Int128*>(in);
  auto* b = static_cast<Int128*>(inout);
  for (int i = 0; i < *len; ++i) b[i] += a[i];
}
}  // namespace
#endif

Session::Session(int& argc, char**& argv) {
#ifdef SOLIDUS_WITH_MPI
  // Only under a launcher: a plain run of an MPI build stays a serial program (no MPI at all).
  if (!std::getenv("OMPI_COMM_WORLD_SIZE") && !std::getenv("PMIX_RANK")) return;
  int provided = 0;
  if (MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS) return;
  active_ = true;
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  const char* all = std::getenv("SOLIDUS_MPI_ALL_STDERR");
  if (rank != 0 && !(all && std::string(all) == "1")) {
    const int null = open("/dev/null", O_WRONLY);
    if (null >= 0) dup2(null, STDERR_FILENO), close(null);
  }
#else
  (void)argc, (void)argv;
#endif
}

int Session::finish(int status) {
#ifdef SOLIDUS_WITH_MPI
  if (!active_) return status;
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (status != 0 && size > 1) {
    MPI_Request barrier;
    MPI_Ibarrier(MPI_COMM_WORLD, &barrier);
    int done = 0;
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (!done && std::chrono::steady_clock::now() < until) {
      MPI_Test(&barrier, &done, MPI_STATUS_IGNORE);
      if (!done) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    if (!done) MPI_Abort(MPI_COMM_WORLD, status);
  }
  MPI_Finalize();
#endif
  return status;
}

Communicator Communicator::world() {
  Communicator c;
#ifdef SOLIDUS_WITH_MPI
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (initialised) {
    c.world_ = true;
    MPI_Comm_rank(MPI_COMM_WORLD, &c.rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &c.size_);
  }
#endif
  return c;
}

double Communicator::min(double v) const {
#ifdef SOLIDUS_WITH_MPI
  if (world_ && size_ > 1) check(MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD), "min");
#endif
  return v;
}

double Communicator::max(double v) const {
#ifdef SOLIDUS_WITH_MPI
  if (world_ && size_ > 1) check(MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD), "max");
#endif
  return v;
}

std::int64_t Communicator::sum(std::int64_t v) const { return sum(std::vector<std::int64_t>{v})[0]; }

std::vector<std::int64_t> Communicator::sum(std::vector<std::int64_t> v) const {
#ifdef SOLIDUS_WITH_MPI
  if (world_ && size_ > 1 && !v.empty())
    check(MPI_Allreduce(MPI_IN_PLACE, v.data(), int(v.size()), MPI_INT64_T, MPI_SUM, MPI_COMM_WORLD), "sum");
#endif
  return v;
}

bool Communicator::any(bool v) const {
#ifdef SOLIDUS_WITH_MPI
  if (world_ && size_ > 1) {
    int x = v ? 1 : 0;
    check(MPI_Allreduce(MPI_IN_PLACE, &x, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD), "any");
    return x != 0;
  }
#endif
  return v;
}

void Communicator::barrier() const {
#ifdef SOLIDUS_WITH_MPI
  if (world_ && size_ > 1) check(MPI_Barrier(MPI_COMM_WORLD), "barrier");
#endif
}

std::vector<std::int64_t> Communicator::all_gather(const std::vector<std::int64_t>& v) const {
#ifdef SOLIDUS_WITH_MPI
  if (world_ && size_ > 1) {
    std::vector<std::int64_t> out(v.size() * std::size_t(size_));
    check(MPI_Allgather(v.data(), int(v.size()), MPI_INT64_T, out.data(), int(v.size()), MPI_INT64_T, MPI_COMM_WORLD),
          "all_gather");
    return out;
  }
#endif
  return v;
}

void Communicator::sum_in_place(std::vector<Int128>& v) const {
#ifdef SOLIDUS_WITH_MPI
  if (world_ && size_ > 1 && !v.empty()) {
    // Made once (this runs every step): MPI_Finalize frees them.
    static const auto type_and_op = [] {
      std::pair<MPI_Datatype, MPI_Op> made;
      check(MPI_Type_contiguous(16, MPI_BYTE, &made.first), "type");
      MPI_Type_commit(&made.first);
      check(MPI_Op_create(&add_int128, 1, &made.second), "op");
      return made;
    }();
    check(MPI_Allreduce(MPI_IN_PLACE, v.data(), int(v.size()), type_and_op.first, type_and_op.second, MPI_COMM_WORLD),
          "sum of fixed-point sums");
  }
#else
  (void)v;
#endif
}

std::vector<std::vector<char>> Communicator::exchange(const std::vector<std::vector<char>>& send) const {
  if (send.size() != std::size_t(size_)) throw std::logic_error("Communicator::exchange: one buffer per process");
  std::vector<std::vector<char>> received(static_cast<std::size_t>(size_));
  received[std::size_t(rank_)] = send[std::size_t(rank_)];
#ifdef SOLIDUS_WITH_MPI
  if (world_ && size_ > 1) {
    const std::size_t n = std::size_t(size_);
    std::vector<long long> out_count(n), in_count(n);
    for (std::size_t q = 0; q < n; ++q) out_count[q] = (long long)send[q].size();
    check(MPI_Alltoall(out_count.data(), 1, MPI_LONG_LONG, in_count.data(), 1, MPI_LONG_LONG, MPI_COMM_WORLD),
          "exchange counts");
    std::vector<MPI_Request> requests;
    requests.reserve(2 * n);
    for (std::size_t q = 0; q < n; ++q) {
      if (int(q) == rank_) continue;
      received[q].resize(std::size_t(in_count[q]));
      if (in_count[q] > std::numeric_limits<int>::max() || out_count[q] > std::numeric_limits<int>::max())
        throw std::runtime_error("MPI: more than 2 GiB for one process in one exchange");
      if (in_count[q] > 0) {
        requests.emplace_back();
        check(MPI_Irecv(received[q].data(), int(in_count[q]), MPI_BYTE, int(q), 7, MPI_COMM_WORLD, &requests.back()),
              "receive");
      }
      if (out_count[q] > 0) {
        requests.emplace_back();
        check(MPI_Isend(send[q].data(), int(out_count[q]), MPI_BYTE, int(q), 7, MPI_COMM_WORLD, &requests.back()),
              "send");
      }
    }
    check(MPI_Waitall(int(requests.size()), requests.data(), MPI_STATUSES_IGNORE), "exchange");
  }
#endif
  return received;
}

std::vector<char> Communicator::broadcast(std::vector<char> bytes, int root) const {
#ifdef SOLIDUS_WITH_MPI
  if (world_ && size_ > 1) {
    long long count = (long long)bytes.size();
    check(MPI_Bcast(&count, 1, MPI_LONG_LONG, root, MPI_COMM_WORLD), "broadcast");
    bytes.resize(std::size_t(count));
    if (count > 0) check(MPI_Bcast(bytes.data(), int(count), MPI_BYTE, root, MPI_COMM_WORLD), "broadcast");
  }
#else
  (void)root;
#endif
  return bytes;
}

void ReproducibleSums::reset() {
  std::fill(bound_.begin(), bound_.end(), 0.0);
  std::fill(fixed_.begin(), fixed_.end(), Int128(0));
  std::fill(plain_.begin(), plain_.end(), 0.0);
}

void ReproducibleSums::agree_bounds(const Communicator& comm) {
  for (double& b : bound_)
    if (std::isnan(b)) b = std::numeric_limits<double>::infinity();
  if (!comm.alone()) {
    // One max reduction per sum would be as many messages: the bounds travel as one vector of
    // their bit patterns, which order as the values do (non-negative doubles).
    std::vector<std::int64_t> bits(bound_.size());
    std::memcpy(bits.data(), bound_.data(), bits.size() * sizeof(double));
    const std::vector<std::int64_t> all = comm.all_gather(bits);
    for (std::size_t q = 0; q < std::size_t(comm.size()); ++q)
      for (std::size_t k = 0; k < bits.size(); ++k) bits[k] = std::max(bits[k], all[q * bits.size() + k]);
    std::memcpy(bound_.data(), bits.data(), bits.size() * sizeof(double));
  }
  std::fill(exponent_.begin(), exponent_.end(), 0);
  for (std::size_t k = 0; k < bound_.size(); ++k)
    if (bound_[k] > 0.0 && std::isfinite(bound_[k])) std::frexp(bound_[k], &exponent_[k]);  // bound < 2^exponent
}

void ReproducibleSums::add(std::size_t k, double term) {
  const double b = bound_[k];
  if (!(b > 0.0 && std::isfinite(b))) {
    plain_[k] += term;
    return;
  }
  fixed_[k] += static_cast<Int128>(std::nearbyint(std::ldexp(term, 94 - exponent_[k])));
}

const std::vector<double>& ReproducibleSums::finish(const Communicator& comm) {
  comm.sum_in_place(fixed_);
  std::vector<double>& out = sums_;
  bool plain = false;
  for (std::size_t k = 0; k < bound_.size(); ++k) plain = plain || !(bound_[k] > 0.0 && std::isfinite(bound_[k]));
  // Sums that were not finite (or all zero) are plain: NaN anywhere, or infinities of both
  // signs, give NaN; else an infinity wins; else every term was 0.
  std::vector<double>& plain_sums = plain_;  // combined in place (reset() clears it)
  if (plain && !comm.alone()) {
    std::vector<std::int64_t> bits(plain_.size());
    std::memcpy(bits.data(), plain_.data(), bits.size() * sizeof(double));
    const std::vector<std::int64_t> all = comm.all_gather(bits);
    for (std::size_t k = 0; k < bound_.size(); ++k) {
      bool nan = false, pos = false, neg = false;
      for (std::size_t q = 0; q < std::size_t(comm.size()); ++q) {
        double v;
        std::memcpy(&v, &all[q * bits.size() + k], sizeof v);
        nan = nan || std::isnan(v);
        pos = pos || v == std::numeric_limits<double>::infinity();
        neg = neg || v == -std::numeric_limits<double>::infinity();
      }
      plain_sums[k] = nan || (pos && neg) ? std::numeric_limits<double>::quiet_NaN()
                      : pos               ? std::numeric_limits<double>::infinity()
                      : neg               ? -std::numeric_limits<double>::infinity()
                                          : 0.0;
    }
  }
  for (std::size_t k = 0; k < bound_.size(); ++k)
    out[k] = bound_[k] > 0.0 && std::isfinite(bound_[k]) ? std::ldexp(double(fixed_[k]), exponent_[k] - 94)
                                                           : plain_sums[k];
  return out;
}

}  // namespace solidus::parallel
