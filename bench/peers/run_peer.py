#!/usr/bin/python3
"""Runs one peer code on the bonded FCC lattice and appends its figures as a JSON line.

Usage: run_peer.py CODE PREFIX M THREADS STEPS OUT.jsonl   (CODE: yade or esys)

The peer prints "RESULT key=value ..." (yade_fcc.py, esys_fcc.py); those keys, the exit status
and the peak memory go into the line, with code, M and threads. Peak memory is the largest sum
of VmRSS over the process tree, sampled every 0.2 s: ESyS runs one MPI process per rank, so the
largest single process would undercount it.
"""
import json
import os
import subprocess
import sys
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def command(code, prefix, threads, steps):
    if code == "yade":
        return ["yade", f"-j{threads}", "-n", "-x", os.path.join(HERE, "yade_fcc.py"), prefix, str(steps)]
    if code == "esys":
        return ["mpirun", "--allow-run-as-root", "--bind-to", "none", "--mca", "mpi_yield_when_idle", "1",
                "--oversubscribe", "-np", str(threads + 1),
                "esysparticle", os.path.join(HERE, "esys_fcc.py"), prefix, str(steps), str(threads)]
    sys.exit(f"run_peer.py: unknown code {code!r} (yade or esys)")


def children_of():
    parents = {}
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                with open(f"/proc/{entry}/stat") as f:
                    parent = int(f.read().rsplit(")", 1)[1].split()[1])
                parents.setdefault(parent, []).append(int(entry))
            except (OSError, IndexError, ValueError):
                pass  # the process ended while we looked
    return parents


def tree_rss_kb(root):
    parents, todo, total = children_of(), [root], 0
    while todo:
        pid = todo.pop()
        todo += parents.get(pid, [])
        try:
            with open(f"/proc/{pid}/status") as f:
                total += sum(int(line.split()[1]) for line in f if line.startswith("VmRSS:"))
        except OSError:
            pass
    return total


def main():
    if len(sys.argv) != 7:
        sys.exit(__doc__.split("\n\n")[1])
    code, prefix, M, threads, steps, out = sys.argv[1:]
    cmd = command(code, prefix, int(threads), int(steps))
    started = time.time()
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    lines = []
    reader = threading.Thread(target=lambda: lines.extend(proc.stdout))
    reader.start()
    peak_kb = 0
    while proc.poll() is None:
        peak_kb = max(peak_kb, tree_rss_kb(proc.pid))
        time.sleep(0.2)
    reader.join()
    record = {}
    result = [line for line in lines if line.startswith("RESULT ")]
    for pair in (result[-1].split()[1:] if result else []):
        key, value = pair.split("=", 1)
        try:
            record[key] = float(value)
        except ValueError:
            record[key] = value
    # What was asked for wins over what the peer printed (YADE's threads is its OpenMP team).
    record.update({"code": code, "M": int(M), "threads": int(threads), "rc": proc.returncode,
                   "wall_s": round(time.time() - started, 3), "peak_rss_kb": peak_kb, "cmd": " ".join(cmd)})
    with open(out, "a") as f:
        f.write(json.dumps(record) + "\n")
    shown = {k: record.get(k) for k in ("rc", "s_per_step", "bond_steps_per_s", "peak_rss_kb")}
    print(f"{code} M={M} T={threads}: {json.dumps(shown)}")
    if not result:
        sys.stdout.write("".join(lines[-20:]))


if __name__ == "__main__":
    main()
