#!/usr/bin/python3
"""Plot vigil.solution/1 files as top-down trajectory panels, one per T_adv.

The figure follows Fig. 2 and 3 of "Encoding Defensive Driving as a Dynamic
Nash Game": every agent's path (faint at t = 0, solid at the horizon), the
lanes, start markers, and the ego's proximity circle at its closest approach
to any other agent. Optionally a second figure shows the ego-to-agent
distances over time against d_prox.

Usage (needs matplotlib, so run Debian's interpreter):
    /usr/bin/python3 planner/tools/plot_solutions.py --out FIG.png \
        [--title TEXT] [--d-prox METRES] [--separation FIG2.png] FILE.json ...

The file format is /work/shared/design/solution-format.md. A "diverged"
solve carries no trajectory; its panel is left empty and says so.
"""
import argparse
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (backend must be chosen first)
import numpy as np  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

FORMAT = "vigil.solution/1"
REQUIRED = ("scenario", "dt", "steps", "t_adv", "players", "status", "iterations", "lanes")
MARGIN_M = 8.0          # lane context shown around the trajectories
MIN_WIDTH_RATIO = 0.25  # keep panels of long straight roads from becoming slivers
MARKERS_PER_PATH = 30


class BadFile(Exception):
    pass


def is_number(v, integer=False):
    # bool is an int subclass in Python but never a valid count or time here.
    return isinstance(v, int if integer else (int, float)) and not isinstance(v, bool)


def load(path):
    """Read and check one solution; return it with `pos` as (K+1, N, 2) or None."""
    try:
        with open(path) as f:
            sol = json.load(f)
    except OSError as e:
        raise BadFile(f"cannot read: {e.strerror}")
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise BadFile(f"not valid JSON ({e})")
    if not isinstance(sol, dict):
        raise BadFile("top level is not a JSON object")
    if sol.get("format") != FORMAT:
        raise BadFile(f"format is {sol.get('format')!r}, expected {FORMAT!r}")
    missing = [k for k in REQUIRED if k not in sol]
    if missing:
        raise BadFile("missing key(s): " + ", ".join(missing))
    bad = [k for k in ("dt", "t_adv", "steps", "iterations")
           if not is_number(sol[k], integer=k in ("steps", "iterations"))]
    if bad:
        raise BadFile("not a number of the right kind: " + ", ".join(bad))
    players = sol["players"]
    if not isinstance(players, list) or not players:
        raise BadFile("'players' is not a non-empty array")
    for i, p in enumerate(players):
        if not (isinstance(p, dict) and "name" in p and is_number(p.get("state_offset"), True)
                and is_number(p.get("state_dim"), True) and p["state_dim"] >= 2):
            raise BadFile(f"players[{i}] lacks name or integer state_offset/state_dim")
    if not isinstance(sol["lanes"], list):
        raise BadFile("'lanes' is not an array")
    for i, lane in enumerate(sol["lanes"]):
        pts = None
        if isinstance(lane, dict) and is_number(lane.get("half_width")):
            try:
                pts = np.asarray(lane.get("points"), dtype=float)
            except (TypeError, ValueError):
                pass
        if pts is None or pts.ndim != 2 or pts.shape[1] != 2 or not np.isfinite(pts).all():
            raise BadFile(f"lanes[{i}] is not {{points: [[x, y], ...], half_width}}")
        # Repeated vertices have no direction, so the edge offset would be NaN.
        keep = np.r_[True, np.any(np.diff(pts, axis=0) != 0, axis=1)]
        lane["points"] = pts[keep]
    sol["pos"] = None
    if "x" not in sol:
        # Only a diverged solve may omit the trajectory (it had NaN/Inf).
        if sol["status"] != "diverged":
            raise BadFile(f"no 'x' although status is {sol['status']!r}")
        return sol
    try:
        x = np.asarray(sol["x"], dtype=float)
    except (TypeError, ValueError):
        raise BadFile("'x' is not a rectangular array of numbers")
    if not np.isfinite(x).all():  # null becomes NaN in asarray
        raise BadFile("'x' holds null or non-finite values")
    width = max(p["state_offset"] + p["state_dim"] for p in players)
    if x.ndim != 2 or x.shape[0] != sol["steps"] + 1 or x.shape[1] < width:
        raise BadFile(f"'x' has shape {x.shape}, expected ({sol['steps'] + 1}, >={width})")
    sol["pos"] = np.stack([x[:, p["state_offset"]:p["state_offset"] + 2] for p in players], axis=1)
    return sol


def closest_approach(pos):
    """Return (step, other player, distances (K+1, N-1)) of the ego's minimum separation."""
    dist = np.linalg.norm(pos[:, 1:] - pos[:, :1], axis=2)
    k, j = np.unravel_index(np.argmin(dist), dist.shape)
    return k, j + 1, dist


