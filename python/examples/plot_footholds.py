#!/usr/bin/env python3
"""Plot a terrain map and the footholds foothold's planners choose on it.

The paper's rocky mock-up is generated, scanned by the simulated
structured-light sensor into an elevation map, and a row of nominal
footholds along the walking corridor is handed to the learned planner (the
shipped model) and to the heuristic rule. The left panel shows the map with
every search window, nominal foothold and choice; the right one the learned
planner's score Q over one window, with the cells it excluded blanked.

usage: plot_footholds.py [OUT.png]
"""

import sys

import matplotlib.pyplot as plt
import numpy as np

import foothold


def main(out):
    truth = foothold.terrain("rocky", seed=1)
    scan = foothold.scan(truth, start=(0.05, 0.75), end=(1.2, 0.75), seed=1)
    m = scan.map  # heights, with the certainty and inferred layers of the CAS map
    learned = foothold.Selector("learned")
    heuristic = foothold.Selector("heuristic")
    nominals = [(x, y) for x in np.arange(0.35, 1.05, 0.1) for y in (0.70, 0.80)]

    fig, (ax_map, ax_q) = plt.subplots(1, 2, figsize=(13, 4.5), width_ratios=(1.8, 1))
    image = ax_map.imshow(m.heights * 100, origin="lower", extent=m.extent, cmap="terrain")
    fig.colorbar(image, ax=ax_map, label="height [cm] (white: unknown)")
    half = learned.window // 2 * m.resolution
    detail = None
    for nominal in nominals:
        choice = learned.choose(m, nominal)
        x0, y0 = m.cell_centre(choice.window_rows[0], choice.window_cols[0])
        ax_map.add_patch(plt.Rectangle((x0 - 0.5 * m.resolution, y0 - 0.5 * m.resolution),
                                       2 * half + m.resolution, 2 * half + m.resolution,
                                       fill=False, lw=0.6, ec="0.3"))
        ax_map.plot(*nominal, "k+", ms=6)
        if choice.found:
            ax_map.plot(*choice.position[:2], "o", mfc="none", mec="red", ms=7)
        rule = heuristic.choose(m, nominal)
        if rule.found:
            ax_map.plot(*rule.position[:2], "x", color="blue", ms=6)
        if choice.found and (detail is None or
                             choice.acceptable_cells < detail.acceptable_cells):
            detail = choice
    ax_map.plot([], [], "k+", label="nominal")
    ax_map.plot([], [], "o", mfc="none", mec="red", label="learned")
    ax_map.plot([], [], "x", color="blue", label="heuristic")
    ax_map.legend(loc="upper right")
    ax_map.set(xlabel="x [m]", ylabel="y [m]", xlim=(0.2, 1.2), ylim=(0.5, 1.0),
               title="rocky scene, CAS map from the sensor")

    # Q over the window with the fewest acceptable cells (excluded cells blank).
    q = np.where(detail.exclusion == "none", detail.q_table, np.nan)
    x = m.x[0] + detail.window_cols * m.resolution
    y = m.y[0] + detail.window_rows * m.resolution
    image = ax_q.imshow(q, origin="lower", cmap="viridis",
                        extent=(x[0] - m.resolution / 2, x[-1] + m.resolution / 2,
                                y[0] - m.resolution / 2, y[-1] + m.resolution / 2))
    fig.colorbar(image, ax=ax_q, label="Q = P + k K4")
    ax_q.plot(*detail.position[:2], "o", mfc="none", mec="red", ms=12)
    ax_q.set(xlabel="x [m]", ylabel="y [m]",
             title=f"learned Q, {detail.acceptable_cells} of {detail.window ** 2} cells acceptable")
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    print(f"plot_footholds: {len(nominals)} searches -> {out}")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "footholds.png")
