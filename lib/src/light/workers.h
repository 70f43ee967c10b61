// light/workers.h (private) — the light pass's exact per-receiver work in forked worker processes
// (workers.cpp; light_pass.cpp dispatches; docs/pipeline.md, "Workers", has the reasons).
//
// Why processes: the default build's Epeck is not thread-safe (CGAL_HAS_NO_THREADS; the
// thread-safe one costs 4×, docs/pipeline.md "Threads"), so cores are used by forking after the
// scene, the classification, the occluder units and the broad phase are built: each worker sees
// them copy-on-write and computes whole receivers. This process and jobs − 1 forked workers take
// receivers in chunks from a shared counter (guided, in index order); a worker sends each
// receiver's FaceOcclusion back through its pipe, losslessly: every coordinate and area as its
// exact GMP rational (numerator and denominator limbs, as in memory), pieces with holes in their
// vertex order, occluder lists and counts. This process rebuilds them as exact leaves (no lazy
// DAG below them) between its own receivers, and reports progress. A worker that dies or throws
// makes the pass throw, naming the worker and the signal or message, after every worker has
// been killed and reaped.
//
// fork copies only the calling thread: the pass forks only when this process runs one thread
// (checked in /proc/self/status; otherwise the work runs in process) — in the default build
// nothing in the pipeline starts a thread.
#pragma once

#include "sciagraph/light/occlusion.h"

#include <functional>
#include <vector>

namespace sciagraph::detail {

/// What the exact work of one receiver adds to the statistics.
struct ReceiverCounts {
  long long exact_pairs = 0, no_candidates = 0, booleans = 0, hulls = 0;
  ReceiverCounts& operator+=(const ReceiverCounts& o) {
    exact_pairs += o.exact_pairs;
    no_candidates += o.no_candidates;
    booleans += o.booleans;
    hulls += o.hulls;
    return *this;
  }
};

/// The cores this process may run on (its CPU affinity mask), at least 1.
int available_cores();

/// The number of threads of this process (1 where /proc is not there to ask).
int thread_count();

/// How many processes should do the exact work: `jobs` (0 = available_cores()), at most one per
/// receiver, and 1 when the estimated work (candidate units summed over the receivers) is below
/// `min_work` (a fork and the wire cost more than they save) or when other threads run.
int worker_count(int jobs, long long receivers, long long work, long long min_work);

struct WorkerRun {
  ReceiverCounts counts;     ///< summed over every receiver
  double seconds_encode = 0; ///< seconds, summed over the workers (each timing its own): results into bytes
  double seconds_decode = 0; ///< CPU seconds in this process: the bytes back into results
};

/// Runs `work(i, faces[i])` for every i of `receivers` in this process and jobs − 1 forked ones,
/// and rebuilds here, exactly, each faces[i] a worker computed (see the top of this file).
/// `progress(done, total)` as receivers are done here or arrive; `hook(worker, face)` runs in
/// each forked worker (1 … jobs − 1) at its start (face −1) and before each of its receivers
/// (tests inject failures). \throws std::runtime_error when a worker dies (naming the signal),
/// exits early or throws (its message); no worker is left running or unreaped.
/// `here_first`: receivers (not in `receivers`) this process does itself, first, while the
/// workers start on the others — the heaviest, whose results would cost the most to send (a
/// ground under a city: thousands of holes, each vertex evaluated exactly to be encoded).
/// \pre jobs >= 2; this process runs one thread.
WorkerRun run_workers(const std::vector<int>& receivers, int jobs,
                      const std::function<ReceiverCounts(int, FaceOcclusion&)>& work,
                      std::vector<FaceOcclusion>& faces,
                      const std::function<void(long long, long long)>& progress,
                      const std::function<void(int, int)>& hook, const std::vector<int>& here_first = {});

}  // namespace sciagraph::detail
