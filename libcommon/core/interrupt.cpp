#include "core/interrupt.hpp"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <cstring>

namespace solidus {
namespace {

// Read by the signal handler: only lock-free atomics and fixed buffers.
constexpr int kSlots = 32;
constexpr std::size_t kPathMax = 4096;
char temporary_paths[kSlots][kPathMax];
enum SlotState : int { kFree = 0, kClaimed = 1, kReady = 2 };  // the handler reads kReady slots only
std::atomic<int> slot_state[kSlots];
std::atomic<int> cooperative_depth{0};
std::atomic<int> pending_signal{0};
static_assert(std::atomic<int>::is_always_lock_free);

void remove_temporaries() {
  for (int s = 0; s < kSlots; ++s)
    if (slot_state[s].load(std::memory_order_acquire) == kReady) ::unlink(temporary_paths[s]);
}

extern "C" void on_signal(int sig) {
  if (cooperative_depth.load() > 0) {
    if (pending_signal.load() == 0) {
      pending_signal.store(sig);
      return;
    }
    // Only a second Ctrl-C is a person who will not wait. Make passes its own SIGTERM on to
    // the recipe it runs, so a SIGTERM to the process group arrives twice.
    if (sig != SIGINT) return;
  }
  remove_temporaries();
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

}  // namespace

void install_interrupt_handlers() {
  // A write past the file-size limit (ulimit -f) then fails with EFBIG, which the writer
  // reports in one line, instead of killing the process by SIGXFSZ.
  std::signal(SIGXFSZ, SIG_IGN);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction current {};
    // A shell running the tool in the background sets SIGINT to ignored: keep it so.
    if (::sigaction(sig, nullptr, &current) == 0 && current.sa_handler == SIG_IGN) continue;
    struct sigaction a {};
    a.sa_handler = on_signal;
    a.sa_flags = SA_RESTART;  // system calls the signal interrupts go on (the handler may only set a flag)
    sigemptyset(&a.sa_mask);
    ::sigaction(sig, &a, nullptr);
  }
}

bool interrupt_requested() { return pending_signal.load() != 0; }
int interrupt_signal() { return pending_signal.load(); }

const char* signal_name(int signal) {
  switch (signal) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    default: return "a signal";
  }
}

void throw_if_interrupted(const std::string& where) {
  if (interrupt_requested()) throw Interrupted(std::string("interrupted by ") + signal_name(interrupt_signal()) + where);
}

void end_by_signal(int signal) {
  remove_temporaries();
  std::signal(signal, SIG_DFL);
  std::raise(signal);
  std::_Exit(128 + signal);  // not reached unless the signal is blocked
}

CooperativeInterrupt::CooperativeInterrupt() { cooperative_depth.fetch_add(1); }
CooperativeInterrupt::~CooperativeInterrupt() { cooperative_depth.fetch_sub(1); }

int register_temporary(const std::filesystem::path& path) {
  const std::string& s = path.native();
  if (s.size() >= kPathMax) return -1;
  for (int slot = 0; slot < kSlots; ++slot) {
    int expected = kFree;
    if (!slot_state[slot].compare_exchange_strong(expected, kClaimed, std::memory_order_acq_rel)) continue;
    std::memcpy(temporary_paths[slot], s.c_str(), s.size() + 1);
    slot_state[slot].store(kReady, std::memory_order_release);
    return slot;
  }
  return -1;
}

void unregister_temporary(int slot) {
  if (slot >= 0 && slot < kSlots) slot_state[slot].store(kFree, std::memory_order_release);
}

}  // namespace solidus
