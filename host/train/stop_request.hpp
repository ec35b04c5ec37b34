// Ctrl-C (SIGINT) and SIGTERM as a request to stop: the run finishes the episode it is in,
// writes its checkpoint and the rows so far, says how to go on (`vnhost run DIR --resume`),
// and exits 128 + the signal (130, 143), so that a killed-by-hand run keeps its work. The
// first signal only asks; the handler is then the default again, so a second Ctrl-C ends
// the process at once.
#pragma once

namespace vn::host {

// Installs the handlers for SIGINT and SIGTERM. `interrupt_waits`: a blocking wait (a
// sweep's waitpid) returns early with EINTR, so that the signal is seen at once; a run keeps
// its system calls restarting instead.
void watch_for_stop_signals(bool interrupt_waits = false);

// The signal that asked to stop, or 0.
int stop_signal();

// What a command throws once it has stopped on a signal and said what it kept: main exits
// with 128 + signal and prints nothing more.
struct Stopped {
  int signal;
};

}  // namespace vn::host
