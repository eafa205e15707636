#include "runner/stop_request.h"

#include <csignal>

namespace talus::runner {
namespace {

volatile std::sig_atomic_t pending_signal = 0;
extern "C" void remember_signal(int signal_number) {
  pending_signal = signal_number;
}

}  // namespace

void install_signal_handlers() {
  std::signal(SIGINT, remember_signal);
  std::signal(SIGTERM, remember_signal);
  // a file-size limit (ulimit -f) then fails the write, which stops the run with its message
  // and exit code 4, instead of killing the process mid-write.
  std::signal(SIGXFSZ, SIG_IGN);
}

int stop_signal() {
  return pending_signal;
}

}  // namespace talus::runner
