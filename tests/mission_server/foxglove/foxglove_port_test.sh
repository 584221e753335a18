#!/usr/bin/env bash
# The Foxglove server's port: the default next to --serve gives way when that port is busy
# (the run goes on without it, and says so); an explicit --foxglove (or outputs.foxglove) on a
# busy port fails the run with a message naming it; one that does not parse is refused with
# exit 2, naming the flag or the mission file's line.
#
#   foxglove_port_test.sh SWARM MISSIONS_DIR
set -u
here=$(cd "$(dirname "$0")" && pwd)
source "$here/../../lib/swarm_test_env.sh"
swima_swarm_test foxglove_port "$@"

python3 - "$swarm" "$missions/pond_survey.yaml" "$domain" "$work" <<'PY'
import socket, subprocess, sys
swarm, mission, domain, work = sys.argv[1:]
# the busy port and the one below it (where --serve goes) must both be free of other tests:
# probe the pair, then keep only the upper one held
while True:
    serve = socket.socket()
    serve.bind(("127.0.0.1", 0))
    busy = socket.socket()
    try:
        busy.bind(("127.0.0.1", serve.getsockname()[1] + 1))
    except OSError:
        serve.close()
        busy.close()
        continue
    break
busy.listen()
port = busy.getsockname()[1]
serve.close()
def run(name, *flags):
    return subprocess.run([swarm, "run", mission, "--quiet", "--no-render", "--duration", "5",
                           "--domain", domain, "--out", f"{work}/{name}", *flags],
                          capture_output=True, text=True, timeout=240)
fail = 0
def check(ok, what):
    global fail
    print(("ok: " if ok else "FAIL: ") + what)
    fail += not ok
r = run("implicit", "--serve", f"127.0.0.1:{port - 1}")
check(r.returncode == 0 and f"cannot listen on 127.0.0.1:{port}" in r.stderr and
      "no Foxglove server" in r.stderr,
      f"--serve {port - 1} with {port} busy: the run goes on without Foxglove "
      f"(exit {r.returncode}: {r.stderr.strip()[-200:]!r})")
r = run("explicit", "--foxglove", f"127.0.0.1:{port}")
check(r.returncode != 0 and f"cannot listen on 127.0.0.1:{port}" in r.stderr,
      f"--foxglove {port} busy: the run fails, naming it (exit {r.returncode})")
# a value that does not parse: refused by the command line (exit 2), before any process starts
r = run("malformed", "--foxglove", "127.0.0.1:99999")
check(r.returncode == 2 and "--foxglove" in r.stderr and "127.0.0.1:99999" in r.stderr and
      "not in 0..65535" in r.stderr,
      f"--foxglove 127.0.0.1:99999: exit 2 naming the flag and the value "
      f"(exit {r.returncode}: {r.stderr.strip()[-200:]!r})")
# the mission file's outputs.foxglove: a bad value names the file's line; a good one is used
text = open(mission).read()
assert "\noutputs:\n" in text
line = text[:text.index("\noutputs:\n")].count("\n") + 3
def mission_with(value):
    path = f"{work}/foxglove_{len(value)}.yaml"
    open(path, "w").write(text.replace("\noutputs:\n", f"\noutputs:\n  foxglove: {value}\n", 1))
    return path
r = subprocess.run([swarm, "run", mission_with("localhost:http"), "--quiet", "--out",
                    f"{work}/bad_key"], capture_output=True, text=True, timeout=60)
check(r.returncode == 2 and f":{line}:" in r.stderr and "outputs.foxglove" in r.stderr and
      "'http' is not a decimal number" in r.stderr,
      f"outputs.foxglove: localhost:http: exit 2 naming line {line} "
      f"(exit {r.returncode}: {r.stderr.strip()[-200:]!r})")
mission = mission_with(f"127.0.0.1:{port}")
r = run("from_file")
check(r.returncode != 0 and f"cannot listen on 127.0.0.1:{port}" in r.stderr,
      f"outputs.foxglove: 127.0.0.1:{port} busy: the server tried it (exit {r.returncode})")
sys.exit(1 if fail else 0)
PY
