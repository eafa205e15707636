#pragma once
// a stop asked for from outside the run: SIGINT or SIGTERM. the driver looks at it after every
// step (a volatile read) and checkpoints before it stops, so an interval of minutes does not
// delay the stop and nothing done is lost.
namespace talus::runner {

// SIGINT and SIGTERM make a running run checkpoint and stop after the step under way.
// the request stays until cleared: every run of the process (a sweep's cases) stops on it.
void install_signal_handlers();

// the signal a stop was asked for with (0: none): a sweep hands out no case after one.
int stop_signal();

}  // namespace talus::runner
