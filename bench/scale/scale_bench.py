#!/usr/bin/env python3
"""Scaling benchmark of swima-swarm: real-time factor, CPU, memory, discovery, losses and
telemetry latency against the number of agents. Python 3 standard library only.

Each run starts `swarm server` and `swarm sim` as two processes (what `swarm run` does, with
the same flags), each under GNU time (`/usr/bin/time -v`) for its CPU time and peak RSS, all
pinned with `taskset`. The sim's and the server's JSON reports are merged as `swarm run`
merges them. See README.md in this folder for the columns.

  scale_bench.py --swarm build/bin/swarm --out bench/results [--quick] [--agents 10 100 ...]
  scale_bench.py --report-only --out bench/results     # table and plot from scale.json
"""

import argparse
import datetime
import hashlib
import json
import os
import platform
import shutil
import signal
import statistics
import subprocess
import sys
import threading
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.abspath(os.path.join(HERE, "..", ".."))

DEFAULT_AGENTS = [10, 100, 1000, 3000, 10000]
QUICK_AGENTS = [10, 100, 1000]


# --------------------------------------------------------------------------- helpers

def log(msg):
    print(f"[scale {time.strftime('%H:%M:%S')}] {msg}", file=sys.stderr, flush=True)


def per_n(spec, n, name):
    """'60' or '1000:60,3000:10,10000:5' (upper bound of N : value; the first that fits)."""
    if ":" not in spec:
        return float(spec)
    pairs = []
    for part in spec.split(","):
        bound, value = part.split(":")
        pairs.append((float("inf") if bound in ("", "inf", "*") else int(bound), float(value)))
    for bound, value in sorted(pairs):
        if n <= bound:
            return value
    raise SystemExit(f"--{name} '{spec}' has no value for N = {n} (add '*:VALUE')")


def parse_gnu_time(path):
    """User, system and max RSS from a `/usr/bin/time -v -o path` file."""
    out = {}
    try:
        with open(path) as f:
            for line in f:
                key, _, value = line.strip().rpartition(": ")
                if key == "User time (seconds)":
                    out["user_s"] = float(value)
                elif key == "System time (seconds)":
                    out["sys_s"] = float(value)
                elif key == "Maximum resident set size (kbytes)":
                    out["max_rss_kb"] = int(value)
                elif key == "Exit status":
                    out["exit_status"] = int(value)
                elif line.startswith("Command terminated by signal"):
                    out["signal"] = "signal " + line.split()[-1]
    except OSError:
        pass
    if "user_s" in out:
        out["cpu_s"] = round(out["user_s"] + out["sys_s"], 3)
    return out


def read_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return {}


def last_sim_time(out_dir):
    """Sim time of the last complete line of telemetry.csv (progress of a run still going)."""
    path = os.path.join(out_dir, "telemetry.csv")
    try:
        with open(path, "rb") as f:
            f.seek(0, os.SEEK_END)
            size = f.tell()
            f.seek(max(0, size - 4096))
            lines = f.read().decode(errors="replace").splitlines()
    except OSError:
        return None
    for line in reversed(lines[:-1] if len(lines) > 1 else lines):
        parts = line.split(",")
        if len(parts) > 3:
            try:
                return float(parts[2])
            except ValueError:
                continue
    return None


def proc_status(pid, field):
    try:
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith(field + ":"):
                    return int(line.split()[1])
    except OSError:
        pass
    return None


def mem_available_gb():
    try:
        with open("/proc/meminfo") as f:
            for line in f:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) / 1048576
    except OSError:
        pass
    return None


def time_child(pid):
    """The swarm process under a /usr/bin/time process."""
    try:
        with open(f"/proc/{pid}/task/{pid}/children") as f:
            kids = [int(k) for k in f.read().split()]
        return kids[0] if kids else None
    except OSError:
        return None


