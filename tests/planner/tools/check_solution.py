"""Independent check of a vigil.solution/1 file (solution-format.md).

Re-integrates x from x[0] and u with its own RK4 of the paper's models and
compares with the file's x (1e-9 relative), checks the keys, shapes and that
no NaN/Inf appears. Usage: check_solution.py FILE.json [--expect-status S]
"""
import json
import math
import sys


def bicycle6(x, u, wheelbase):
    px, py, th, v, phi, a = x
    return [v * math.sin(th), v * math.cos(th), v / wheelbase * math.tan(phi), a, u[0], u[1]]


def unicycle4(x, u, _):
    px, py, th, v = x
    return [v * math.sin(th), v * math.cos(th), u[0], u[1]]


MODELS = {"bicycle6": bicycle6, "unicycle4": unicycle4}


def rk4(f, x, u, p, h):
    def add(a, b, s):
        return [ai + s * bi for ai, bi in zip(a, b)]
    k1 = f(x, u, p)
    k2 = f(add(x, k1, h / 2), u, p)
    k3 = f(add(x, k2, h / 2), u, p)
    k4 = f(add(x, k3, h), u, p)
    return [xi + h / 6 * (a + 2 * b + 2 * c + d) for xi, a, b, c, d in zip(x, k1, k2, k3, k4)]


def fail(msg):
    print("check_solution: " + msg)
    sys.exit(1)


def main():
    path = sys.argv[1]
    want = sys.argv[3] if len(sys.argv) > 3 and sys.argv[2] == "--expect-status" else None
    with open(path) as fh:
        text = fh.read()
    for bad in ("NaN", "Infinity"):
        if bad in text:
            fail(f"{bad} in file")
    d = json.loads(text)
    for key in ("format", "scenario", "dt", "steps", "integrator", "t_adv", "players", "status",
                "iterations", "outer_iterations", "solve_time_ms", "lanes"):
        if key not in d:
            fail(f"missing key {key}")
    if d["format"] != "vigil.solution/1":
        fail("format")
    if want and d["status"] != want:
        fail(f"status {d['status']}, expected {want}")
    if d["status"] == "diverged":
        # No plan: nothing that describes one may be in the file.
        for key in ("x", "u", "P", "max_constraint_violation", "costs", "merit"):
            if key in d:
                fail(f"a diverged solve's file has {key}")
        return
    K, dt = d["steps"], d["dt"]
    x, u, P = d["x"], d["u"], d["P"]
    n = sum(p["state_dim"] for p in d["players"])
    m = sum(p["control_dim"] for p in d["players"])
    if len(x) != K + 1 or len(u) != K or len(P) != K:
        fail("array lengths")
    if any(len(r) != n for r in x) or any(len(r) != m for r in u) or any(len(r) != m * n for r in P):
        fail("row lengths")
    if d["integrator"] != "rk4":
        fail("this checker integrates rk4 only")
    h = dt / d.get("substeps", 1)
    worst = 0.0
    for k in range(K):
        for p in d["players"]:
            so, sd, co, cd = p["state_offset"], p["state_dim"], p["control_offset"], p["control_dim"]
            xi = x[k][so:so + sd]
            for _ in range(d.get("substeps", 1)):
                xi = rk4(MODELS[p["model"]], xi, u[k][co:co + cd], p.get("wheelbase"), h)
            for a, b in zip(xi, x[k + 1][so:so + sd]):
                worst = max(worst, abs(a - b) / (1 + abs(b)))
    if worst > 1e-9:
        fail(f"x is not the rollout of u: worst relative error {worst:.3g}")
    if d["status"] == "converged" and d["max_constraint_violation"] > 1e-3:
        fail("converged with violation above tolerance")
    print(f"check_solution: {path}: {d['status']}, rollout error {worst:.2g}")


if __name__ == "__main__":
    main()
