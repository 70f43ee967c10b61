// outputs/parallel.h — the output files of a pass written side by side: each writer (SVG, PNG,
// .vtp, summary.json) reads only the scene and the maps, so after the passes they run in forked
// processes, one core each, and the caller waits for all of them. The command line and the
// Python module (python/) write through this, so both write the same files.
//
// Contract: every task runs exactly once, each process running its share in the given order;
// the files are the same as when written one after the other in that order, provided the
// heaviest task (run alone, here) does not depend on what the others evaluated (summary.json's
// numbers come from exact values; the drawings' doubles from the lazy numbers' intervals, which
// earlier exact evaluations tighten, so they keep their order among themselves). With jobs = 1, one task, or
// another thread running in this process (fork would copy only this one), the tasks run here,
// in order. A task that fails does not stop the others (every file that can be written is);
// the error is rethrown here once every process has ended — the first failing task's, in task
// order — with its type kept for InputError (the message of the bad-input
// catalogue) and std::runtime_error otherwise; a process killed by a signal is reported naming
// its files. A forked process runs only the tasks' C++ code and ends with _exit, so a caller
// embedded in an interpreter (the Python module, its lock released) may use it too.
#pragma once

#include "sciagraph/io/output_task.h"

#include <string>
#include <vector>

namespace sciagraph::outputs {

/// One output file and the call that writes it (io/output_task.h: io's multi-file writers hand
/// such tasks to a runner, and this is the command line's).
using io::OutputTask;

/// Runs the tasks in up to `jobs` processes (0 = one: forked writers were measured slower on
/// every scene tried, see parallel.cpp). Returns the processes used.
int write_outputs(const std::vector<OutputTask>& tasks, int jobs);

/// Create the output directory (and its parents). \throws InputError naming it when that fails.
void make_output_dir(const std::string& dir);

}  // namespace sciagraph::outputs
