#include "sph/domain_decomposition.hpp"

#include <algorithm>
#include <cstring>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace solidus::sph {

namespace {
std::size_t record_bytes() {
  std::size_t bytes = 0;
  ParticleArrays none;
  ParticleArrays::for_each_field(none, [&](const FieldInfo&, auto& a) { bytes += sizeof(a[0]); });
  return bytes;
}
}  // namespace

void pack_particles(const ParticleArrays& p, const std::vector<std::uint32_t>& which, std::vector<char>& out) {
  const std::size_t record = record_bytes(), start = out.size();
  out.resize(start + record * which.size());
  char* at = out.data() + start;
  for (const std::uint32_t i : which)
    ParticleArrays::for_each_field(p, [&](const FieldInfo&, const auto& a) {
      std::memcpy(at, &a[i], sizeof(a[i]));
      at += sizeof(a[i]);
    });
}

void unpack_particles(ParticleArrays& p, const std::vector<char>& bytes) {
  const std::size_t record = record_bytes();
  if (bytes.size() % record != 0) throw std::logic_error("unpack_particles: not whole particle records");
  const std::size_t old = p.size(), count = bytes.size() / record;
  p.resize(old + count);
  const char* at = bytes.data();
  for (std::size_t i = old; i < old + count; ++i)
    ParticleArrays::for_each_field(p, [&](const FieldInfo&, auto& a) {
      std::memcpy(&a[i], at, sizeof(a[i]));
      at += sizeof(a[i]);
    });
}

std::vector<std::uint32_t> id_order(const ParticleArrays& p) {
  std::vector<std::uint32_t> order(p.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return p.id[a] < p.id[b]; });
  return order;
}

SlabDecomposition::SlabDecomposition(parallel::Communicator comm, const CellGrid& grid, int reach)
    : comm_(comm), grid_(grid), reach_(reach) {
  const int n[3] = {grid.nx(), grid.ny(), grid.dim() == 3 ? grid.nz() : 1};
  axis_ = int(std::max_element(n, n + 3) - n);
  planes_ = n[axis_];
  cuts_.assign(std::size_t(comm_.size()) + 1, planes_);
  cuts_[0] = 0;
}

int SlabDecomposition::plane_of(const ParticleArrays& p, std::size_t i) const {
  return grid_.coord(axis_, axis_ == 0 ? p.x[i] : axis_ == 1 ? p.y[i] : p.z[i]);
}

int SlabDecomposition::owner_of_plane(int plane) const {
  // The last process whose first plane is at or below `plane` (processes with no planes are skipped).
  return int(std::upper_bound(cuts_.begin() + 1, cuts_.end() - 1, plane) - (cuts_.begin() + 1));
}

void SlabDecomposition::cut_for(const std::vector<std::int64_t>& work_by_plane) {
  const std::vector<std::int64_t> total = comm_.sum(work_by_plane);
  const std::int64_t sum = std::accumulate(total.begin(), total.end(), std::int64_t(0));
  const int size = comm_.size();
  cuts_.assign(std::size_t(size) + 1, planes_);
  cuts_[0] = 0;
  std::int64_t prefix = 0;
  int q = 1;
  for (int plane = 0; plane < planes_ && q < size; ++plane) {
    prefix += total[std::size_t(plane)];
    // Process q starts after the plane where the prefix reaches q / size of the work.
    while (q < size && prefix * size >= sum * q) cuts_[std::size_t(q++)] = plane + 1;
  }
}

void SlabDecomposition::distribute(ParticleArrays& all) {
  std::vector<std::int64_t> count(std::size_t(planes_), 0);
  // Every process holds every particle: each counts only its share of them, so the sum is the whole once.
  for (std::size_t i = 0; i < all.size(); ++i)
    if (i % std::size_t(comm_.size()) == std::size_t(comm_.rank())) ++count[std::size_t(plane_of(all, i))];
  cut_for(count);
  std::vector<std::uint32_t> mine;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (owner_of_plane(plane_of(all, i)) == comm_.rank()) mine.push_back(std::uint32_t(i));
  all.permute(mine);
  ParticleArrays::for_each_field(all, [&](const FieldInfo&, auto& a) { a.resize(mine.size()); });
}

