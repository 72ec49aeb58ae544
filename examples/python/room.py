#!/usr/bin/env python3
"""People in a room, their social field and boundaries, a T-RRT path to one of them, and a
personal memory learning one simulated person over 20 meetings (docs/python.md).

Writes room.png (the field, B_p and B_i of each person, the path) and memory.png (the approach
distance the memory proposes at each meeting) into --output, and the learned memory as
memory.json (the C++ library's format).
"""

import argparse
import math
import os
import sys

import matplotlib

matplotlib.use(os.environ.get("MPLBACKEND", "Agg"))
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

try:
    from proxemics import personal, planning, social  # noqa: E402
except ImportError as _error:  # reported after --help
    IMPORT_ERROR = _error
else:
    IMPORT_ERROR = None

ROOM = ((0.0, 0.0), (7.5, 7.5))
ROBOT = (3.75, 0.5)


def room(output):
    people = [
        social.Person((5.3, 4.4), facing=math.pi, gender="female", relationship=0.4, id="ann"),
        social.Person((2.2, 4.4), facing=0.0, gender="male", relationship=0.9, id="bob"),
        social.Person((3.8, 6.4), facing=-math.pi / 2, gender="female", relationship=0.1,
                      id="eve"),
        social.Person((1.5, 1.8), facing=0.6, velocity=(0.4, 0.3), relationship=0.6, id="dan"),
    ]
    field = social.SocialField(people, robot=ROBOT)  # sigma_si from the paper's fuzzy model
    grid = social.Grid.covering(*ROOM, resolution=0.025)
    values = field.rasterize(grid)  # (rows, cols), row 0 at the lowest y

    # Approach ann from her front-left, on her private boundary B_p.
    goal, heading = field.approach_pose(0, social.Side.front_left)
    planner = planning.Trrt(field, bounds=ROOM, settings=planning.TrrtSettings(seed=1))
    plan = planner.solve(ROBOT, goal)
    costs = planning.evaluate_path(field, plan.path)

    fig, ax = plt.subplots(figsize=(7, 6.5))
    image = ax.imshow(values, origin="lower", extent=grid.extent, cmap="magma_r")
    fig.colorbar(image, ax=ax, label="social field F (Eq. 1)")
    for i, person in enumerate(people):
        bp = field.private_area_boundary(i)
        bi = field.interaction_boundary(i)
        ax.fill(bp[:, 0], bp[:, 1], fill=False, color="tab:red", lw=1.2,
                label="B_p (private area)" if i == 0 else None)
        ax.fill(bi[:, 0], bi[:, 1], fill=False, color="tab:blue", lw=1.0, ls="--",
                label="B_i (quality interaction)" if i == 0 else None)
        x, y = person.position
        ax.arrow(x, y, 0.35 * math.cos(person.facing), 0.35 * math.sin(person.facing),
                 width=0.03, color="black")
        ax.annotate(person.id, (x, y), xytext=(6, -14), textcoords="offset points")
    if plan.solved:
        ax.plot(plan.path[:, 0], plan.path[:, 1], "-o", color="tab:green", ms=3,
                label=f"T-RRT path (work {costs.mechanical_work:.3f})")
    ax.plot(*ROBOT, "s", color="tab:green", label="robot")
    ax.plot(*goal, "*", color="white", mec="black", ms=12, label="approach pose (ann)")
    ax.set(xlabel="x [m]", ylabel="y [m]", xlim=(ROOM[0][0], ROOM[1][0]), ylim=(ROOM[0][1], ROOM[1][1]),
           title="People in a room: field, boundaries, path")
    ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(output, "room.png"), dpi=110)
    plt.close(fig)
    print(f"room.png: {plan.status.name} ({plan.reason}), {len(plan.path)} waypoints, "
          f"mechanical work {costs.mechanical_work:.4f}")
    return plan.solved


def meetings(output, count, comfort):
    """One simulated person who steps back when the robot comes closer than `comfort` metres
    (the memory never sees that number, only the person's reactions) and says the approach was
    fine otherwise."""
    memory = personal.Memory(seed=3)
    person = social.Person((4.0, 4.0), facing=-2.4, gender="female", relationship=0.3, id="ann")
    distances = []
    for meeting in range(count):
        proposal = memory.propose(person, ROBOT, time=60.0 * meeting)  # a meeting a minute
        distances.append(proposal.approach_distance)
        if proposal.approach_distance < comfort:
            memory.feedback(person.id, reacted_at=comfort, trial=proposal.trial)
        else:
            memory.feedback(person.id, acceptable=True, trial=proposal.trial)
    memory.save(os.path.join(output, "memory.json"))

    fig, ax = plt.subplots(figsize=(6.5, 3.8))
    ax.plot(range(1, count + 1), distances, "-o", label="proposed approach distance")
    ax.axhline(comfort, color="tab:red", ls="--", label="the person's comfort distance (hidden)")
    ax.set(xlabel="meeting", ylabel="distance [m]", xticks=range(1, count + 1, 2),
           title="A personal memory learning one person")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(output, "memory.png"), dpi=110)
    plt.close(fig)
    print("memory.png: approach distance per meeting [m]: " +
          " ".join(f"{d:.3f}" for d in distances))
    print(f"best means for ann: {tuple(memory.best_means('ann'))}")
    return distances


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--output", default=".", help="directory of the PNGs (default: .)")
    parser.add_argument("--meetings", type=int, default=20, help="meetings (default 20)")
    parser.add_argument("--comfort", type=float, default=0.75,
                        help="the simulated person's comfort distance, m (default 0.75)")
    args = parser.parse_args(argv)
    if IMPORT_ERROR is not None:
        sys.exit(f"room.py: cannot import proxemics ({IMPORT_ERROR}); put the built module on "
                 "PYTHONPATH (build/python, docs/python.md)")
    if args.meetings < 1 or not (args.comfort > 0 and math.isfinite(args.comfort)):
        parser.error("--meetings must be >= 1 and --comfort finite and > 0")
    os.makedirs(args.output, exist_ok=True)
    solved = room(args.output)
    distances = meetings(args.output, args.meetings, args.comfort)
    return 0 if solved and len(distances) == args.meetings else 1


if __name__ == "__main__":
    sys.exit(main())
