// GoogleTest's main for the tests that run under mpirun (tests/mpi): MPI for the run, one report
// (process 0's), and a failure on any process fails the run.
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "parallel/communicator.hpp"

int main(int argc, char** argv) {
  solidus::parallel::Session mpi(argc, argv);
  ::testing::InitGoogleTest(&argc, argv);
  // Only process 0 reports (Session silences the others' stderr; gtest prints to stdout).
  if (solidus::parallel::Communicator::world().rank() != 0) {
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  const int failed = RUN_ALL_TESTS();
  // Every process's verdict: a failure on any fails the run, and process 0 names the processes.
  const auto& world = solidus::parallel::Communicator::world();
  const int failing = ::testing::UnitTest::GetInstance()->failed_test_count();
  const std::vector<std::int64_t> by_process = world.all_gather({failing});
  bool any = failed != 0;
  for (std::size_t q = 0; q < by_process.size(); ++q)
    if (by_process[q] > 0) {
      any = true;
      if (world.rank() == 0) std::printf("process %zu: %lld test(s) failed\n", q, (long long)by_process[q]);
    }
  return mpi.finish(any ? 1 : 0);
}