def clip_segment(a, b, lo, hi):
    """Liang-Barsky: the part of segment a-b inside the box [lo, hi], or None."""
    d = b - a
    t0, t1 = 0.0, 1.0
    for p, q in ((-d[0], a[0] - lo[0]), (d[0], hi[0] - a[0]),
                 (-d[1], a[1] - lo[1]), (d[1], hi[1] - a[1])):
        if p == 0:
            if q < 0:
                return None
        elif p < 0:
            t0 = max(t0, q / p)
        else:
            t1 = min(t1, q / p)
    return (a + t0 * d, a + t1 * d) if t0 < t1 else None


def clip_polyline(pts, lo, hi):
    """Cut a polyline to the box, returning the visible pieces as arrays."""
    pieces, cur = [], []
    for a, b in zip(pts[:-1], pts[1:]):
        seg = clip_segment(a, b, lo, hi)
        if seg is None:
            if cur:
                pieces.append(np.array(cur))
            cur = []
            continue
        if not cur or not np.allclose(cur[-1], seg[0]):
            if cur:
                pieces.append(np.array(cur))
            cur = [seg[0]]
        cur.append(seg[1])
    if cur:
        pieces.append(np.array(cur))
    return pieces


def offset_polyline(pts, dist):
    """Shift a polyline sideways by `dist` (left positive) using vertex normals."""
    tang = np.gradient(pts, axis=0)
    tang /= np.linalg.norm(tang, axis=1, keepdims=True)
    return pts + dist * np.column_stack([-tang[:, 1], tang[:, 0]])


def draw_lanes(ax, lanes, lo, hi):
    # Several players usually share a lane; draw each distinct one once.
    seen = set()
    for lane in lanes:
        centre = lane["points"]
        key = (centre.tobytes(), lane["half_width"])
        if key in seen or len(centre) < 2:
            continue
        seen.add(key)
        for off, style in ((0.0, dict(ls="--", lw=0.8)), (lane["half_width"], dict(lw=0.6)),
                           (-lane["half_width"], dict(lw=0.6))):
            for piece in clip_polyline(offset_polyline(centre, off), lo, hi):
                ax.plot(piece[:, 0], piece[:, 1], color="0.6", zorder=1, **style)


def view_box(sols):
    """Common limits for all panels so paths can be compared across T_adv."""
    paths = [s["pos"].reshape(-1, 2) for s in sols if s["pos"] is not None]
    if not paths:  # all diverged: nothing to frame, so show the origin's surroundings
        paths = [np.zeros((1, 2))]
    pts = np.concatenate(paths)
    lo, hi = pts.min(axis=0) - MARGIN_M, pts.max(axis=0) + MARGIN_M
    span = hi - lo
    for a, b in ((0, 1), (1, 0)):
        need = MIN_WIDTH_RATIO * span[b] - span[a]
        if need > 0:
            lo[a] -= need / 2
            hi[a] += need / 2
    return lo, hi


def min_sep_text(sol):
    if sol["pos"] is None or sol["pos"].shape[1] < 2:
        return "no other agent"
    k, j, dist = closest_approach(sol["pos"])
    who = sol["players"][j]["name"]
    return f"min sep {dist[k, j - 1]:.2f} m\n({who}, t = {k * sol['dt']:.1f} s)"


