#!/usr/bin/env python3
"""Stops the runs whose command line matches a pattern (a long paper-scene run, while a build or
a benchmark needs the cores) and lets them go on, saying when in a log, so that
bench/paper_cost.py --pause-log leaves the pauses out of the run's times.

    /usr/bin/python3 bench/pause_runs.py stop "liggghts -in" --log /var/tmp/wetgran/paper/pauses.log
    make -C build ...   # or a benchmark
    /usr/bin/python3 bench/pause_runs.py cont "liggghts -in" --log /var/tmp/wetgran/paper/pauses.log

(A study with --pause stops the runs for its rounds itself.)
"""
import argparse
import os
import signal
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import benchmeta  # noqa: E402


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("action", choices=("stop", "cont"))
    p.add_argument("pattern", help="pgrep -f pattern of the processes")
    p.add_argument("--log", required=True, help="the pause log (lines '<epoch> stop|cont')")
    args = p.parse_args(argv)
    pids = benchmeta.pids_matching(args.pattern)
    if not pids:
        raise SystemExit("pause_runs: no process matches {!r}".format(args.pattern))
    benchmeta.signal_all(pids, signal.SIGSTOP if args.action == "stop" else signal.SIGCONT)
    benchmeta.log_pause(args.log, args.action)
    print("pause_runs: {} {} process(es): {}".format(args.action, len(pids), " ".join(map(str, pids))))


if __name__ == "__main__":
    main()
