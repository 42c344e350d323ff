"""The plugin-enabled launcher (src-plugin/main.cpp) starts itself once more with glibc's malloc
asked for transparent huge pages (GLIBC_TUNABLES=glibc.malloc.hugetlb=1), keeps a user's own
tunables, and leaves them alone with WETGRAN_HUGEPAGES=0, on one rank and under mpirun. A deck
prints the variable as LIGGGHTS sees it (`variable ... getenv`)."""
import os
import subprocess

import pytest

from run_cases import mpi_command, mpi_env

HUGE = "glibc.malloc.hugetlb=1"
DECK = 'variable t getenv GLIBC_TUNABLES\nprint "tunables=[${t}]"\n'


def thp_mode():
    try:
        with open("/sys/kernel/mm/transparent_hugepage/enabled") as f:
            return f.read()
    except OSError:
        return "[never]"


def tunables_seen(liggghts, tmp_path, nprocs=1, **env_vars):
    deck = tmp_path / "in.tunables"
    deck.write_text(DECK)
    env = mpi_env()
    env.pop("GLIBC_TUNABLES", None)
    env.pop("WETGRAN_HUGEPAGES", None)
    env.update(env_vars)
    command = (mpi_command(nprocs) if nprocs > 1 else []) + [liggghts, "-in", str(deck), "-log", "none"]
    proc = subprocess.run(command, cwd=str(tmp_path), env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          universal_newlines=True, timeout=120)
    assert proc.returncode == 0, proc.stdout
    return [line[len("tunables=["):-1] for line in proc.stdout.splitlines() if line.startswith("tunables=[")]


needs_thp = pytest.mark.skipif("[never]" in thp_mode(), reason="the kernel gives no transparent huge pages")


@needs_thp
@pytest.mark.parametrize("nprocs", [1, 2])
def test_the_launcher_asks_for_huge_pages(liggghts, tmp_path, nprocs):
    # (print runs on rank 0 only: one line whatever the ranks.)
    assert tunables_seen(liggghts, tmp_path, nprocs) == [HUGE]


@needs_thp
def test_a_users_tunables_are_kept(liggghts, tmp_path):
    assert tunables_seen(liggghts, tmp_path, GLIBC_TUNABLES="glibc.malloc.check=0") == ["glibc.malloc.check=0:" + HUGE]
    # already asked for (or refused) by the user: left as it is
    assert tunables_seen(liggghts, tmp_path, GLIBC_TUNABLES="glibc.malloc.hugetlb=0") == ["glibc.malloc.hugetlb=0"]


def test_wetgran_hugepages_0_leaves_the_environment_alone(liggghts, tmp_path):
    assert tunables_seen(liggghts, tmp_path, WETGRAN_HUGEPAGES="0") == [""]


@needs_thp
def test_the_process_keeps_its_name(liggghts, tmp_path):
    # The kernel names a process after the file it exec'd: through /proc/self/exe that was
    # "exe", which ps, top, pkill and perf showed instead of the executable's name.
    deck = tmp_path / "in.wait"
    deck.write_text('print "ready"\nshell sleep 1\n')
    env = mpi_env()
    env.pop("GLIBC_TUNABLES", None)
    env.pop("WETGRAN_HUGEPAGES", None)
    proc = subprocess.Popen([liggghts, "-in", str(deck), "-log", "none"], cwd=str(tmp_path), env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
    try:
        output = []
        for line in proc.stdout:
            output.append(line)
            if line.strip() == "ready":
                break
        with open("/proc/{}/comm".format(proc.pid)) as f:
            name = f.read().strip()
        with open("/proc/{}/environ".format(proc.pid), "rb") as f:
            environment = f.read().split(b"\0")
        rest, _ = proc.communicate(timeout=60)
    finally:
        proc.kill()
    assert proc.returncode == 0, "".join(output) + rest
    assert HUGE.encode() in [v.split(b"=", 1)[1] for v in environment if v.startswith(b"GLIBC_TUNABLES=")]
    assert name == os.path.basename(os.path.realpath(liggghts))[:15]
