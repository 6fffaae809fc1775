#pragma once
// SIGTERM ends a run at its next checkpoint, not mid-step: what a batch system sends before a
// time limit or a preemption (Slurm's --signal), so that a requeued task resumes (--resume).
#include <stdexcept>

namespace cytosol::harness {

// Thrown at a loop boundary once SIGTERM arrived, after the point's checkpoint was saved.
struct Terminated : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Installs the SIGTERM handler: from then on the signal only sets the flag below.
void stop_at_checkpoint_on_sigterm();
bool termination_requested();

}  // namespace cytosol::harness
