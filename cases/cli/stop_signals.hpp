#pragma once
// SIGINT and SIGTERM during `runout run`: the first one raises the flag that the run loop reads
// between two steps (it then writes a checkpoint, at the first step at which the model is ready
// for one, and the command exits with status 5, printing
// how to resume); a second one ends the process at once, as the signal's default action does,
// leaving the last periodic checkpoint. The previous handlers come back with the destructor.

#include <csignal>

namespace runout::app {

class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  const volatile std::sig_atomic_t* flag() const;
  bool requested() const { return *flag() != 0; }
  int signal_number() const { return *flag(); }  // SIGINT or SIGTERM, 0 before either

 private:
  struct sigaction old_interrupt_ {
  }, old_terminate_{};
};

}  // namespace runout::app
