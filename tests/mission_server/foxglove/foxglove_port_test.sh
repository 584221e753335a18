#!/usr/bin/env bash
# The Foxglove server's port: the default next to --serve gives way when that port is busy
# (the run goes on without it, and says so); an explicit --foxglove on a busy port, or one that
# does not parse, fails the run with a message naming it.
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
r = run("malformed", "--foxglove", "127.0.0.1:99999")
check(r.returncode != 0 and "127.0.0.1:99999" in r.stderr,
      f"--foxglove 127.0.0.1:99999: the run fails, naming it (exit {r.returncode})")
sys.exit(1 if fail else 0)
PY
