#!/usr/bin/python3
"""A sharded sun study on a dask.distributed cluster: each shard one task, then the exact merge.

    examples/dask_sunstudy.py STUDY.json OUT --shards N [--workers W | --scheduler ADDRESS]
                              [--sciagraph PATH] [--formats LIST] [--retries R] [-q]

Each task runs `sciagraph sunstudy STUDY --shard k/N -o TMP -q --jobs 1` as a subprocess on a
worker, reads the partial map it wrote (the lossless text form, docs/sunstudy.md, "Sharded runs")
back as bytes and returns them to this client, which writes OUT/shard-k/sun_hours.k-of-N.partial
and, once every shard is in, runs `sciagraph merge STUDY PARTIALS -o OUT` here. The outputs are
the same files as one `sciagraph sunstudy STUDY -o OUT` writes (but its timings).

Why the bytes come back rather than a path: the workers then need no output directory shared
with the client (only the binary, the study file and its scene at the same paths, read-only), a
worker's scratch space is freed as soon as its task ends, and a task that dask re-runs on another
worker (a lost worker, --retries) cannot leave a half-written partial where the merge looks.
A partial is small next to the work (a day of the lecture study or of the DH_01 district: 70-300
kB per shard), so the copy through the scheduler costs little.

--workers W starts a LocalCluster of W worker processes with one thread each (each task is one
single-threaded sciagraph process); --scheduler ADDRESS (tcp://host:8786) uses a running cluster.
No dashboard is started and nothing is fetched: it runs offline. Needs Debian's python3-distributed
(scripts/setup.sh installs it), hence /usr/bin/python3 rather than `env python3`.

Prints a line per finished shard and a one-line summary; exit status 0 on success, 1 when a
shard or the merge failed (its error is printed), 2 on bad arguments.
"""
import argparse
import logging
import os
import socket
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_SCIAGRAPH = os.path.join(HERE, os.pardir, "build", "tools", "sciagraph")


def run_shard(sciagraph, study, k, n):
    """On a worker: shard k of n of the study; returns its partial map as bytes and its timings."""
    t0 = time.monotonic()
    with tempfile.TemporaryDirectory(prefix=f"sciagraph-shard-{k}-of-{n}-") as tmp:
        cmd = [sciagraph, "sunstudy", study, "--shard", f"{k}/{n}", "-o", tmp, "-q", "--jobs", "1"]
        p = subprocess.run(cmd, capture_output=True, text=True)
        if p.returncode != 0:
            raise RuntimeError(f"shard {k}/{n} on {socket.gethostname()}: `{' '.join(cmd)}` exited with "
                               f"{p.returncode}: {p.stderr.strip() or p.stdout.strip()}")
        with open(os.path.join(tmp, f"sun_hours.{k}-of-{n}.partial"), "rb") as f:
            partial = f.read()
    try:
        from distributed import get_worker
        where = get_worker().address
    except (ImportError, ValueError):
        where = socket.gethostname()
    return {"k": k, "partial": partial, "seconds": time.monotonic() - t0, "worker": where,
            "summary": p.stdout.strip()}


def parse_args(argv):
    ap = argparse.ArgumentParser(description="Run a sun study's shards on a dask.distributed cluster and merge them.")
    ap.add_argument("study", help="the study file (.json)")
    ap.add_argument("out", help="output directory (the merged outputs, and shard-k/ with each partial map)")
    ap.add_argument("--shards", type=int, required=True, metavar="N", help="number of shards (tasks)")
    where = ap.add_mutually_exclusive_group()
    where.add_argument("--workers", type=int, metavar="W",
                       help="start a LocalCluster of W worker processes, one thread each (default: 2)")
    where.add_argument("--scheduler", metavar="ADDRESS", help="use the running cluster at ADDRESS (tcp://host:8786)")
    ap.add_argument("--sciagraph", default=DEFAULT_SCIAGRAPH, metavar="PATH",
                    help="the sciagraph binary, at this path on every worker (default: the checkout's build)")
    ap.add_argument("--formats", help="outputs of the merge (as for sciagraph sunstudy --formats)")
    ap.add_argument("--retries", type=int, default=1, help="times dask re-runs a failed shard (default 1)")
    ap.add_argument("-q", "--quiet", action="store_true", help="no line per shard")
    a = ap.parse_args(argv)
    if a.shards < 1:
        ap.error(f"--shards {a.shards}: expected at least 1")
    if a.workers is not None and a.workers < 1:
        ap.error(f"--workers {a.workers}: expected at least 1")
    if not os.path.isfile(a.study):
        ap.error(f"{a.study}: no such study file")
    a.sciagraph = os.path.abspath(a.sciagraph)
    if not os.access(a.sciagraph, os.X_OK):
        ap.error(f"--sciagraph {a.sciagraph}: not an executable (build it: ninja -C build tools/sciagraph)")
    # The workers may run in other directories: they get the absolute path. The merge runs here
    # with the path as given, which sun_hours.json records ("study"), as one run would.
    a.study_given = a.study
    a.study = os.path.abspath(a.study)
    return a


