"""One capsph child process, and what it cost.

CPU seconds come from the child's own resource usage (os.wait4): a one-thread run's CPU time
hardly changes when other jobs share the machine, while its wall time does, so the CPU time is
the cost figure and the wall time is only recorded next to it.
"""
import dataclasses
import os
import subprocess
import time
import tomllib


@dataclasses.dataclass
class ChildResult:
    exit_code: int
    cpu_seconds: float
    wall_seconds: float
    log_path: str

    def log_tail(self, lines=3):
        try:
            with open(self.log_path, errors="replace") as f:
                text = [l.strip() for l in f if l.strip()]
        except OSError:
            return ""
        return " | ".join(text[-lines:])


def run_child(argv, log_path, threads=1):
    """Runs argv with OMP_NUM_THREADS=threads, its stdout and stderr into log_path."""
    # OMP_PROC_BIND=false: a bound one-thread child pins itself to the first core, and two
    # children of a parallel sweep would then share it (docs/study.md says the same).
    env = dict(os.environ, OMP_NUM_THREADS=str(threads), OMP_PROC_BIND="false")
    start = time.monotonic()
    with open(log_path, "w") as log:
        proc = subprocess.Popen(argv, stdout=log, stderr=subprocess.STDOUT, env=env)
        try:
            _, status, usage = os.wait4(proc.pid, 0)
        except KeyboardInterrupt:
            proc.wait()  # the child got the SIGINT too: it checkpoints and stops
            raise
    proc.returncode = os.waitstatus_to_exitcode(status)
    return ChildResult(proc.returncode, usage.ru_utime + usage.ru_stime,
                       time.monotonic() - start, log_path)


def status_of(child, unknown_key=None):
    """A short status word for an exit code (the capsph exit codes of README.md)."""
    code = child.exit_code
    if code == 0:
        return "ok"
    if code == 3:
        return "diverged"
    if code == 2:
        tail = child.log_tail(5)
        if unknown_key and "unknown key" in tail and unknown_key in tail:
            return "not available in this build"
        return "bad input: " + child.log_tail(1)
    if code in (130, 143):
        return "interrupted"
    if code < 0:
        return f"killed by signal {-code}"
    return f"failed (exit {code}): " + child.log_tail(1)


def read_run_record(run_dir):
    """run.toml of a capsph run (docs/output_format.md), or {} when there is none."""
    try:
        with open(os.path.join(run_dir, "run.toml"), "rb") as f:
            return tomllib.load(f)
    except (OSError, tomllib.TOMLDecodeError):
        return {}


def program_of(record):
    """The version, physics revision and build entries of a run record or a calibration file
    (None for an entry an older program did not write)."""
    run = record.get("run", record.get("calibration", {}))
    out = {k: run.get(k, "") for k in ("code_version", "git_description", "build")}
    out["physics_revision"] = run.get("physics_revision")
    return out


def read_series(run_dir):
    """series.csv as a dict of column name -> list of floats (comment lines skipped)."""
    with open(os.path.join(run_dir, "series.csv")) as f:
        lines = [l for l in f if not l.startswith("#")]
    names = lines[0].strip().split(",")
    cols = {n: [] for n in names}
    for line in lines[1:]:
        for n, v in zip(names, line.strip().split(",")):
            cols[n].append(float(v))
    return cols
