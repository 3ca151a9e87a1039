#pragma once
// Ctrl-C (SIGINT), SIGTERM and SIGHUP, handled so that an interrupted tool leaves no
// temporary file behind and a long run keeps what it has computed.
//  - Every tool installs the handlers (cli::run_tool). By default a signal removes the
//    temporary outputs still open (AtomicOutput registers them) and then ends the process by
//    that signal, so that shells and Make see an interrupted command.
//  - A step loop that can stop cleanly (the SPH and heating stages) holds a
//    CooperativeInterrupt while it runs: the first signal then only sets a flag, which the loop
//    polls between steps. The loop commits its checkpoint with status "stopped: interrupted
//    ..." (resumable with --resume) and throws Interrupted; run_tool prints the message and
//    ends the process by the signal. A second SIGINT (Ctrl-C pressed twice) acts at once, as
//    by default; further SIGTERMs and SIGHUPs are ignored until the step loop stops.
#include <filesystem>

#include "core/error.hpp"

namespace solidus {

class Interrupted : public RunError {
 public:
  using RunError::RunError;
};

// Also ignores SIGXFSZ: a write past the file-size limit fails (EFBIG) and is reported.
void install_interrupt_handlers();

// True once a signal arrived while a CooperativeInterrupt was alive.
bool interrupt_requested();
int interrupt_signal();                // that signal's number (0: none)
const char* signal_name(int signal);  // "SIGINT", "SIGTERM", "SIGHUP"
// Throws Interrupted("interrupted by SIG... " + where) when interrupt_requested().
void throw_if_interrupted(const std::string& where);
// Restores the default action of `signal` and raises it (the process ends by it).
[[noreturn]] void end_by_signal(int signal);

class CooperativeInterrupt {
 public:
  CooperativeInterrupt();
  ~CooperativeInterrupt();
  CooperativeInterrupt(const CooperativeInterrupt&) = delete;
  CooperativeInterrupt& operator=(const CooperativeInterrupt&) = delete;
};

// Temporary files the handler removes (at most 32 at a time; more are not removed on a
// signal but still by their owners). register_temporary returns a slot for unregister.
int register_temporary(const std::filesystem::path& path);
void unregister_temporary(int slot);

}  // namespace solidus