void SlabDecomposition::rebalance(ParticleArrays& owned, const std::vector<std::int64_t>& work) {
  std::vector<std::int64_t> by_plane(std::size_t(planes_), 0);
  for (std::size_t i = 0; i < owned.size(); ++i)
    by_plane[std::size_t(plane_of(owned, i))] += 1 + (i < work.size() ? work[i] : 0);
  cut_for(by_plane);
  migrate(owned);
}

void SlabDecomposition::migrate(ParticleArrays& owned) {
  const int size = comm_.size(), me = comm_.rank();
  std::vector<std::vector<std::uint32_t>> leaving(static_cast<std::size_t>(size));
  std::vector<std::uint32_t> staying;
  staying.reserve(owned.size());
  for (std::size_t i = 0; i < owned.size(); ++i) {
    const int q = owner_of_plane(plane_of(owned, i));
    (q == me ? staying : leaving[std::size_t(q)]).push_back(std::uint32_t(i));
  }
  std::vector<std::vector<char>> send(static_cast<std::size_t>(size));
  for (int q = 0; q < size; ++q) {
    if (q == me) continue;
    pack_particles(owned, leaving[std::size_t(q)], send[std::size_t(q)]);
    traffic_.migrated += std::int64_t(leaving[std::size_t(q)].size());
    traffic_.bytes_sent += std::int64_t(send[std::size_t(q)].size());
  }
  const auto received = comm_.exchange(send);
  owned.permute(staying);
  ParticleArrays::for_each_field(owned, [&](const FieldInfo&, auto& a) { a.resize(staying.size()); });
  for (int q = 0; q < size; ++q)
    if (q != me) unpack_particles(owned, received[std::size_t(q)]);
}

std::size_t SlabDecomposition::attach_halo(ParticleArrays& p) {
  const int size = comm_.size(), me = comm_.rank();
  std::int64_t lo = std::numeric_limits<std::int32_t>::max(), hi = std::numeric_limits<std::int32_t>::min();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::int64_t plane = plane_of(p, i);
    lo = std::min(lo, plane), hi = std::max(hi, plane);
  }
  const std::vector<std::int64_t> ranges = comm_.all_gather({lo, hi});
  std::vector<std::vector<char>> send(static_cast<std::size_t>(size));
  std::vector<std::uint32_t> which;
  const std::size_t owned = p.size();
  for (int q = 0; q < size; ++q) {
    const std::int64_t qlo = ranges[2 * std::size_t(q)], qhi = ranges[2 * std::size_t(q) + 1];
    if (q == me || qlo > qhi) continue;
    which.clear();
    for (std::size_t i = 0; i < owned; ++i) {
      const std::int64_t plane = plane_of(p, i);
      if (plane >= qlo - reach_ && plane <= qhi + reach_) which.push_back(std::uint32_t(i));
    }
    pack_particles(p, which, send[std::size_t(q)]);
    traffic_.bytes_sent += std::int64_t(send[std::size_t(q)].size());
  }
  const auto received = comm_.exchange(send);
  for (int q = 0; q < size; ++q)
    if (q != me) unpack_particles(p, received[std::size_t(q)]);
  traffic_.halo_particles += std::int64_t(p.size() - owned);
  ++traffic_.halo_exchanges;
  return p.size() - owned;
}

ParticleArrays SlabDecomposition::gather(const ParticleArrays& owned) const {
  std::vector<std::uint32_t> all(owned.size());
  std::iota(all.begin(), all.end(), 0u);
  std::vector<char> mine;
  pack_particles(owned, all, mine);
  const auto parts = comm_.gather(mine, 0);
  ParticleArrays out;
  for (const auto& part : parts) unpack_particles(out, part);
  if (!out.size()) return out;
  out.permute(id_order(out));
  return out;
}

}  // namespace solidus::sph
