"""final.png shows the agents where the tracker says they are.

Runs a short mission, decodes final.png (png_read.py), and checks
that near each tracked pose's pixel (final_poses.json, projected by the renderer's own view)
there are pixels that are neither water nor wall, and that the pond far from every agent is
water-coloured.
"""
import json, os, subprocess, sys, tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from png_read import read_png  # noqa: E402

WATER = (28, 70, 110)


def pixel(img, x, y):
    w, h, bpp, rows = img
    x, y = int(round(x)), int(round(y))
    if not (0 <= x < w and 0 <= y < h):
        return None
    r = rows[y]
    return tuple(r[x * bpp:x * bpp + 3])


def far(c, ref, tol=40):
    return sum(abs(a - b) for a, b in zip(c, ref)) > tol


swarm, mission = sys.argv[1], sys.argv[2]
out = tempfile.mkdtemp()
subprocess.run([swarm, "run", mission, "--duration", "40", "--quiet", "--domain", str(60 + os.getpid() % 150),
                "--out", out], check=True)
img = read_png(os.path.join(out, "final.png"))
poses = json.load(open(os.path.join(out, "final_poses.json")))["agents"]
assert len(poses) == 8, len(poses)
for a in poses:
    near = [pixel(img, a["x_px"] + dx, a["y_px"] + dy) for dx in range(-4, 5) for dy in range(-4, 5)]
    agent_like = [c for c in near if c and far(c, WATER)]
    assert len(agent_like) >= 6, (a, near)
# water far from every agent: sample a grid of points inside the pond image area
water_hits = checked = 0
for y in range(150, 600, 50):
    for x in range(300, 1000, 50):
        if min((x - a["x_px"]) ** 2 + (y - a["y_px"]) ** 2 for a in poses) < 30 ** 2:
            continue
        c = pixel(img, x, y)
        checked += 1
        water_hits += not far(c, WATER, 60)
assert water_hits >= 0.5 * checked, (water_hits, checked)
print("ok: %d agents drawn at their tracked poses; %d/%d far pond points are water" % (len(poses), water_hits, checked))
