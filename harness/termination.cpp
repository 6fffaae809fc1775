#include "harness/termination.hpp"

#include <csignal>

namespace cytosol::harness {
namespace {

volatile std::sig_atomic_t sigterm_received = 0;

extern "C" void on_sigterm(int) { sigterm_received = 1; }

}  // namespace

void stop_at_checkpoint_on_sigterm() { std::signal(SIGTERM, on_sigterm); }

bool termination_requested() { return sigterm_received != 0; }

}  // namespace cytosol::harness
