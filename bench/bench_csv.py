"""pandas.read_csv beside bench_csv --log: the same files, best of 3 runs
from the page cache.  usage: python3 bench/bench_csv.py FILE...
The lab logs begin with '#' comment lines; both ways of skipping them are
timed (comment='#', skiprows=N) and the faster one is reported.  One line
each: "pandas FILE MB ROWS WALL_S MB/s CPU_S MB/s (checksum ...)"."""
import os
import sys
import time

import pandas as pd


def best_of(f, n=3):
    wall, cpu, df = float("inf"), float("inf"), None
    for _ in range(n):
        t0, c0 = time.perf_counter(), time.process_time()
        df = f()
        wall = min(wall, time.perf_counter() - t0)
        cpu = min(cpu, time.process_time() - c0)
    return wall, cpu, df


for path in sys.argv[1:]:
    with open(path, "rb") as fh:
        data = fh.read()  # into the page cache, as bench_csv does
    skip = 0
    for line in data.split(b"\n"):
        if not line.startswith(b"#"):
            break
        skip += 1
    del data
    r1 = best_of(lambda: pd.read_csv(path, comment="#"))
    r2 = best_of(lambda: pd.read_csv(path, skiprows=skip))
    wall, cpu, df = r1 if r1[0] <= r2[0] else r2
    mb = os.path.getsize(path) / 1e6
    print("pandas %s %.3f %d %.4f %.1f %.4f %.1f (checksum %.10g)"
          % (path, mb, len(df), wall, mb / wall, cpu, mb / cpu, df.iloc[:, 1].sum()))
