#!/usr/bin/env python3
"""veer against OMPL's sampling planners on random scenes (a comparison script, not a test).

For each scene (a seeded random one: 1-20 obstacles, every second one with an obstacle placed
near the start or goal pose, cutting one of its turn circles) it plans:

- veer: `veer plan` in-process (`cargo bench --bench plan_files`, mean time per plan);
- OMPL 2.0 (PyPI `ompl`) on `DubinsStateSpace(rho)` with a state validity checker on the safety
  circles: RRT until its first solution (its time), and RRT* and BIT* for `--time` seconds each
  (path length objective), their lengths as OMPL measures them (Dubins distance between
  consecutive states).

It prints a line per scene and a summary: in how many of the scenes each OMPL planner solved
veer is no longer (to 1e-9 relative), by how much veer is longer where it is, whether veer found
a path wherever OMPL did, and veer's time against RRT's first solution.

The OMPL paths are checked at discrete states only (OMPL's motion validator, at `--resolution`
metres), so they may cut a safety circle by a little between checks; veer's are exact.

Run: `python3 benches/ompl_compare.py [--scenes 40] [--time 5] [--seed 1]`. It makes a virtual
environment with `ompl` and `numpy` in ~/.cache/veer/ompl-venv (or $VEER_OMPL_VENV) the first
time and runs itself there. The Python bindings print harmless "nanobind: leaked" lines at exit.
"""

import argparse
import json
import math
import os
import random
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
VENV = os.environ.get("VEER_OMPL_VENV", os.path.expanduser("~/.cache/veer/ompl-venv"))


def ensure_venv():
    """Re-runs this script in a virtual environment that has `ompl`, making it if needed."""
    try:
        import ompl  # noqa: F401

        return
    except ImportError:
        pass
    python = os.path.join(VENV, "bin", "python")
    if not os.path.exists(python):
        subprocess.check_call([sys.executable, "-m", "venv", VENV])
    subprocess.check_call([python, "-m", "pip", "install", "-q", "ompl", "numpy"])
    os.execv(python, [python] + sys.argv)


def scene(rng, index):
    """A random scene as a scenario dict; odd indices get an obstacle near the start or goal."""
    while True:
        rho = rng.uniform(20.0, 80.0)
        start = (rng.uniform(0, 200), rng.uniform(0, 200), rng.uniform(-180, 180))
        goal = (rng.uniform(500, 900), rng.uniform(500, 900), rng.uniform(-180, 180))
        n = rng.randint(1, 20)
        obstacles = []
        if index % 2 == 1:
            x, y, h = start if rng.random() < 0.5 else goal
            # On one of the pose's turn circles: its centre ρ to the side, then ρ round it.
            side = rng.choice([-1.0, 1.0])
            hr = math.radians(h)
            cx, cy = x - side * rho * math.sin(hr), y + side * rho * math.cos(hr)
            a = rng.uniform(0, 2 * math.pi)
            r = rng.uniform(5.0, 0.6 * rho)
            obstacles.append((cx + rho * math.cos(a), cy + rho * math.sin(a), r, rng.uniform(0, 8)))
        while len(obstacles) < n:
            t = rng.uniform(0.1, 0.9)
            x = start[0] + t * (goal[0] - start[0]) + rng.uniform(-250, 250)
            y = start[1] + t * (goal[1] - start[1]) + rng.uniform(-250, 250)
            obstacles.append((x, y, rng.uniform(10.0, 60.0), rng.uniform(0.0, 10.0)))

        def inside(p):
            return any(math.hypot(p[0] - o[0], p[1] - o[1]) <= o[2] + o[3] + 1.0 for o in obstacles)

        if inside(start) or inside(goal):
            continue
        return {
            "vehicles": [
                {
                    "id": "uav1",
                    "start": {"x": start[0], "y": start[1], "heading": start[2]},
                    "goal": {"x": goal[0], "y": goal[1], "heading": goal[2]},
                    "turn_radius": rho,
                }
            ],
            "obstacles": [
                {"id": f"o{k}", "x": o[0], "y": o[1], "radius": o[2], "margin": o[3]}
                for k, o in enumerate(obstacles)
            ],
        }


def veer(files):
    """veer's chosen length and planning time (µs) of each file, in-process: the
    `plan_files` benchmark, built once and run directly."""
    # One job: two that link veer's cdylib and rlib at once may fail (see README).
    env = dict(os.environ, CARGO_BUILD_JOBS="1")
    built = subprocess.run(
        ["cargo", "bench", "--no-run", "--bench", "plan_files", "--message-format=json"],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
    )
    if built.returncode != 0:
        sys.exit(f"building the plan_files benchmark failed:\n{built.stderr[-4000:]}")
    build = built.stdout
    exe = None
    for line in build.splitlines():
        try:
            msg = json.loads(line)
        except ValueError:
            continue
        if msg.get("target", {}).get("name") == "plan_files" and msg.get("executable"):
            exe = msg["executable"]
    if exe is None:
        sys.exit("could not build the plan_files benchmark")
    out = subprocess.run([exe] + files, check=True, capture_output=True, text=True).stdout
    rows = {}
    for line in out.splitlines():
        line = line.strip()
        if line.startswith("{"):
            r = json.loads(line)
            rows[r["file"]] = r
    return [rows[f] for f in files]


