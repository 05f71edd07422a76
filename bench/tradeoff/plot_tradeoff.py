"""Plot error against cost from tradeoff.csv, with the Pareto front marked.

Usage: /usr/bin/python3 plot_tradeoff.py tradeoff.csv tradeoff.png
Left: mean uv error (texels) against texture fetches per pixel; right: image RMSE
(linear RGB) against frame time relative to `normal`. One point per method/steps,
averaged over every frame of the sweep. The Pareto front (no other point is both
cheaper and more accurate) is drawn as a line.
"""
import csv
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(path):
    groups = defaultdict(list)
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            method = row["method"] + (":march" if row.get("shadow") == "march" else "")
            name = method + ("/" + row["steps"] if row["steps"] else "")
            groups[name].append(row)
    return groups


def mean(rows, key):
    values = [float(r[key]) for r in rows if r[key] != ""]
    return sum(values) / len(values) if values else None


def pareto(points):
    front = []
    for name, x, y in sorted(points, key=lambda p: (p[1], p[2])):
        if not front or y < front[-1][2]:
            front.append((name, x, y))
    return front


def panel(axis, points, xlabel, ylabel):
    front = pareto(points)
    names = {p[0] for p in front}
    for name, x, y in points:
        on_front = name in names
        axis.scatter([x], [y], color="tab:red" if on_front else "tab:blue",
                     marker="*" if name.startswith("castle-steep") else "o", s=60 if on_front else 30)
        axis.annotate(name, (x, y), fontsize=7, xytext=(3, 3), textcoords="offset points")
    axis.plot([p[1] for p in front], [p[2] for p in front], color="tab:red", linewidth=1, label="Pareto front")
    axis.set_xlabel(xlabel)
    axis.set_ylabel(ylabel)
    axis.grid(True, alpha=0.3)
    axis.legend(fontsize=8)


def main():
    groups = load(sys.argv[1])
    uv_points, image_points = [], []
    for name, rows in groups.items():
        taps, uv = mean(rows, "taps_per_pixel"), mean(rows, "uv_err_mean")
        ratio, rmse = mean(rows, "time_ratio"), mean(rows, "rmse")
        if uv is not None and not name.startswith("displace"):
            uv_points.append((name, taps, uv))
        image_points.append((name, ratio, rmse))
    figure, axes = plt.subplots(1, 2, figsize=(14, 6))
    panel(axes[0], uv_points, "texture fetches per pixel (counted)", "mean uv error (texels)")
    axes[0].set_yscale("log")
    panel(axes[1], image_points, "frame time / normal (same run)", "image RMSE, linear RGB")
    figure.suptitle("bumpview techniques: error against cost (castle-steep = star)")
    figure.tight_layout()
    figure.savefig(sys.argv[2], dpi=110)


if __name__ == "__main__":
    main()
