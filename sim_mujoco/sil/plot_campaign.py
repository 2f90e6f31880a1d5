#!/usr/bin/python3
"""Campaign figure: collision rate and minimum separation versus T_adv per
behaviour, and the cost of defence (progress, comfort). Usage:
plot_campaign.py CAMPAIGN_DIR (reads campaign.json)."""
import json
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def main(d):
    runs = json.load(open(f"{d}/campaign.json"))
    by = defaultdict(lambda: defaultdict(list))
    for r in runs:
        by[r["behavior"]][r["t_adv_s"]].append(r)
    fig, axes = plt.subplots(1, 4, figsize=(16, 4))
    for b, per_t in sorted(by.items()):
        ts = sorted(per_t)
        axes[0].plot(ts, [100 * sum(x["collision"] for x in per_t[t]) / len(per_t[t]) for t in ts],
                     "o-", label=b)
        axes[1].boxplot([[x["min_separation_m"] for x in per_t[t]] for t in ts], positions=ts,
                        widths=0.25, manage_ticks=False)
        axes[1].plot(ts, [sorted(x["min_separation_m"] for x in per_t[t])[len(per_t[t]) // 2] for t in ts],
                     "o-", label=b)
        axes[2].plot(ts, [sum(x["progress_m"] for x in per_t[t]) / len(per_t[t]) for t in ts], "o-", label=b)
        axes[3].plot(ts, [sum(x["peak_lateral_accel_m_s2"] for x in per_t[t]) / len(per_t[t]) for t in ts],
                     "o-", label=b)
    for ax, y in zip(axes, ["collision rate (%)", "min separation (m)", "progress, mean (m)",
                            "peak lateral acc., mean (m/s^2)"]):
        ax.set_xlabel("T_adv (s)")
        ax.set_ylabel(y)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(f"{d}/campaign.png", dpi=110)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