class Proc:
    """A process started as `taskset -c CPUS /usr/bin/time -v -o FILE cmd...`, own session."""

    def __init__(self, name, cmd, cpus, time_file, stderr_file, stdout=subprocess.DEVNULL):
        self.name = name
        self.time_file = time_file
        self.stderr_file = stderr_file
        full = ["taskset", "-c", cpus, "/usr/bin/time", "-v", "-o", time_file] + cmd
        self.cmdline = " ".join(full)
        self.err = open(stderr_file, "w")
        self.start = time.time()
        self.p = subprocess.Popen(full, stdout=stdout, stderr=self.err, start_new_session=True)
        self.end = None
        self.hwm_kb = 0  # polled VmHWM, a cross-check of GNU time's figure
        self.cpu_s = None  # polled utime + stime, used when GNU time has no figure
        self.kid = None

    def poll(self):
        if self.end is None and self.p.poll() is not None:
            self.end = time.time()
            self.err.close()
        elif self.end is None:
            kid = time_child(self.p.pid)
            if kid:
                self.kid = kid
                self.hwm_kb = max(self.hwm_kb, proc_status(kid, "VmHWM") or 0)
                self.cpu_s = proc_cpu_s(kid) or self.cpu_s
        return self.end is not None

    def terminate(self):
        """SIGTERM to swarm itself (it stops cleanly and writes its report); GNU time stays."""
        kid = time_child(self.p.pid)
        if kid:
            try:
                os.kill(kid, signal.SIGTERM)
            except ProcessLookupError:
                pass

    def kill(self):
        """SIGKILL to swarm (GNU time then still reports); the whole session if that is not
        enough (our own session only)."""
        kid = time_child(self.p.pid)
        if kid:
            try:
                os.kill(kid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            try:
                self.p.wait(timeout=10)
                return
            except subprocess.TimeoutExpired:
                pass
        try:
            os.killpg(self.p.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass

    def stderr_tail(self, n=5):
        try:
            with open(self.stderr_file, errors="replace") as f:
                text = f.read().replace("\r", "\n")
            return [l for l in text.splitlines() if l.strip()][-n:]
        except OSError:
            return []


class NoProc:
    """Stands in for the server in sim-only runs."""
    name, time_file, hwm_kb, cpu_s = "none", "/nonexistent", 0, None

    def __init__(self):
        self.start = self.end = time.time()

    def poll(self):
        return True

    def terminate(self):
        pass

    def kill(self):
        pass

    def stderr_tail(self, n=5):
        return []


class EchoReader:
    """`swarm echo agent_telemetry` in the background; stamps each line with the wall clock."""

    def __init__(self, swarm, domain, cpus, agent=None):
        cmd = ["taskset", "-c", cpus, swarm, "echo", "agent_telemetry", "--domain", str(domain)]
        if agent is not None:
            cmd += ["--agent", str(agent)]
        self.p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                                  start_new_session=True, bufsize=0)
        self.lines = []  # (arrival wall s, raw line)
        self.t = threading.Thread(target=self._read, daemon=True)
        self.t.start()

    def _read(self):
        buf = b""
        while True:
            chunk = self.p.stdout.read(65536)
            if not chunk:
                break
            now = time.time()
            buf += chunk
            *full, buf = buf.split(b"\n")
            for line in full:
                self.lines.append((now, line))

    def stop(self):
        try:
            os.killpg(self.p.pid, signal.SIGTERM)
        except ProcessLookupError:
            pass
        try:
            self.p.wait(timeout=5)
        except subprocess.TimeoutExpired:
            os.killpg(self.p.pid, signal.SIGKILL)
            self.p.wait()
        self.t.join(timeout=5)

    def samples(self):
        out = []
        for arrival, raw in self.lines:
            try:
                j = json.loads(raw)
                out.append((arrival, int(j["agent_id"]), float(j["time_s"])))
            except (ValueError, KeyError):
                continue
        return out


def proc_cpu_s(pid):
    """utime + stime of a process in seconds, or None."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            fields = f.read().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")
    except (OSError, IndexError, ValueError):
        return None


def wait_until_idle(proc, timeout_s, window_s=3.0, busy_below=0.1):
    """Waits until the swarm process under `proc` has used < busy_below cores over window_s
    (after at least 1 CPU s): the server has finished its initial plan and waits for a clock.
    Returns the seconds waited."""
    t0 = time.time()
    history = []
    while time.time() - t0 < timeout_s and not proc.poll():
        kid = time_child(proc.p.pid)
        cpu = proc_cpu_s(kid) if kid else None
        now = time.time()
        if cpu is not None:
            history.append((now, cpu))
            old = [h for h in history if now - h[0] >= window_s]
            if old and cpu > 1.0:
                t_old, cpu_old = old[-1]
                if (cpu - cpu_old) / (now - t_old) < busy_below:
                    return now - t0
        time.sleep(0.25)
    return time.time() - t0


def percentile(values, q):
    if not values:
        return None
    v = sorted(values)
    k = (len(v) - 1) * q
    lo, hi = int(k), min(int(k) + 1, len(v) - 1)
    return v[lo] + (v[hi] - v[lo]) * (k - lo)


# --------------------------------------------------------------------------- one run

def run_once(args, n, mode, rep, domain):
    lockstep = mode != "realtime"
    duration = per_n(args.duration if lockstep else args.rt_duration, n,
                     "duration" if lockstep else "rt-duration")
    tag = f"n{n}_{mode}_r{rep}"
    out_dir = os.path.join(args.work, tag)
    shutil.rmtree(out_dir, ignore_errors=True)
    os.makedirs(out_dir)
    flags = [args.mission, "--agents", str(n), "--duration", str(duration), "--out", out_dir,
             "--domain", str(domain), "--quiet"]
    if mode == "realtime":
        flags += ["--realtime", str(args.rt_factor)]
    echo = None
    echo_agent = None
    if mode == "realtime":
        echo_agent = None if n <= args.latency_all_max else n - 1
        echo = EchoReader(args.swarm, domain, args.cpus, echo_agent)
        time.sleep(0.5)  # the echo participant exists before the agents
    load_before = os.getloadavg()[0]
    t0 = t_timeout = time.time()
    timeout = per_n(args.timeout_min, n, "timeout-min") * 60
    if mode == "sim_free_run":
        server = NoProc()
    else:
        server = Proc("server", [args.swarm, "server"] + flags, args.cpus,
                      os.path.join(out_dir, "server.time"), os.path.join(out_dir, "server.stderr"))
    head_start = None
    if mode == "lockstep_server_first":
        head_start = wait_until_idle(server, timeout)
        log(f"{tag}: server idle (initial plan done) after {head_start:.1f} s; starting the sim")
        t_timeout = time.time()  # the timeout counts from the sim's start in this mode
    sim = Proc("sim", [args.swarm, "sim"] + flags + (["--free-run"] if mode == "sim_free_run" else []),
               args.cpus, os.path.join(out_dir, "sim.time"), os.path.join(out_dir, "sim.stderr"))
    status, stopped_at = "ok", None
    csv_seen = None  # the pond opens telemetry.csv right after its discovery wait
    csv_path = os.path.join(out_dir, "telemetry.csv")
    while True:
        sim.poll()
        server.poll()
        if csv_seen is None and os.path.exists(csv_path):
            csv_seen = time.time() - sim.start
        if sim.end is not None and server.end is not None:
            break
        now = time.time()
        if stopped_at is None and now - t_timeout > timeout:
            status = f"did not finish in {timeout / 60:g} min"
            progress = last_sim_time(out_dir)
            log(f"{tag}: {status} (telemetry.csv reached t = {progress} s); stopping")
            stopped_at = now
            sim.terminate()
            server.terminate()
        free = mem_available_gb()
        if stopped_at is None and free is not None and free < args.min_free_gb:
            status = f"stopped: machine MemAvailable {free:.1f} GB < {args.min_free_gb:g} GB"
            log(f"{tag}: {status} (telemetry.csv reached t = {last_sim_time(out_dir)} s)")
            stopped_at = now
            sim.terminate()
            server.terminate()
        # the server outlives the sim by its map output: give it --server-tail-s, as
        # `swarm run` gives it 15 s
        if stopped_at is None and sim.end is not None and now - sim.end > args.server_tail_s:
            status = f"server did not end within {args.server_tail_s:g} s of the sim"
            stopped_at = now
            server.terminate()
        if stopped_at is not None and now - stopped_at > args.grace_s:
            sim.kill()
            server.kill()
        time.sleep(0.05)
    run_wall = time.time() - t0
    if echo:
        echo.stop()
    progress_at_stop = last_sim_time(out_dir) if stopped_at is not None else None
    if not args.keep_csv:
        for f in os.listdir(out_dir):
            if f.endswith(".csv"):
                os.remove(os.path.join(out_dir, f))

    sim_r = read_json(os.path.join(out_dir, "sim_report.json"))
    srv_r = read_json(os.path.join(out_dir, "server_report.json"))
    sim_t = parse_gnu_time(sim.time_file)
    srv_t = parse_gnu_time(server.time_file)
    timing = dict(sim_r.get("timing", {}))
    timing.update(srv_r.get("timing", {}))
    dds = dict(sim_r.get("dds", {}))
    dds.update(srv_r.get("dds", {}))
    sim_time = sim_r.get("sim_time_s")
    rec = {
        "n": n, "mode": mode, "rep": rep, "domain": domain, "out_dir": out_dir,
        "started": datetime.datetime.fromtimestamp(t0).astimezone().isoformat(timespec="seconds"),
        "status": status,
        "loadavg_1min_before": round(load_before, 2),
        "loadavg_1min_after": round(os.getloadavg()[0], 2),
        "duration_s": duration,
        "realtime_target": args.rt_factor if mode == "realtime" else None,
        "server_head_start_s": round(head_start, 2) if head_start is not None else None,
        "sim_time_s": sim_time,
        "end_reason": sim_r.get("end_reason"),
        "sim_exit": sim_t.get("signal", sim_t.get("exit_status")),
        "server_exit": srv_t.get("signal", srv_t.get("exit_status")),
        "rtf": timing.get("realtime_factor"),
        "rtf_excl_startup": timing.get("realtime_factor_excluding_startup"),
        "sim_wall_s": timing.get("wall_s"),
        "startup_s": timing.get("startup_s"),
        # since the lockstep "ready" (step 0) the pond's startup_s includes the server's plan;
        # discovery_s is when every agent participant had matched the server
        "pond_discovery_s": timing.get("discovery_s"),
        "planning_s": (timing["planning_time_ms"] / 1000) if "planning_time_ms" in timing else None,
        "run_wall_s": round(run_wall, 3),
        "server_after_sim_s": (round(server.end - sim.end, 3)
                               if server.end and sim.end and mode != "sim_free_run" else None),
        # the pond process outlives its report by teardown (participants deleted): the rest
        # of its life after timing.wall_s (plus ~0.2 s of exec and mission loading)
        "telemetry_csv_opened_s": round(csv_seen, 2) if csv_seen is not None else None,
        "sim_teardown_s": (round(sim.end - sim.start - timing["wall_s"], 2)
                           if sim.end and "wall_s" in timing else None),
        "sim_cpu_s": sim_t.get("cpu_s") or sim.cpu_s, "sim_user_s": sim_t.get("user_s"),
        "sim_sys_s": sim_t.get("sys_s"),
        "server_cpu_s": srv_t.get("cpu_s") or server.cpu_s, "server_user_s": srv_t.get("user_s"),
        "server_sys_s": srv_t.get("sys_s"),
        "sim_max_rss_kb": sim_t.get("max_rss_kb") or sim.hwm_kb or None,
        "server_max_rss_kb": srv_t.get("max_rss_kb") or server.hwm_kb or None,
        "dds": dds,
        "telemetry_csv_t_at_stop_s": progress_at_stop,
        "sim_stderr_tail": sim.stderr_tail(),
        "server_stderr_tail": server.stderr_tail(),
    }
    # derived figures
    # discovery: startup_s from the pond's report; when the pond died before writing it, the
    # time from its spawn until it opened telemetry.csv (it does so right after the wait)
    rec["discovery_s"], rec["discovery_source"] = None, None
    if lockstep and mode != "sim_free_run" and rec.get("pond_discovery_s") is not None:
        rec["discovery_s"], rec["discovery_source"] = rec["pond_discovery_s"], "timing.discovery_s"
    elif lockstep and mode != "sim_free_run" and rec["startup_s"] is not None:
        rec["discovery_s"], rec["discovery_source"] = rec["startup_s"], "timing.startup_s"
    elif lockstep and mode != "sim_free_run" and csv_seen is not None:
        rec["discovery_s"] = round(csv_seen, 2)
        rec["discovery_source"] = "telemetry.csv opened (spawn + load + startup)"
    if mode == "lockstep" and rec["sim_wall_s"] and rec["startup_s"] is not None \
            and rec["planning_s"] is not None and sim_time:
        # lockstep: the first step waits for the server's initial plan; excluding that too
        stepping = rec["sim_wall_s"] - rec["startup_s"]
        if rec.get("pond_discovery_s") is None:  # older ponds started before the plan was made
            stepping -= rec["planning_s"]
        rec["rtf_excl_startup_planning"] = sim_time / stepping if stepping > 0 else None
    if sim_time:
        cpu = (rec["sim_cpu_s"] or 0) + (rec["server_cpu_s"] or 0)
        rec["cpu_ms_per_agent_sim_s"] = 1000 * cpu / (n * sim_time)
        if rec["sim_cpu_s"] is not None:
            rec["sim_cpu_ms_per_agent_sim_s"] = 1000 * rec["sim_cpu_s"] / (n * sim_time)
    for p in ("sim", "server"):
        if rec[f"{p}_max_rss_kb"]:
            rec[f"{p}_rss_kb_per_agent"] = rec[f"{p}_max_rss_kb"] / n
    if "samples_sent" in dds and "samples_received" in dds:
        rec["samples_lost"] = dds["samples_sent"] - dds["samples_received"]
    if "telemetry_sent" in dds and "telemetry_received" in dds:
        rec["telemetry_lost"] = dds["telemetry_sent"] - dds["telemetry_received"]
    if "tracker_sent" in dds and "tracker_received" in dds:
        rec["tracker_lost"] = dds["tracker_sent"] - dds["tracker_received"]
    if echo:
        rec.update(latency_figures(echo.samples(), sim, rec, args.rt_factor, echo_agent))
    if status == "ok" and (rec["sim_exit"] != 0 or
                           (rec["server_exit"] != 0 and mode != "sim_free_run")):
        rec["status"] = f"failed (sim exit {rec['sim_exit']}, server exit {rec['server_exit']})"
    return rec


def latency_figures(samples, sim, rec, factor, echo_agent):
    """Telemetry latency in real-time mode, against the sim's real-time schedule.

    The sim paces sim time t to wall time anchor + t / factor (it sleeps until then every
    10 ms of sim time) and publishes the telemetry of the step ending at t right after the
    sleep that reaches t. The anchor is not published, so it is estimated as the minimum over
    all samples of (arrival - t / factor): the fastest sample of the run counts as zero
    latency. Latencies are therefore low by that fastest sample's true latency (loopback DDS:
    well under a millisecond). If the sim cannot keep up with real time, the figure includes
    how far it fell behind (it is latency against the schedule, not only transport).
    The spawn-based anchor (sim process start + startup_s) is kept as a cross-check only: it
    is late by exec and mission loading (about 0.1 s here), see latency_anchor_gap_ms.
    """
    out = {"latency_agents": "all" if echo_agent is None else f"agent {echo_agent} only",
           "latency_samples": len(samples)}
    if not samples:
        return out
    anchor = min(arr - t / factor for arr, _, t in samples)
    lat = [(arr - (anchor + t / factor)) * 1000 for arr, _, t in samples]
    out["latency_p50_ms"] = percentile(lat, 0.5)
    out["latency_p99_ms"] = percentile(lat, 0.99)
    out["latency_max_ms"] = max(lat)
    if rec.get("startup_s") is not None:
        out["latency_anchor_gap_ms"] = (anchor - (sim.start + rec["startup_s"])) * 1000
    out["latency_first_sample_sim_s"] = min(t for _, _, t in samples)
    # within a step: arrival - the step's first arrival (how long one step's telemetry of all
    # agents takes to come in; needs every agent echoed)
    first = {}
    for arr, _, t in samples:
        key = round(t * 1000)
        first[key] = min(first.get(key, arr), arr)
    spread = [(arr - first[round(t * 1000)]) * 1000 for arr, _, t in samples]
    if echo_agent is None:
        out["latency_in_step_p50_ms"] = percentile(spread, 0.5)
        out["latency_in_step_p99_ms"] = percentile(spread, 0.99)
    # the last quarter of the run alone: a sim that falls behind shows a growing latency
    t_max = max(t for _, _, t in samples)
    t_min = out["latency_first_sample_sim_s"]
    tail = [l for l, (_, _, t) in zip(lat, samples) if t >= t_min + 0.75 * (t_max - t_min)]
    out["latency_last_quarter_p50_ms"] = percentile(tail, 0.5)
    return out


# --------------------------------------------------------------------------- summary

NUMERIC = ["rtf", "rtf_excl_startup", "rtf_excl_startup_planning", "sim_wall_s", "run_wall_s",
           "server_after_sim_s", "sim_teardown_s", "startup_s", "discovery_s", "planning_s", "sim_cpu_s", "server_cpu_s",
           "sim_max_rss_kb", "server_max_rss_kb", "sim_rss_kb_per_agent",
           "server_rss_kb_per_agent", "cpu_ms_per_agent_sim_s", "sim_cpu_ms_per_agent_sim_s",
           "samples_lost", "telemetry_lost", "tracker_lost", "latency_p50_ms", "latency_p99_ms",
           "latency_last_quarter_p50_ms", "latency_in_step_p50_ms", "latency_in_step_p99_ms",
           "sim_time_s"]


def normalize(runs):
    """Fills figures that older versions of this script did not record."""
    for r in runs:
        for proc in ("sim", "server"):  # exit by signal (older versions read "Exit status")
            t = parse_gnu_time(os.path.join(r.get("out_dir", "/nonexistent"), f"{proc}.time"))
            if "signal" in t:
                r[f"{proc}_exit"] = t["signal"]
        if r["mode"] in ("realtime", "sim_free_run"):
            r["discovery_s"], r["discovery_source"] = None, None
        if "discovery_s" not in r:
            ok = r.get("startup_s") is not None
            r["discovery_s"] = r["startup_s"] if ok else None
            r["discovery_source"] = "timing.startup_s" if ok else None
        if r["mode"] != "lockstep":
            r["rtf_excl_startup_planning"] = None


def summarize(runs):
    """Median over the repetitions of each (N, mode) that finished."""
    normalize(runs)
    groups = {}
    for r in runs:
        groups.setdefault((r["n"], r["mode"]), []).append(r)
    rows = []
    order = {"lockstep": 0, "lockstep_server_first": 1, "realtime": 2, "sim_free_run": 3}
    for (n, mode), rs in sorted(groups.items(), key=lambda kv: (order.get(kv[0][1], 3), kv[0][0])):
        ok = [r for r in rs if r["status"] == "ok"]
        use = ok or rs
        row = {"n": n, "mode": mode, "runs": len(rs), "runs_ok": len(ok),
               "duration_s": use[0]["duration_s"],
               "status": "ok" if ok else use[0]["status"]}
        for key in NUMERIC:
            if key == "rtf_excl_startup_planning" and mode != "lockstep":
                row[key] = None
                continue
            vals = [r[key] for r in use if r.get(key) is not None]
            row[key] = statistics.median(vals) if vals else None
        rows.append(row)
    return rows


def machine_info():
    model = "unknown"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    mem_kb = None
    try:
        with open("/proc/meminfo") as f:
            for line in f:
                if line.startswith("MemTotal:"):
                    mem_kb = int(line.split()[1])
    except OSError:
        pass
    try:
        load = os.getloadavg()
    except OSError:
        load = None
    return {"nproc": os.cpu_count(), "cpu_model": model,
            "ram_gb": round(mem_kb / 1048576, 1) if mem_kb else None,
            "kernel": platform.release(), "loadavg_at_start": load,
            "date": datetime.datetime.now().astimezone().isoformat(timespec="seconds")}


def binary_info(swarm):
    info = {"path": swarm}
    try:
        st = os.stat(swarm)
        info["mtime"] = datetime.datetime.fromtimestamp(st.st_mtime).astimezone().isoformat(
            timespec="seconds")
        h = hashlib.sha256()
        with open(swarm, "rb") as f:
            for chunk in iter(lambda: f.read(1 << 20), b""):
                h.update(chunk)
        info["sha256"] = h.hexdigest()
    except OSError:
        pass
    try:
        info["repo_head"] = subprocess.run(["git", "-C", REPO, "rev-parse", "--short", "HEAD"],
                                           capture_output=True, text=True,
                                           timeout=10).stdout.strip() or None
    except (OSError, subprocess.SubprocessError):
        pass
    return info


def fmt(v, digits=2):
    if v is None:
        return "-"
    if isinstance(v, float):
        if abs(v) >= 100:
            return f"{v:.0f}"
        if abs(v) >= 10:
            return f"{v:.1f}"
        return f"{v:.{digits}f}"
    return str(v)


def runs_per_row(rows):
    by = {}
    for r in rows:
        by.setdefault(r["runs"], []).append(f"{r['n']} {r['mode']}")
    return "; ".join(f"{k} run{'s' if k != 1 else ''}: " + ", ".join(v)
                     for k, v in sorted(by.items(), reverse=True))


def write_markdown(doc, path):
    m = doc["machine"]
    lines = [
        "# Scaling benchmark: swima-swarm",
        "",
        f"Machine: {m['nproc']} cores ({m['cpu_model']}), {m['ram_gb']} GB RAM, kernel "
        f"{m['kernel']}, runs from {m['date']} to {m.get('date_last_run', m['date'])}; processes pinned with `taskset -c {doc['config']['cpus']}`. "
        f"Mission `{doc['config']['mission_rel']}`; binary `{doc['config']['swarm']}`. "
        f"Median of the runs of each row ({runs_per_row(doc['summary'])}). The machine is "
        "shared: figures move with the load of other work.",
        "",
        "| N | mode | sim s | RTF | RTF excl. start-up | RTF excl. start-up + plan | sim wall s "
        "| end-to-end wall s | CPU s sim | CPU s server | peak RSS sim MB | peak RSS server MB "
        "| RSS/agent sim kB | CPU ms / agent / sim s | discovery s | planning s "
        "| samples lost | latency p50 / p99 ms | status |",
        "|" + "---|" * 19,
    ]
    for r in doc["summary"]:
        lat = "-"
        if r.get("latency_p50_ms") is not None:
            lat = f"{fmt(r['latency_p50_ms'], 1)} / {fmt(r['latency_p99_ms'], 1)}"
        status = r["status"] + (f" ({r['runs_ok']}/{r['runs']} ok)" if r["runs_ok"] != r["runs"] else "")
        lines.append("| " + " | ".join([
            str(r["n"]), r["mode"], fmt(r["sim_time_s"], 1), fmt(r["rtf"], 3),
            fmt(r["rtf_excl_startup"], 3), fmt(r["rtf_excl_startup_planning"], 3),
            fmt(r["sim_wall_s"], 1), fmt(r["run_wall_s"], 1), fmt(r["sim_cpu_s"], 1),
            fmt(r["server_cpu_s"], 1),
            fmt(r["sim_max_rss_kb"] / 1024 if r["sim_max_rss_kb"] else None, 0),
            fmt(r["server_max_rss_kb"] / 1024 if r["server_max_rss_kb"] else None, 0),
            fmt(r["sim_rss_kb_per_agent"], 1), fmt(r["cpu_ms_per_agent_sim_s"], 2),
            fmt(r["discovery_s"], 2),
            fmt(r["planning_s"], 2), fmt(r["samples_lost"], 0), lat, status]) + " |")
    lines += ["", "Columns: see bench/scale/README.md. Per-run figures (every repetition, DDS "
              "counts, stderr tails of runs that failed) are in scale.json."]
    if doc.get("notes"):
        lines += ["", "Notes:", ""] + [f"- {n}" for n in doc["notes"]]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def write_plot(doc, path):
    """scale.png with matplotlib, else gnuplot, else nothing (returns what it did)."""
    rows = [r for r in doc["summary"] if r["mode"] == "lockstep" and r["rtf"]]
    if not rows:
        return "no lockstep rows to plot"
    ns = [r["n"] for r in rows]
    rtf = [r["rtf"] for r in rows]
    cpu = [r["cpu_ms_per_agent_sim_s"] for r in rows]
    try:
        import matplotlib  # noqa: F401  (optional; not installed everywhere)
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax1 = plt.subplots(figsize=(7, 4.5))
        ax1.loglog(ns, rtf, "o-", color="tab:blue", label="real-time factor (start-up incl.)")
        ax1.axhline(1, color="gray", lw=0.5)
        ax1.set_xlabel("agents N")
        ax1.set_ylabel("real-time factor", color="tab:blue")
        ax2 = ax1.twinx()
        ax2.loglog(ns, cpu, "s--", color="tab:red", label="CPU ms per agent per sim s")
        ax2.set_ylabel("CPU ms per agent per simulated s", color="tab:red")
        fig.suptitle("swima-swarm lockstep scaling (2 cores)")
        fig.tight_layout()
        fig.savefig(path, dpi=120)
        return "matplotlib"
    except ImportError:
        pass
    gp = shutil.which("gnuplot")
    if gp:
        data = path + ".dat"
        with open(data, "w") as f:
            for n, a, b in zip(ns, rtf, cpu):
                f.write(f"{n} {a} {b}\n")
        script = (f"set terminal png size 840,540; set output '{path}'; set logscale xy;"
                  "set logscale y2; set xlabel 'agents N'; set ylabel 'real-time factor';"
                  "set y2label 'CPU ms per agent per sim s'; set ytics nomirror; set y2tics;"
                  f"plot '{data}' u 1:2 w lp t 'real-time factor', '{data}' u 1:3 axes x1y2 "
                  "w lp t 'CPU ms/agent/sim s'")
        subprocess.run([gp, "-e", script], check=False)
        os.remove(data)
        return "gnuplot"
    return "skipped: neither matplotlib nor gnuplot is installed"


# --------------------------------------------------------------------------- main

def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--swarm", default=os.path.join(REPO, "build", "bin", "swarm"))
    ap.add_argument("--mission", default=os.path.join(REPO, "missions", "scale_pond.yaml"))
    ap.add_argument("--out", default=os.path.join(REPO, "bench", "results"))
    ap.add_argument("--work", default=None,
                    help="run directories (default: $TMPDIR/swima-scale-runs, outside the repo)")
    ap.add_argument("--keep-csv", action="store_true",
                    help="keep each run's CSV outputs (the 120 m map alone is ~300 MB)")
    ap.add_argument("--min-free-gb", type=float, default=3.0,
                    help="stop a run when the machine's MemAvailable falls below this")
    ap.add_argument("--agents", type=int, nargs="+", default=None)
    ap.add_argument("--quick", action="store_true", help=f"agents {QUICK_AGENTS}")
    ap.add_argument("--reps", type=int, default=3, help="repetitions per N and mode (median)")
    ap.add_argument("--modes", nargs="+", default=["lockstep", "realtime"],
                    choices=["lockstep", "realtime", "lockstep_server_first", "sim_free_run"],
                    help="lockstep_server_first: lockstep, but the sim starts only once the "
                         "server has finished its initial plan (its CPU use has dropped); "
                         "sim_free_run: the pond alone (`swarm sim --free-run`), no server")
    ap.add_argument("--duration", default="100:60,1000:10,3000:5,*:2",
                    help="lockstep simulated seconds: S or MAXN:S,...,*:S")
    ap.add_argument("--rt-duration", default="1000:20,3000:5,*:3",
                    help="real-time mode simulated seconds, same syntax")
    ap.add_argument("--rt-factor", type=float, default=1.0, help="--realtime X")
    ap.add_argument("--rt-reps", type=int, default=1, help="repetitions of the real-time runs")
    ap.add_argument("--latency-all-max", type=int, default=1000,
                    help="above this N the echo subscribes to the last agent only")
    ap.add_argument("--timeout-min", default="8", help="wall minutes before a run is stopped")
    ap.add_argument("--server-tail-s", type=float, default=180,
                    help="wall s the server may run after the sim ended (map output)")
    ap.add_argument("--grace-s", type=float, default=60, help="SIGTERM to SIGKILL")
    ap.add_argument("--cpus", default="0,1", help="taskset -c list")
    ap.add_argument("--domain-base", type=int, default=200)
    ap.add_argument("--append", action="store_true", help="add to the runs in OUT/scale.json")
    ap.add_argument("--report-only", action="store_true",
                    help="rewrite scale.md / scale.png from OUT/scale.json")
    ap.add_argument("--note", action="append", default=[], help="a line for the notes")
    args = ap.parse_args()

    os.makedirs(args.out, exist_ok=True)
    json_path = os.path.join(args.out, "scale.json")
    if args.report_only:
        doc = read_json(json_path)
        if not doc:
            raise SystemExit(f"{json_path}: nothing to report")
        doc["notes"] = list(dict.fromkeys(doc.get("notes", []) + args.note))
        doc["summary"] = summarize(doc["runs"])
    else:
        if not os.access(args.swarm, os.X_OK):
            raise SystemExit(f"{args.swarm}: no swarm binary (build it, or pass --swarm)")
        for tool in ("taskset", "/usr/bin/time"):
            if not shutil.which(tool):
                raise SystemExit(f"{tool} is needed (util-linux, GNU time)")
        args.swarm = os.path.abspath(args.swarm)
        args.mission = os.path.abspath(args.mission)
        args.work = args.work or os.path.join(os.environ.get("TMPDIR", "/tmp"), "swima-scale-runs")
        agents = args.agents or (QUICK_AGENTS if args.quick else DEFAULT_AGENTS)
        old = read_json(json_path) if args.append else {}
        runs = old.get("runs", [])
        domain = args.domain_base
        binary = binary_info(args.swarm)
        for n in agents:
            for mode in args.modes:
                reps = args.rt_reps if mode == "realtime" else args.reps
                for rep in range(reps):
                    log(f"N={n} {mode} rep {rep + 1}/{reps} (domain {domain})")
                    rec = run_once(args, n, mode, rep, domain)
                    rec["binary_sha256"] = (binary.get("sha256") or "")[:12] or None
                    domain = args.domain_base + (domain - args.domain_base + 1) % 30
                    log(f"  {rec['status']}: rtf {fmt(rec['rtf'], 3)}, sim wall "
                        f"{fmt(rec['sim_wall_s'], 1)} s, start-up {fmt(rec['startup_s'], 2)} s, "
                        f"CPU sim/server {fmt(rec['sim_cpu_s'], 1)}/{fmt(rec['server_cpu_s'], 1)} s, "
                        f"RSS sim/server {fmt(rec['sim_max_rss_kb'], 0)}/"
                        f"{fmt(rec['server_max_rss_kb'], 0)} kB, samples lost "
                        f"{fmt(rec.get('samples_lost'), 0)}"
                        + (f", latency p50/p99 {fmt(rec.get('latency_p50_ms'), 1)}/"
                           f"{fmt(rec.get('latency_p99_ms'), 1)} ms" if mode == "realtime" else ""))
                    runs = [r for r in runs if not (r["n"] == n and r["mode"] == mode
                                                     and r["rep"] == rep)] + [rec]
                    machine = old.get("machine") or machine_info()
                    machine["date_last_run"] = datetime.datetime.now().astimezone().isoformat(
                        timespec="seconds")
                    doc = {"machine": machine,
                           "config": {"swarm": args.swarm, "binary": binary,
                                      "mission_rel": os.path.relpath(args.mission, REPO),
                                      "cpus": args.cpus, "reps": args.reps,
                                      "duration": args.duration, "rt_duration": args.rt_duration,
                                      "rt_factor": args.rt_factor,
                                      "timeout_min": args.timeout_min},
                           "notes": list(dict.fromkeys(old.get("notes", []) + args.note)),
                           "runs": runs}
                    doc["summary"] = summarize(runs)
                    with open(json_path, "w") as f:  # after every run: a crash keeps the rest
                        json.dump(doc, f, indent=1)
    plot = write_plot(doc, os.path.join(args.out, "scale.png"))
    doc["plot"] = plot
    with open(json_path, "w") as f:
        json.dump(doc, f, indent=1)
    write_markdown(doc, os.path.join(args.out, "scale.md"))
    log(f"wrote {json_path}, scale.md; plot: {plot}")


if __name__ == "__main__":
    main()