def connect(a):
    """A client of the cluster asked for, and a description of it."""
    from distributed import Client, LocalCluster
    if a.scheduler:
        client = Client(a.scheduler)
        n = len(client.scheduler_info().get("workers", {}))
        return client, None, f"{n} workers at {a.scheduler}"
    w = a.workers or 2
    cluster = LocalCluster(n_workers=w, threads_per_worker=1, processes=True, dashboard_address=None,
                           silence_logs=logging.ERROR, local_directory=tempfile.gettempdir())
    return Client(cluster), cluster, f"a LocalCluster of {w} workers"


def main(argv=None):
    a = parse_args(sys.argv[1:] if argv is None else argv)
    try:
        from distributed import as_completed
    except ImportError:
        print("dask_sunstudy: needs dask.distributed (Debian: apt-get install python3-distributed)", file=sys.stderr)
        return 2
    t0 = time.monotonic()
    client, cluster, described = connect(a)
    n = a.shards
    results = {}
    try:
        futures = [client.submit(run_shard, a.sciagraph, a.study, k, n, key=f"sciagraph-shard-{k}-of-{n}",
                                 pure=False, retries=a.retries) for k in range(1, n + 1)]
        for fut in as_completed(futures):
            try:
                r = fut.result()
            except Exception as e:  # the task's exception, re-raised here by dask
                print(f"dask_sunstudy: {e}", file=sys.stderr)
                return 1
            k = r["k"]
            d = os.path.join(a.out, f"shard-{k}")
            os.makedirs(d, exist_ok=True)
            path = os.path.join(d, f"sun_hours.{k}-of-{n}.partial")
            with open(path, "wb") as f:
                f.write(r["partial"])
            results[k] = (path, r)
            if not a.quiet:
                print(f"dask_sunstudy: shard {k}/{n} done on {r['worker']} in {r['seconds']:.2f} s, "
                      f"{len(r['partial'])} bytes ({len(results)}/{n})", flush=True)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    t_shards = time.monotonic() - t0
    parts = [results[k][0] for k in range(1, n + 1)]
    cmd = [a.sciagraph, "merge", a.study_given, *parts, "-o", a.out, "-q"]
    if a.formats:
        cmd += ["--formats", a.formats]
    tm = time.monotonic()
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        print(f"dask_sunstudy: `{' '.join(cmd)}` exited with {p.returncode}: {p.stderr.strip()}", file=sys.stderr)
        return 1
    t_merge = time.monotonic() - tm
    secs = [results[k][1]["seconds"] for k in range(1, n + 1)]
    print(f"dask_sunstudy: {os.path.basename(a.study)} in {n} shards on {described}: shards "
          f"{min(secs):.2f}-{max(secs):.2f} s each (sum {sum(secs):.2f} s, {t_shards:.2f} s wall"
          f"{' with the cluster' + chr(39) + 's start' if cluster is not None else ''}), merge {t_merge:.2f} s, total {time.monotonic() - t0:.2f} s; wrote {a.out} "
          f"(merge: {p.stdout.strip().split('; wrote ')[0].removeprefix('merge: ')})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
