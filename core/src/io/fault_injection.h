// A test hook for "killed at any moment": with LEGGEN_KILL_AT_WRITE=N in the environment, the
// process kills itself (SIGKILL, as `kill -9` would) at the Nth point where it writes a file:
// before, in the middle of and after every append, and before and after every atomic
// replacement. Tests walk N over every point of a run and check that resuming gives the run an
// uninterrupted process gives. Without the variable it costs one flag test per write.
#pragma once

namespace leggen::io {

/// Whether LEGGEN_KILL_AT_WRITE is set (then appends are written in two halves, with a point
/// between them, so that a kill can leave half a row as a real one can).
bool faultInjectionArmed();

/// Counts a write point; at the Nth, kills the process.
void writePoint();

}  // namespace leggen::io
