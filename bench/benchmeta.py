"""Records how a benchmark's results were obtained (date, command, machine), next to them:
bench/results/<name>.meta.json, read by make_performance_doc.py; and stops a long run that
shares the cores while a benchmark measures (`paused`)."""
import contextlib
import json
import os
import platform
import shlex
import signal
import subprocess
import sys
import time


def machine():
    cpu = "unknown"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    try:
        liggghts = subprocess.run(["dpkg-query", "-W", "-f", "${Version}", "libliggghts3"], stdout=subprocess.PIPE,
                                  stderr=subprocess.DEVNULL, text=True).stdout.strip()
    except OSError:
        liggghts = "unknown"
    return {"cpu": cpu, "cores": os.cpu_count(), "os": platform.platform(), "python": platform.python_version(),
            "libliggghts3": liggghts}


def add_run_options(parser, root, work, name):
    """The options every benchmark that runs the deck shares: the executable, where its runs go
    (runs/WORK), and NAME of what it writes in bench/results."""
    parser.add_argument("--liggghts", default=os.path.join(root, "build", "liggghts"))
    parser.add_argument("--work", default=os.path.join(root, "runs", work))
    parser.add_argument("--name", default=name)
    parser.add_argument("--out", default=os.path.join(root, "bench", "results"))


def write_meta(out_dir, name, started):
    command = [os.path.relpath(sys.argv[0])] + sys.argv[1:]
    meta = {"name": name, "date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
            "command": "/usr/bin/python3 " + " ".join(shlex.quote(a) for a in command),
            "wall_s": round(time.time() - started, 1), "machine": machine()}
    with open(os.path.join(out_dir, name + ".meta.json"), "w") as f:
        json.dump(meta, f, indent=1)
    return meta


def pids_matching(pattern):
    """The processes whose command line matches `pattern` (pgrep -f), this one excepted."""
    if not pattern:
        return []
    out = subprocess.run(["pgrep", "-f", pattern], stdout=subprocess.PIPE, text=True).stdout.split()
    return [int(p) for p in out if int(p) != os.getpid()]


def log_pause(log, what):
    """Appends "<epoch> stop|cont" to `log` (read by splitbottom_runs.read_pause_log); nothing
    without a log."""
    if log:
        with open(log, "a") as f:
            f.write("{:.1f} {}\n".format(time.time(), what))


def signal_all(pids, sig):
    """Sends sig to every pid still there."""
    for pid in pids:
        try:
            os.kill(pid, sig)
        except ProcessLookupError:
            pass


@contextlib.contextmanager
def paused(pattern, log=None):
    """Stops (SIGSTOP) the processes matching `pattern` for the block and lets them go on
    (SIGCONT) after it, also on error; nothing when `pattern` is empty. With a log, says when
    (log_pause), so that a long run's times can leave the pause out (bench/paper_cost.py)."""
    stopped = pids_matching(pattern)
    try:
        signal_all(stopped, signal.SIGSTOP)
        if stopped:
            log_pause(log, "stop")
        yield stopped
    finally:
        signal_all(stopped, signal.SIGCONT)
        if stopped:
            log_pause(log, "cont")
