#!/usr/bin/python3
"""castor sweep on a Dask cluster (Debian's python3-distributed): each run of the sweep is one
Dask task, `castor sweep SPEC --out DIR --run ID` on a worker; a task whose worker dies is
rescheduled on another (Dask does that), and a task that fails is retried. castor itself skips
finished runs, retries a crashed run once and records a failed one, so the results are the same as
the local engine's; results.csv is rebuilt at the end with `castor sweep --collect`.

  /usr/bin/python3 tools/sweep_dask.py SPEC --scheduler tcp://HOST:PORT [--out DIR] [--castor PATH] [--command cfd]
  (castor sweep SPEC --engine dask --scheduler tcp://HOST:PORT runs this; castor cfd STUDY --engine dask
  runs it with --command cfd, and then each task is one CFD case, `castor cfd STUDY --out DIR --run ID`)

Assumes castor at the same path on every worker. The output folder should be shared; if it is not,
each task also returns its summary.json and this script writes it into the local folder, so the
results table is complete (keep = "summary": the CSVs stay on the workers).
"""
import argparse
import json
import os
import subprocess
import sys
import time


def fail(msg, code=2):
    print(f"sweep_dask.py: {msg}", file=sys.stderr)
    sys.exit(code)


def run_one(castor, command, spec, out, run_id, index):
    """One run on a worker. Returns (id, exit status, summary.json text or None, last log line)."""
    import ctypes
    import signal

    def die_with_worker():
        # A worker killed mid-run takes its castor with it, so a rescheduled task never races it.
        ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGKILL)  # PR_SET_PDEATHSIG

    # castor sweep's tasks are given their run's place in the plan, so each loads only its own scene.
    where = ["--run-index", str(index)] if command == "sweep" else []
    p = subprocess.run([castor, command, spec, "--out", out, "--run", run_id, *where, "-j", "1"],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, preexec_fn=die_with_worker)
    if p.returncode < 0 or p.returncode == 130:
        raise RuntimeError(f"run {run_id}: castor stopped by a signal ({p.returncode}); retry it")
    summary = None
    path = os.path.join(out, "runs", run_id, "summary.json")
    if os.path.exists(path):
        with open(path) as f:
            summary = f.read()
    last = (p.stderr.strip().splitlines() or [""])[-1]
    return run_id, p.returncode, summary, last


def finished(out, run_id):
    try:
        with open(os.path.join(out, "runs", run_id, "summary.json")) as f:
            return json.load(f).get("status") in ("completed", "diverged")
    except (OSError, ValueError):
        return False


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("spec")
    ap.add_argument("--scheduler", required=True)
    ap.add_argument("--out")
    ap.add_argument("--castor", default="castor")
    ap.add_argument("--retries", type=int, default=2, help="retries of a failed task (a dead worker's are rescheduled anyway)")
    ap.add_argument("--command", default="sweep", choices=["sweep", "cfd"], help="castor's subcommand the tasks run")
    a = ap.parse_args()
    spec = os.path.abspath(a.spec)
    default_out = os.path.join("out", "sweeps" if a.command == "sweep" else "cfd", os.path.splitext(os.path.basename(spec))[0])
    out = os.path.abspath(a.out or default_out)

    # The plan validates every combination before anything is submitted.
    plan = subprocess.run([a.castor, a.command, spec, "--out", out, "--plan"], stdout=subprocess.PIPE, text=True)
    if plan.returncode != 0:
        sys.exit(plan.returncode)
    ids = [line.split("\t", 1)[0] for line in plan.stdout.splitlines() if line.strip()]
    # Each task is given its run's place in the plan too (castor sweep loads only its own scene).
    # castor cfd knows a finished case by its summary's case hash as well: it skips those itself.
    todo = [(i, index) for index, i in enumerate(ids) if a.command != "sweep" or not finished(out, i)]

    try:
        from distributed import Client, as_completed
    except ImportError:
        fail("python3-distributed is not installed (tools/install_deps.sh installs it)", 1)
    try:
        client = Client(a.scheduler, timeout=20)
    except OSError as e:
        fail(f"--scheduler {a.scheduler}: cannot connect ({e})")
    print(f"sweep_dask.py: {len(ids)} runs, {len(ids) - len(todo)} already done, {len(todo)} submitted to {a.scheduler}"
          f" ({len(client.scheduler_info()['workers'])} workers)", file=sys.stderr)
    futures = [client.submit(run_one, a.castor, a.command, spec, out, i, index, key=f"castor-run-{i}", pure=False,
                             retries=a.retries)
               for i, index in todo]
    done = failed = 0
    start = time.monotonic()
    try:
        for fut in as_completed(futures):
            try:
                run_id, code, summary, last = fut.result()
            except Exception as e:  # retries used up
                failed += 1
                print(f"sweep_dask.py: {e}", file=sys.stderr)
                continue
            done += 1
            if code not in (0, 3):  # 3: the run diverged, which is a result
                failed += 1
                print(f"sweep_dask.py: run {run_id}: exit {code}: {last}", file=sys.stderr)
            if summary is not None and not finished(out, run_id):  # no shared folder: keep what came back
                os.makedirs(os.path.join(out, "runs", run_id), exist_ok=True)
                with open(os.path.join(out, "runs", run_id, "summary.json"), "w") as f:
                    f.write(summary)
            left = len(todo) - done
            eta = (time.monotonic() - start) / done * left
            print(f"sweep_dask.py: {done}/{len(todo)} done, {failed} failed, ETA {eta:.0f} s", file=sys.stderr)
    except KeyboardInterrupt:
        client.cancel(futures)
        print("sweep_dask.py: interrupted; the finished runs are kept, run the same command again to resume", file=sys.stderr)
        subprocess.run([a.castor, a.command, spec, "--out", out, "--collect"])
        sys.exit(130)
    client.close()
    c = subprocess.run([a.castor, a.command, spec, "--out", out, "--collect"])
    # 6: some runs failed, as castor sweep says; castor cfd says 1
    sys.exit(c.returncode or ((6 if a.command == "sweep" else 1) if failed else 0))


if __name__ == "__main__":
    main()