def draw_panel(ax, sol, colours, lo, hi, d_prox):
    title = f"$T_{{adv}}$ = {sol['t_adv']:g} s: {sol['status']}"
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel("x [m]")
    draw_lanes(ax, sol["lanes"], lo, hi)
    pos = sol["pos"]
    if pos is None:
        ax.set_title(title + "\nno trajectory to plot", fontsize=9)
        return
    stride = max(1, len(pos) // MARKERS_PER_PATH)
    alpha = np.linspace(0.15, 1.0, len(pos))[::stride]  # fade = earlier in time
    # Ego last and bolder: in shared lanes the others would otherwise hide it.
    for i in reversed(range(pos.shape[1])):
        p, c = pos[:, i], colours[i % len(colours)]
        ax.plot(p[:, 0], p[:, 1], color=c, lw=1.8 if i == 0 else 1.0, alpha=0.7, zorder=2)
        rgba = np.tile(matplotlib.colors.to_rgba(c), (len(alpha), 1))
        rgba[:, 3] = alpha
        ax.scatter(p[::stride, 0], p[::stride, 1], s=12, color=rgba, lw=0, zorder=3)
        ax.plot(*p[0], marker="s", ms=6, mfc="white", mec=c, mew=1.5, zorder=4)
        # An arrowhead at the end shows the direction of travel, which the
        # fading alone leaves ambiguous on looping paths.
        ax.annotate("", xy=p[-1], xytext=p[-2] if np.any(p[-1] != p[-2]) else p[0], zorder=4,
                    arrowprops=dict(arrowstyle="-|>", color=c, lw=1.0, mutation_scale=14))
    if pos.shape[1] > 1:
        k, j, _ = closest_approach(pos)
        ax.add_patch(plt.Circle(pos[k, 0], d_prox, fill=False, color="k", lw=1.0, ls=":", zorder=5))
        ax.plot(*pos[k, 0], "k+", ms=8, zorder=6)
        ax.plot(*pos[k, j], "kx", ms=7, mew=1.5, zorder=6)
    ax.set_title(f"{title}, {sol['iterations']} it\n{min_sep_text(sol)}", fontsize=9)


def legend_handles(sol, colours):
    handles = [Line2D([], [], color=colours[i % len(colours)], marker="o", ms=4, label=p["name"])
               for i, p in enumerate(sol["players"])]
    handles += [Line2D([], [], ls="", marker="s", mfc="white", mec="k", label="start"),
                Line2D([], [], ls=":", marker="+", color="k",
                       label="ego and $d_{prox}$ at closest approach"),
                Line2D([], [], ls="", marker="x", color="k", label="other agent then")]
    return handles


def plot_trajectories(sols, out, title, d_prox):
    lo, hi = view_box(sols)
    span = hi - lo
    # Size panels to the data's aspect so equal axes leave little empty paper.
    panel_w = 3.0
    panel_h = min(8.0, panel_w * span[1] / span[0])
    fig, axes = plt.subplots(1, len(sols), figsize=(panel_w * len(sols) + 0.8, panel_h + 1.6),
                             sharey=True, squeeze=False)
    colours = plt.get_cmap("tab10").colors
    for ax, sol in zip(axes[0], sols):
        draw_panel(ax, sol, colours, lo, hi, d_prox)
    axes[0][0].set_ylabel("y [m]")
    default = f"{sols[0]['scenario']}: positions over time (faint = early, arrow = end)"
    fig.suptitle(title or default)
    fig.tight_layout()
    # Equal aspect shrinks the axes only at draw time, so place the legend
    # under the drawn axes and crop, rather than reserving a fixed strip.
    fig.canvas.draw()
    below = axes[0][0].get_tightbbox(fig.canvas.get_renderer()).transformed(
        fig.transFigure.inverted()).y0
    handles = legend_handles(sols[0], colours)
    fig.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, below),
               ncol=(len(handles) + 1) // 2, fontsize=8, frameon=False)
    fig.savefig(out, dpi=130, bbox_inches="tight")
    plt.close(fig)


def plot_separation(sols, out, title, d_prox):
    fig, axes = plt.subplots(1, len(sols), figsize=(3.6 * len(sols) + 0.6, 3.4),
                             sharex=True, sharey=True, squeeze=False)
    colours = plt.get_cmap("tab10").colors
    for ax, sol in zip(axes[0], sols):
        ax.axhline(d_prox, color="k", ls=":", lw=1, label="$d_{prox}$")
        ax.set_xlabel("t [s]")
        ax.grid(alpha=0.3)
        if sol["pos"] is None or sol["pos"].shape[1] < 2:
            what = "no trajectory to plot" if sol["pos"] is None else "no other agent"
            ax.set_title(f"$T_{{adv}}$ = {sol['t_adv']:g} s: {sol['status']}\n{what}",
                         fontsize=9)
            continue
        _, _, dist = closest_approach(sol["pos"])
        t = np.arange(len(dist)) * sol["dt"]
        for j in range(dist.shape[1]):
            ax.plot(t, dist[:, j], color=colours[(j + 1) % len(colours)],
                    label=sol["players"][j + 1]["name"])
        ax.set_title(f"$T_{{adv}}$ = {sol['t_adv']:g} s: {sol['status']}\n{min_sep_text(sol)}",
                     fontsize=9)
    axes[0][0].set_ylabel("distance to ego [m]")
    axes[0][0].set_ylim(bottom=0)
    axes[0][-1].legend(fontsize=8)
    fig.suptitle(title or f"{sols[0]['scenario']}: ego separation")
    fig.tight_layout()
    fig.savefig(out, dpi=130)
    plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("files", nargs="+", metavar="FILE.json")
    ap.add_argument("--out", required=True, help="trajectory figure (PNG)")
    ap.add_argument("--separation", help="optional separation-over-time figure (PNG)")
    ap.add_argument("--title", help="figure title")
    ap.add_argument("--d-prox", type=float, default=5.0, help="proximity radius, m (default 5)")
    args = ap.parse_args(argv)
    sols = []
    for path in args.files:
        try:
            sols.append(load(path))
        except BadFile as e:
            sys.exit(f"plot_solutions: {path}: {e}")
    sols.sort(key=lambda s: s["t_adv"])
    plot_trajectories(sols, args.out, args.title, args.d_prox)
    if args.separation:
        plot_separation(sols, args.separation, args.title, args.d_prox)


if __name__ == "__main__":
    main()
