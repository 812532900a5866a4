#pragma once
// Progress of a long command on stderr: a one-line bar "[#####.....] 2/5 reading" on a terminal, one
// line per step otherwise (logs).

namespace likeness::cli {

// Step `step` of `steps` of `command`, now doing `what`; the last step ends the bar's line.
void printProgress(const char* command, int step, int steps, const char* what);

}  // namespace likeness::cli
