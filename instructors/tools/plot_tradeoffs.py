#!/usr/bin/env python3
"""Draws the plots of `cg --tradeoffs` from its CSV files.

usage: plot_tradeoffs.py FOLDER

Reads FOLDER/<study>.csv for every study cg wrote and writes FOLDER/<study>.png beside it.
cg runs this script itself when a Python with matplotlib is found; run it by hand to
redraw the plots after editing it. Needs matplotlib (Debian: python3-matplotlib).
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no window
import matplotlib.pyplot as plt  # noqa: E402

HALF_LEVEL = 0.5 / 255.0  # half an 8-bit level: an error below it never changes a saved pixel
COLOURS = plt.rcParams["axes.prop_cycle"].by_key()["color"]


def read(folder, name):
    path = os.path.join(folder, name + ".csv")
    if not os.path.exists(path):
        return None
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))

    def value(text):
        try:
            return float(text)
        except ValueError:
            return text

    return [{k: value(v) for k, v in row.items()} for row in rows]


def spread(rows, column):
    """Median and the distances to the smallest and largest run, for error bars."""
    med = [r[column] for r in rows]
    low = [r[column] - r[column + "_min"] for r in rows]
    high = [r[column + "_max"] - r[column] for r in rows]
    return med, [low, high]


def finite(x):
    return isinstance(x, float) and math.isfinite(x)


def save(fig, folder, name, note):
    fig.text(0.01, 0.005, note, fontsize=7.5, color="0.35", ha="left", va="bottom")
    fig.tight_layout(rect=(0, 0.04, 1, 1))
    fig.savefig(os.path.join(folder, name + ".png"), dpi=110)
    plt.close(fig)


TIMING_NOTE = "Points: median of repeated runs; bars: smallest to largest run."


def gauss_kernel_size(folder):
    rows = read(folder, "gauss_kernel_size")
    if not rows:
        return
    fig, (left, right) = plt.subplots(1, 2, figsize=(12, 4.8))
    sigmas = sorted({r["sigma"] for r in rows})
    for i, sigma in enumerate(sigmas):
        sel = sorted((r for r in rows if r["sigma"] == sigma), key=lambda r: r["kernel_size"])
        colour = COLOURS[i % len(COLOURS)]
        left.plot([r["radius_in_sigmas"] for r in sel], [r["max_error_levels"] for r in sel], "o-", color=colour,
                  label="sigma %g px" % sigma)
        for r in sel:
            if r["setting"] == "sheet":
                left.plot(r["radius_in_sigmas"], r["max_error_levels"], "*", color=colour, markersize=16)
                left.annotate("sheet: %dx%d" % (r["kernel_size"], r["kernel_size"]),
                              (r["radius_in_sigmas"], r["max_error_levels"]), textcoords="offset points",
                              xytext=(8, 4), fontsize=8)
        med, err = spread(sel, "separable_ms")
        right.errorbar([r["kernel_size"] for r in sel], med, yerr=err, fmt="o-", color=colour, capsize=3,
                       label="separable, sigma %g" % sigma)
        two_d = [r for r in sel if finite(r["filter2d_ms"])]
        if two_d:
            med, err = spread(two_d, "filter2d_ms")
            right.errorbar([r["kernel_size"] for r in two_d], med, yerr=err, fmt="s--", color=colour, capsize=3,
                           alpha=0.7, label="2D, sigma %g" % sigma)
    left.set_yscale("log")
    left.axhline(0.5, color="0.4", linestyle=":", linewidth=1)
    left.text(min(r["radius_in_sigmas"] for r in rows), 0.55, "half an 8-bit level: invisible below", fontsize=8,
              color="0.3")
    left.axvline(3.0, color="0.6", linestyle="--", linewidth=1)
    left.text(3.05, left.get_ylim()[0] * 3, "automatic size\n2 ceil(3 sigma) + 1", fontsize=8, color="0.3")
    left.set_xlabel("kernel radius (kernel_size - 1) / 2, in multiples of sigma")
    left.set_ylabel("largest error to the untruncated Gaussian [8-bit levels]")
    left.set_title("Accuracy: a wider kernel is closer to the true Gaussian")
    left.legend(fontsize=8, loc="upper right")
    left.grid(True, which="both", alpha=0.3)
    right.set_yscale("log")
    right.set_xlabel("kernel size k [taps]")
    right.set_ylabel("time per filter [ms]")
    right.set_title("Cost: separable grows with k, 2D with k^2")
    right.legend(fontsize=7, ncol=2)
    right.grid(True, which="both", alpha=0.3)
    fig.suptitle("Gauss: how wide a kernel for a given sigma?")
    save(fig, folder, "gauss_kernel_size", TIMING_NOTE + " Error: every pixel and channel of an image crop, "
         "against a kernel 8 sigma wide in double precision.")


def gauss_methods(folder):
    rows = read(folder, "gauss_methods")
    if not rows:
        return
    fig, (left, right) = plt.subplots(1, 2, figsize=(12, 4.5))
    k = [r["kernel_size"] for r in rows]
    for column, label, fmt in (("filter2d_ms", "2D (Image::filter)", "s-"),
                               ("separable_ms", "separable (Image::filter_separable)", "o-")):
        med, err = spread(rows, column)
        left.errorbar(k, med, yerr=err, fmt=fmt, capsize=3, label=label)
    left.set_xscale("log")
    left.set_yscale("log")
    left.set_xticks(k)
    left.set_xticklabels(["%d" % v for v in k])
    left.minorticks_off()
    left.grid(True, which="major", axis="y", alpha=0.3)
    left.set_xlabel("kernel size k [taps] (sigma = (k - 1) / 6)")
    left.set_ylabel("time per filter [ms]")
    left.set_title("Time")
    left.legend(fontsize=8)
    right.plot(k, [r["speedup"] for r in rows], "o-", color=COLOURS[2], label="measured")
    right.plot(k, [v / 2.0 for v in k], ":", color="0.5", label="k^2 / 2k = k / 2 multiply-adds")
    right.legend(fontsize=8)
    for r in rows:
        right.annotate("%.1fx" % r["speedup"], (r["kernel_size"], r["speedup"]), textcoords="offset points",
                       xytext=(4, 4), fontsize=8)
    right.set_xlabel("kernel size k [taps]")
    right.set_ylabel("speed-up of separable over 2D [x]")
    right.set_title("Speed-up (the two results differ by at most %.1g)" % max(r["max_difference"] for r in rows))
    right.grid(True, alpha=0.3)
    fig.suptitle("Gauss: 2D against separable filter, same result up to float rounding")
    save(fig, folder, "gauss_methods", TIMING_NOTE)


def gauss_accumulation(folder):
    rows = read(folder, "gauss_accumulation")
    if not rows:
        return
    fig, (left, right) = plt.subplots(1, 2, figsize=(12, 4.8))
    groups = []
    for r in rows:
        key = "%s\n%s" % (r["setting"], r["method"])
        if key not in groups:
            groups.append(key)
    width = 0.38
    for j, sums in enumerate(("float", "double")):
        sel = [r for r in rows if r["sums"] == sums]
        xs = [groups.index("%s\n%s" % (r["setting"], r["method"])) + (j - 0.5) * width for r in sel]
        left.bar(xs, [r["max_error"] for r in sel], width, label="%s sums" % sums, color=COLOURS[j])
        med, err = spread(sel, "time_ms")
        right.bar(xs, med, width, yerr=err, capsize=3, label="%s sums" % sums, color=COLOURS[j])
    for ax in (left, right):
        ax.set_xticks(range(len(groups)))
        ax.set_xticklabels(groups, fontsize=8)
        ax.set_yscale("log")
        ax.legend(fontsize=8)
        ax.grid(True, axis="y", which="both", alpha=0.3)
    left.axhline(HALF_LEVEL, color="0.4", linestyle=":", linewidth=1)
    left.text(-0.4, HALF_LEVEL * 1.3, "half an 8-bit level", fontsize=8, color="0.3")
    left.set_ylabel("largest error to a float64 filter [pixel value, 1 = white]")
    left.set_title("Error: both far below what an 8-bit image shows")
    right.set_ylabel("time per filter [ms]")
    right.set_title("Time")
    fig.suptitle("Gauss: float against double accumulation of the filter sums")
    save(fig, folder, "gauss_accumulation", TIMING_NOTE + " Double sums: the same algorithm and float weights, "
         "the sums in double, one rounding at the end.")


def fourier(folder):
    rows = read(folder, "fourier")
    if not rows:
        return
    fig, (left, right) = plt.subplots(1, 2, figsize=(12, 5.6))
    methods = []
    for r in rows:
        if r["method"] not in methods:
            methods.append(r["method"])
    labels = {"dft float": "sheet's DFT, float sums", "dft double": "sheet's DFT, double sums",
              "fft": "framework's FFT"}
    for i, m in enumerate(methods):
        colour = COLOURS[i % len(COLOURS)]
        squares = sorted((r for r in rows if r["method"] == m and r["width"] == r["height"]), key=lambda r: r["values"])
        lines = [r for r in rows if r["method"] == m and r["width"] != r["height"]]
        left.plot([r["values"] for r in squares], [r["relative_l2_error"] for r in squares], "o-", color=colour,
                  label=labels.get(m, m) + ", N x N")
        left.plot([r["values"] for r in lines], [r["relative_l2_error"] for r in lines], "D", color=colour,
                  markerfacecolor="none", markersize=8, label=labels.get(m, m) + ", 1 x N and N x 1")
        med, err = spread(squares, "time_ms")
        right.errorbar([r["values"] for r in squares], med, yerr=err, fmt="o-", color=colour, capsize=3,
                       label=labels.get(m, m))
        if lines:
            med, err = spread(lines, "time_ms")
            right.errorbar([r["values"] for r in lines], med, yerr=err, fmt="D", color=colour, capsize=3,
                           markerfacecolor="none", markersize=8)
    # One label per length of the one-row and one-column inputs, at the float sums' point.
    lengths = sorted({r["values"] for r in rows if r["width"] == 1 or r["height"] == 1})
    for n in lengths:
        first = [r for r in rows if r["values"] == n and r["method"] == methods[0] and (r["width"] == 1 or r["height"] == 1)]
        names = " / ".join("%dx%d" % (r["width"], r["height"]) for r in first)
        left.annotate(names, (n, max(r["relative_l2_error"] for r in first)), textcoords="offset points",
                      xytext=(8, -3), fontsize=7)
    for ax in (left, right):
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("values transformed M x N")
        ax.grid(True, which="both", alpha=0.3)
    left.set_ylabel("relative L2 error to a long double transform")
    left.set_title("Accuracy: float sums lose digits as the sums grow")
    left.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2)
    right.set_ylabel("time per inverse transform [ms], one thread")
    right.set_title("Time: DFT O(MN (M + N)), FFT O(MN log MN)")
    right.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=3)
    fig.suptitle("Fourier: the sheet's separable DFT against the framework's FFT (squares, primes and 1 x N)")
    save(fig, folder, "fourier", TIMING_NOTE + " Hollow diamonds: one-row and one-column inputs of prime length.")


def bvh_builders(folder):
    rows = read(folder, "bvh_builders")
    if not rows:
        return
    median = [r for r in rows if r["builder"] == "median"]
    sah = sorted((r for r in rows if r["builder"] == "sah"), key=lambda r: r["leaf_size"])
    fig, axes = plt.subplots(1, 4, figsize=(16, 4.3))
    panels = [("build_ms", "build time [ms]", "Build time", True),
              ("incoherent_mrays", "million rays per second, one thread", "Ray rate (higher is better)", True),
              ("sah_cost", "SAH cost (expected tests per ray)", "SAH cost (lower is better)", False),
              ("bytes_per_triangle", "bytes per triangle", "Memory", False)]
    for ax, (column, ylabel, title, has_spread) in zip(axes, panels):
        if sah:
            xs = [r["leaf_size"] for r in sah]
            if has_spread:
                med, err = spread(sah, column)
                ax.errorbar(xs, med, yerr=err, fmt="o-", capsize=3, color=COLOURS[0],
                            label="SAH" + (", incoherent rays" if column == "incoherent_mrays" else ""))
            else:
                ax.plot(xs, [r[column] for r in sah], "o-", color=COLOURS[0], label="SAH")
            if column == "incoherent_mrays":
                med, err = spread(sah, "primary_mrays")
                ax.errorbar(xs, med, yerr=err, fmt="s--", capsize=3, color=COLOURS[2], label="SAH, primary rays")
        for r in median:
            ax.axhline(r[column], color=COLOURS[1], linestyle="-.", linewidth=1.5,
                       label="sheet's median split (leaf size 8)" + (", incoherent" if column == "incoherent_mrays" else ""))
            if column == "incoherent_mrays":
                ax.axhline(r["primary_mrays"], color=COLOURS[3], linestyle=":", linewidth=1.5,
                           label="sheet's median split, primary")
        ax.set_xlabel("SAH leaf size limit [triangles]")
        ax.set_ylabel(ylabel)
        ax.set_title(title)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
        ax.set_ylim(bottom=0)
    fig.suptitle("BVH: the sheet's median split against the binned SAH builder, on the hall")
    save(fig, folder, "bvh_builders", TIMING_NOTE + " Primary rays: one per pixel of the hall's camera; "
         "incoherent: random origins in the scene and random directions.")


def bvh_intersectors(folder):
    rows = read(folder, "bvh_intersectors")
    if not rows:
        return
    names = {"moller": "Moller-Trumbore", "watertight": "watertight"}
    labels = [names.get(r["intersector"], r["intersector"]) for r in rows]
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.3))
    med, err = spread(rows, "ns_per_test")
    axes[0].bar(labels, med, yerr=err, capsize=4, color=COLOURS[:len(rows)])
    for i, v in enumerate(med):
        axes[0].text(i, v, " %.1f ns" % v, ha="center", va="bottom", fontsize=8)
    axes[0].set_ylabel("time per ray-triangle test [ns]")
    axes[0].set_title("Time of one test (every ray of a bundle\nagainst every triangle of a patch)")
    x = range(len(rows))
    edge = [r["edge_misses"] for r in rows]
    vertex = [r["vertex_misses"] for r in rows]
    axes[1].bar([i - 0.2 for i in x], edge, 0.4, label="aimed at an edge (%d rays)" % rows[0]["edge_rays"])
    axes[1].bar([i + 0.2 for i in x], vertex, 0.4, label="aimed at a vertex (%d rays)" % rows[0]["vertex_rays"])
    for i in x:
        axes[1].text(i - 0.2, edge[i], "%d" % edge[i], ha="center", va="bottom", fontsize=8)
        axes[1].text(i + 0.2, vertex[i], "%d" % vertex[i], ha="center", va="bottom", fontsize=8)
    axes[1].set_xticks(list(x))
    axes[1].set_xticklabels(labels)
    axes[1].set_ylabel("rays that slip through (no hit) [count]")
    axes[1].set_title("Rays from inside a closed sphere\nthat find no triangle")
    axes[1].legend(fontsize=8)
    for j, (column, label) in enumerate((("t_error_median", "median"), ("t_error_p99", "99th percentile"),
                                         ("t_error_max", "largest"))):
        axes[2].bar([i + (j - 1) * 0.27 for i in x], [max(r[column], 1e-12) for r in rows], 0.27, label=label)
    axes[2].set_xticks(list(x))
    axes[2].set_xticklabels(labels)
    axes[2].set_yscale("log")
    axes[2].set_ylabel("|t - t in double| / t")
    axes[2].set_title("Relative error of the hit distance t\n(the same rays, hits only)")
    axes[2].legend(fontsize=8)
    for ax in axes:
        ax.grid(True, axis="y", which="both", alpha=0.3)
    hall = ", ".join("%s %.2f Mrays/s" % (names.get(r["intersector"], r["intersector"]), r["hall_primary_mrays"])
                     for r in rows)
    fig.suptitle("BVH: Moller-Trumbore against the watertight ray-triangle test (through the BVH on the hall: %s)" % hall)
    save(fig, folder, "bvh_intersectors", TIMING_NOTE)


def threads(folder):
    rows = read(folder, "threads")
    if not rows:
        return
    fig, (left, right) = plt.subplots(1, 2, figsize=(11, 4.3))
    n = [r["threads"] for r in rows]
    left.plot(n, [r["speedup"] for r in rows], "o-", label="measured")
    left.plot(n, n, ":", color="0.5", label="ideal (speed-up = threads)")
    hardware = os.cpu_count() or max(n)
    left.axvline(hardware, color="0.6", linestyle="--", linewidth=1)
    left.text(hardware, 1.0, " hardware threads", fontsize=8, color="0.3")
    left.set_xticks(n)
    right.set_xticks(n)
    left.set_xlabel("render threads")
    left.set_ylabel("speed-up over one thread [x]")
    left.set_title("Speed-up")
    left.legend(fontsize=8)
    left.grid(True, alpha=0.3)
    med, err = spread(rows, "render_ms")
    right.errorbar(n, med, yerr=err, fmt="o-", capsize=3)
    right.set_xlabel("render threads")
    right.set_ylabel("time per frame [ms]")
    right.set_title("Time per frame")
    right.set_ylim(bottom=0)
    right.grid(True, alpha=0.3)
    fig.suptitle("Threads: the renderer on the hall (Shaded: primary and shadow rays)")
    save(fig, folder, "threads", TIMING_NOTE + " A machine shared with other work gains less than its thread count.")


def extremes(folder):
    rows = read(folder, "extremes")
    if not rows:
        return
    bounded = [r for r in rows if r["test"] != "(reported only)"]
    fig, ax = plt.subplots(figsize=(12, 0.42 * len(bounded) + 1.6))
    floor = 1e-6
    ratios = []
    for r in bounded:
        if r["bound"] == 0:
            ratios.append(floor if r["error"] == 0 else float("inf"))
        else:
            ratios.append(max(r["error"] / r["bound"], floor))
    ys = range(len(bounded))
    colours = ["tab:green" if r["holds"] == "yes" else "tab:red" for r in bounded]
    shown = [min(v, 1e3) for v in ratios]
    ax.barh(list(ys), shown, color=colours, left=floor * 0.5)
    for y, r, v in zip(ys, bounded, ratios):
        text = "error 0 (bound 0)" if r["error"] == 0 and r["bound"] == 0 else "error %.2g, bound %.2g" % (r["error"], r["bound"])
        ax.text(min(v, 1e3) * 1.15, y, text, va="center", fontsize=7.5)
    ax.set_yticks(list(ys))
    ax.set_yticklabels([r["test"] for r in bounded], fontsize=8)
    ax.invert_yaxis()
    ax.set_xscale("log")
    ax.set_xlim(floor * 0.5, 1e4)
    ax.axvline(1.0, color="tab:red", linestyle="--", linewidth=1)
    ax.text(1.05, -0.7, "bound", color="tab:red", fontsize=8)
    ax.set_xlabel("measured error / the bound its test asserts (left of the dashed line: the test holds; "
                  "exact results drawn at 1e-6)")
    ax.set_title("Extremes: each named test's measured error against its bound (green: holds)")
    ax.grid(True, axis="x", which="both", alpha=0.3)
    save(fig, folder, "extremes", "Errors against double or long double references, or against testing every "
         "triangle; the reported-only cases are in report.md.")


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: plot_tradeoffs.py FOLDER")
    folder = sys.argv[1]
    for plot in (gauss_kernel_size, gauss_methods, gauss_accumulation, fourier, bvh_builders, bvh_intersectors,
                 threads, extremes):
        plot(folder)


if __name__ == "__main__":
    main()
