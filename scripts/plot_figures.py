#!/usr/bin/python3
"""Draws the paper's Figs. 5-10, the robot-study curves (Figs. 13-17) and the personal memory's
learning curves from the data files that table2, table3 (--data DIR), robot_study (--data FILE)
and personal_casts --curve (its output, curve_<answer>_<learner>.txt) write.

usage: /usr/bin/python3 scripts/plot_figures.py DATA_DIR OUT_DIR

Needs Debian's python3-matplotlib and python3-numpy (the python3 on PATH may not have them).
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

TITLES = {
    "people3": "3 people",
    "people4": "4 people",
    "people5": "5 people",
    "people4_facing_in": "4 people, facing in",
    "people4_facing_out": "4 people, facing out",
}


def save(fig, out, name):
    """Writes the figure to out/name and closes it; returns name."""
    fig.savefig(os.path.join(out, name), dpi=90)
    plt.close(fig)
    return name


def load_maps(data, stem):
    path = os.path.join(data, "maps_%s.json" % stem)
    if not os.path.exists(path):
        return None
    with open(path) as f:
        return json.load(f)


def extent(m):
    a = np.array(m["map"]["ground_truth"])
    x0, y0 = m["origin"]
    r = m["resolution"]
    return [x0, x0 + a.shape[1] * r, y0, y0 + a.shape[0] * r]


def draw_people(ax, m):
    for p in m["people"]:
        x, y = p["position"]
        th = p["facing"]
        ax.plot(x, y, "o", color="white", markeredgecolor="black", markersize=6)
        ax.arrow(x, y, 0.35 * math.cos(th), 0.35 * math.sin(th), head_width=0.12, color="black")
    sx, sy = m["robot_start"]
    ax.plot(sx, sy, "s", color="orange", markeredgecolor="black", markersize=6)


def fig5(data, out, stem):
    m = load_maps(data, stem)
    if m is None:
        return None
    fig, axes = plt.subplots(1, 3, figsize=(13, 4.4))
    vmax = max(np.max(np.array(m["map"][k])) for k in ("ground_truth", "initial", "learned"))
    panels = [("ground_truth", "ground truth", "learned"), ("initial", "initial", "initial"),
              ("learned", "after learning", "learned")]
    for ax, (key, label, tour) in zip(axes, panels):
        im = ax.imshow(np.array(m["map"][key]), origin="lower", extent=extent(m), cmap="viridis", vmin=0, vmax=vmax)
        path = np.array(m["tour"][tour]["path"])
        ax.plot(path[:, 0], path[:, 1], "-", color="red", linewidth=1.0)
        goals = np.array(m["tour"][tour]["goals"])
        ax.plot(goals[:, 0], goals[:, 1], "x", color="red")
        draw_people(ax, m)
        if key == "learned":  # one model per person: the means differ person by person
            ax.set_title("%s, one model per person" % label)
        else:
            means = m["means"][key]
            ax.set_title("%s  μ = (%.1f, %.1f, %.1f)" % (label, means[0], means[1], means[2]))
        ax.set_xlabel("x [m]")
    axes[0].set_ylabel("y [m]")
    fig.colorbar(im, ax=axes, shrink=0.8, label="F (Eq. 1)")
    fig.suptitle("Fig. 5 — social maps, %s (path: the tour with those means)" % TITLES.get(stem, stem))
    return save(fig, out, "fig5_maps_%s.png" % stem)


def fig6(data, out, stem):
    m = load_maps(data, stem)
    if m is None:
        return None
    fig, ax = plt.subplots(figsize=(5.5, 5.5))
    ext = extent(m)
    a = np.array(m["max_map"]["ground_truth"])
    xs = np.linspace(ext[0], ext[1], a.shape[1], endpoint=False) + m["resolution"] / 2
    ys = np.linspace(ext[2], ext[3], a.shape[0], endpoint=False) + m["resolution"] / 2
    level = m["private_level"]
    styles = [("ground_truth", "blue", "-", "ground truth"), ("initial", "green", "--", "initial"),
              ("learned", "red", "--", "after learning (personal memory)")]
    for key, color, ls, label in styles:
        ax.contour(xs, ys, np.array(m["max_map"][key]), levels=[level], colors=color, linestyles=ls, linewidths=1.5)
        ax.plot([], [], color=color, linestyle=ls, label=label)
    draw_people(ax, m)
    ax.set_aspect("equal")
    cx = np.mean([p["position"][0] for p in m["people"]])
    cy = np.mean([p["position"][1] for p in m["people"]])
    ax.set_xlim(cx - 3, cx + 3)
    ax.set_ylim(cy - 3, cy + 3)
    ax.legend(loc="upper right", fontsize=8)
    ax.set_title("Fig. 6 — private-area boundaries (f_i = e⁻²), %s" % TITLES.get(stem, stem), fontsize=9)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    return save(fig, out, "fig6_boundaries_%s.png" % stem)


def fig7(data, out, stem):
    m = load_maps(data, stem)
    if m is None:
        return None
    s = m["spread"]
    r = np.linspace(0, 1, 201)
    fig, axes = plt.subplots(3, 1, figsize=(5.5, 7), sharex=True)
    for ax, key, label in zip(axes, ("ground_truth", "initial", "learned"),
                              ("ground truth", "initial", "after learning (one shared model)")):
        for mu, name, color in zip(m["means"][key], ("Fam", "Acq", "Str"), ("tab:blue", "tab:orange", "tab:green")):
            ax.plot(r, np.exp(-((r - mu) ** 2) / (2 * s * s)), color=color, label="%s μ=%.1f" % (name, mu))
        ax.set_title(label, fontsize=9)
        ax.set_ylim(0, 1.05)
        ax.legend(fontsize=7, loc="upper right")
    axes[-1].set_xlabel("relationship degree r_i")
    fig.suptitle("Fig. 7 — relationship membership functions (%s)" % TITLES.get(stem, stem), fontsize=10)
    fig.tight_layout()
    return save(fig, out, "fig7_membership.png")


def load_csv(path):
    if not os.path.exists(path):
        return None
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def load_curves(data, stem):
    return load_csv(os.path.join(data, "curves_%s.csv" % stem))


def curves_figure(data, out, column, ylabel, fig_no, title, name):
    stems = [s for s in ("people3", "people4", "people5") if load_curves(data, s) is not None]
    if not stems:
        return None
    fig, axes = plt.subplots(1, len(stems), figsize=(4.3 * len(stems), 3.4), squeeze=False)
    for ax, stem in zip(axes[0], stems):
        c = load_curves(data, stem)
        p = load_csv(os.path.join(data, "personal_curves_%s.csv" % stem))
        if p is not None:
            ax.plot(p["tour"], p["personal_" + column], color="red", label="learned, personal memory (tours)")
        ax.plot(c["iteration"], c["shared_" + column], color="darkorange", label="learned, one shared model")
        ax.plot(c["iteration"], c["fixed_" + column], color="blue", label="fixed parameters")
        ax.set_title(TITLES[stem], fontsize=9)
        ax.set_xlabel("iteration (tour)")
        ax.set_xscale("log")
    axes[0][0].set_ylabel(ylabel)
    axes[0][0].legend(fontsize=7)
    fig.suptitle("Fig. %d — %s (mean over seeds)" % (fig_no, title), fontsize=10)
    fig.tight_layout()
    return save(fig, out, name)


def robot_study(data, out):
    path = os.path.join(data, "robot_study.csv")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        rows = list(csv.DictReader(f))
    subjects = sorted({int(r["subject"]) for r in rows})
    fig, axes = plt.subplots(1, len(subjects), figsize=(3.2 * len(subjects), 3.2), sharey=True, squeeze=False)
    for ax, s in zip(axes[0], subjects):
        rs = [r for r in rows if int(r["subject"]) == s]
        t = [int(r["trial"]) for r in rs]
        ax.plot(t, [float(r["distance"]) for r in rs], color="tab:blue", linewidth=1, label="interaction distance")
        ax.axhline(float(rs[0]["b_i"]), color="green", label="B_i")
        ax.axhline(float(rs[0]["b_p"]), color="red", label="B_p")
        ax.set_title("Person %d" % s, fontsize=9)
        ax.set_xlabel("trial")
    axes[0][0].set_ylabel("distance [m]")
    axes[0][0].legend(fontsize=7)
    fig.suptitle("Figs. 13–17 in simulation — interaction distance per trial", fontsize=10)
    fig.tight_layout()
    return save(fig, out, "fig13_17_robot_study.png")


def learning_curves(data, out):
    """The share of people at a best state after each meeting (personal_casts --curve, mean over
    casts 1-20), the memory against the random baseline, per answer kind."""
    kinds = [("reaction", "reaction"), ("yes-no", "yes/no"), ("flipped", "yes/no, 10 % flipped"),
             ("reward", "reward")]
    fig, ax = plt.subplots(figsize=(6.4, 4.0))
    drawn = 0
    for colour, (stem, label) in zip(["tab:blue", "tab:orange", "tab:green", "tab:red"], kinds):
        for learner, style in (("memory", "-"), ("random", ":")):
            path = os.path.join(data, "curve_%s_%s.txt" % (stem, learner))
            if not os.path.exists(path):
                continue
            meetings, mean = None, None
            with open(path) as f:
                for line in f:
                    if line.startswith("curve: share of people at a best state (tolerance)"):
                        meetings = [int(x) for x in line.split("meeting")[1].split()]
                    elif meetings and mean is None and line.strip().startswith("mean"):
                        mean = [float(x) for x in line.split()[1:]]
            if not meetings or not mean:
                continue
            name = label + (" (memory)" if learner == "memory" else " (random baseline)")
            ax.plot(meetings, mean, style, marker="o", markersize=3, color=colour, label=name)
            drawn += 1
    if not drawn:
        plt.close(fig)
        return None
    ax.set_xscale("log")
    ax.set_xlabel("meetings per person")
    ax.set_ylabel("share of people at a best state")
    ax.set_ylim(0, 1.02)
    ax.legend(fontsize=7)
    ax.set_title("Learning a person in a handful of meetings (random casts 1-20)", fontsize=10)
    fig.tight_layout()
    return save(fig, out, "learning_curves.png")


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    data, out = sys.argv[1], sys.argv[2]
    os.makedirs(out, exist_ok=True)
    made = []
    for stem in TITLES:
        made += [fig5(data, out, stem), fig6(data, out, stem)]
    made.append(fig7(data, out, "people5"))
    made.append(curves_figure(data, out, "map_error", "social map error", 8, "social map error", "fig8_map_error.png"))
    made.append(curves_figure(data, out, "id", "ID per person", 9, "interaction degree", "fig9_interaction_degree.png"))
    made.append(curves_figure(data, out, "ud", "UD per person", 10, "unacceptable degree", "fig10_unacceptable_degree.png"))
    made.append(robot_study(data, out))
    made.append(learning_curves(data, out))
    made = [m for m in made if m]
    if not made:
        sys.exit("plot_figures.py: no data files in %s" % data)
    print("wrote %d figures to %s: %s" % (len(made), out, " ".join(made)))


if __name__ == "__main__":
    main()
