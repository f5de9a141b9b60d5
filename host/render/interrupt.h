// Ctrl-C, SIGTERM, SIGHUP and SIGQUIT during a render: the first one asks the pass loop to stop
// after the current pass (the image and statistics are then written with what has accumulated,
// marked interrupted); a second one, a quarter of a second or more later, removes any temporary
// being written and ends the process at once (every output is written whole or not at all, so
// nothing half-written is left). A closed stdout (SIGPIPE, ignored) asks to stop the same way.
#pragma once

namespace spectrace {

// Installs the handlers (the command line does, once, for render and merge).
void install_interrupt_handlers();
// The signal that asked to stop (SIGINT or SIGTERM), or 0.
int interrupt_signal();
// For tests: as if that signal had arrived (0 clears it).
void request_interrupt(int signal);
// A write to stdout failed (its reader went away): stop as for SIGPIPE, unless a stop is asked already.
void report_stdout_closed();

}  // namespace spectrace
