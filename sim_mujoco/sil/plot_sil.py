#!/usr/bin/python3
"""PNG figures of one vigil-sil run: top-down trajectories with lanes,
separation over time, solve time per cycle. Usage: plot_sil.py RUN_DIR"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def main(run_dir):
    rows = [json.loads(line) for line in open(f"{run_dir}/log.jsonl")]
    summary = json.load(open(f"{run_dir}/summary.json"))
    if not rows:
        sys.exit(f"plot_sil.py: {run_dir}/log.jsonl is empty")
    t = [r["t"] for r in rows]
    n = len(rows[0]["agents"])
    title = (f"{summary['scenario']}, {summary['behavior']}, T_adv {summary['t_adv_s']} s, "
             f"seed {summary['seed']}")

    fig, ax = plt.subplots(figsize=(6, 8))
    xs = [a[0] for r in rows for a in r["agents"]]
    ys = [a[1] for r in rows for a in r["agents"]]
    pad = 6.0
    box = (min(xs) - pad, max(xs) + pad, min(ys) - pad, max(ys) + pad)
    for lane in summary["lanes"]:
        lx, ly = [p[0] for p in lane], [p[1] for p in lane]
        ax.plot(lx, ly, color="0.6", lw=1, ls="--")
    for i in range(n):
        px = [r["agents"][i][0] for r in rows]
        py = [r["agents"][i][1] for r in rows]
        label = "ego" if i == 0 else f"agent {i}"
        ax.plot(px, py, lw=2 if i == 0 else 1.5, label=label)
        ax.plot(px[0], py[0], "o", color=ax.lines[-1].get_color())
    k = summary.get("min_separation_time_s", 0)
    ax.set_xlim(box[0], box[1])
    ax.set_ylim(box[2], box[3])
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    verdict = "COLLISION" if summary["collision"] else "no collision"
    ax.set_title(f"{title}\n{verdict}, min separation {summary['min_separation_m']:.2f} m at {k:.1f} s",
                 fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(f"{run_dir}/trajectories.png", dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(7, 3))
    ax.plot(t, [r["separation_m"] for r in rows])
    ax.axhline(0, color="k", lw=0.5)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("separation, ego to nearest (m)")
    ax.set_title(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(f"{run_dir}/separation.png", dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(7, 3))
    solved = [r for r in rows if r.get("solved", True)]  # SAFE_STOP and rejected inputs do not solve
    ax.plot([r["t"] for r in solved], [r["solve_ms"] for r in solved], ".", ms=3)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("solve time (ms, wall)")
    ax.set_title(f"{title}: {len(solved)} solves, p50 {summary['solve_ms']['p50']:.2f}, "
                 f"p99 {summary['solve_ms']['p99']:.2f}, max {summary['solve_ms']['max']:.2f} ms",
                 fontsize=9)
    fig.tight_layout()
    fig.savefig(f"{run_dir}/solve_time.png", dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