def ompl_plan(s, planner, seconds, resolution, first_only=False):
    """OMPL's path length (None if unsolved) and time to return, for one scenario dict."""
    from ompl import base as ob
    from ompl import geometric as og
    from ompl import util as ou

    ou.setLogLevel(ou.LogLevel.LOG_ERROR)
    v = s["vehicles"][0]
    rho = v["turn_radius"]
    circles = [(o["x"], o["y"], o["radius"] + o["margin"]) for o in s["obstacles"]]
    xs = [v["start"]["x"], v["goal"]["x"]] + [c[0] for c in circles]
    ys = [v["start"]["y"], v["goal"]["y"]] + [c[1] for c in circles]
    pad = 4 * rho + 100
    space = ob.DubinsStateSpace(rho)
    bounds = ob.RealVectorBounds(2)
    bounds.setLow(0, min(xs) - pad)
    bounds.setHigh(0, max(xs) + pad)
    bounds.setLow(1, min(ys) - pad)
    bounds.setHigh(1, max(ys) + pad)
    space.setBounds(bounds)
    ss = og.SimpleSetup(space)

    def valid(state):
        x, y = state.getX(), state.getY()
        return all((x - a) ** 2 + (y - b) ** 2 >= r * r for a, b, r in circles)

    ss.setStateValidityChecker(valid)
    si = ss.getSpaceInformation()
    extent = space.getMaximumExtent()
    si.setStateValidityCheckingResolution(resolution / extent)

    def pose(p):
        st = space.allocState()
        st.setX(p["x"])
        st.setY(p["y"])
        st.setYaw(math.radians(p["heading"]))
        return st

    ss.setStartAndGoalStates(pose(v["start"]), pose(v["goal"]))
    ss.setOptimizationObjective(ob.PathLengthOptimizationObjective(si))
    ss.setPlanner({"RRT": og.RRT, "RRT*": og.RRTstar, "BIT*": og.BITstar}[planner](si))
    ss.setup()
    t = time.perf_counter()
    if first_only:
        pdef = ss.getProblemDefinition()
        ptc = ob.plannerOrTerminationCondition(
            ob.timedPlannerTerminationCondition(seconds), ob.exactSolnPlannerTerminationCondition(pdef)
        )
        ss.solve(ptc)
    else:
        ss.solve(seconds)
    elapsed = time.perf_counter() - t
    if not ss.haveExactSolutionPath():
        return None, elapsed
    return ss.getSolutionPath().length(), elapsed


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scenes", type=int, default=40)
    ap.add_argument("--time", type=float, default=5.0, help="seconds for RRT* and for BIT*")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--resolution", type=float, default=0.2, help="OMPL's collision check step (m)")
    args = ap.parse_args()
    ensure_venv()
    rng = random.Random(args.seed)
    scenes = [scene(rng, i) for i in range(args.scenes)]
    tmp = tempfile.mkdtemp(prefix="veer-ompl-")
    files = []
    for i, s in enumerate(scenes):
        f = os.path.join(tmp, f"scene{i:03}.json")
        with open(f, "w") as fh:
            json.dump(s, fh)
        files.append(f)
    ours = veer(files)
    print(f"scenes in {tmp}; OMPL {args.time} s per planner")
    print(f"{'scene':>5} {'n':>3} {'near':>4} {'veer m':>9} {'RRT* m':>9} {'BIT* m':>9} "
          f"{'veer ms':>8} {'RRT 1st ms':>10}")
    stats = {"RRT*": [], "BIT*": []}
    missed = []
    speed = []
    for i, (s, ours_i) in enumerate(zip(scenes, ours)):
        mine = ours_i.get("length")
        rrt_len, rrt_t = ompl_plan(s, "RRT", args.time, args.resolution, first_only=True)
        row = {}
        for name in ("RRT*", "BIT*"):
            row[name], _ = ompl_plan(s, name, args.time, args.resolution)
        for name, length in row.items():
            if length is None:
                continue
            if mine is None:
                missed.append((i, name))
                continue
            stats[name].append((mine - length) / length)
        if rrt_len is not None and ours_i.get("micros"):
            speed.append(rrt_t / (ours_i["micros"] * 1e-6))

        def fmt(x):
            return f"{x:9.1f}" if x is not None else f"{'-':>9}"

        print(f"{i:5} {len(s['obstacles']):3} {'yes' if i % 2 else 'no':>4} {fmt(mine)} "
              f"{fmt(row['RRT*'])} {fmt(row['BIT*'])} {ours_i.get('micros', 0) / 1e3:8.3f} "
              f"{rrt_t * 1e3 if rrt_len is not None else float('nan'):10.1f}", flush=True)
    print()
    for name, d in stats.items():
        if not d:
            continue
        ok = sum(1 for x in d if x <= 1e-9)
        worst = max(d)
        print(f"veer no longer than {name} in {ok} of {len(d)} scenes it solved "
              f"({100 * ok / len(d):.1f} %); worst: veer {100 * worst:+.3f} %")
    print(f"scenes OMPL solved and veer did not: {missed or 'none'}")
    if speed:
        speed.sort()
        print(f"RRT's first solution / veer's plan time: median x{speed[len(speed) // 2]:.0f}, "
              f"least x{speed[0]:.0f}")


if __name__ == "__main__":
    main()
