"""The bench's scaling chart (media/bench.png) and the serial/parallel crossing of the drape's SIMD lanes."""

from ..files.staging import atomic_path

STYLE = {  # impl: (label, colour, marker)
    "biyon-serial": ("biyon, lanes, one serial launch a frame", "tab:red", "o"),
    "biyon-parallel": ("biyon, lanes, one launch a frame on every core", "tab:orange", "s"),
    "taichi-example": ("Taichi's cloth example", "tab:blue", "^"),
    "numpy": ("NumPy step", "tab:green", "v"),
}


def _drape(rows, impl):
    return {r["n"]: r for r in rows if r["scene"] == "drape" and r["impl"] == impl and not r.get("error")}


def crossing(rows):
    """Where parallel lanes start to beat serial ones, from the drape's rows on the CPU (None: too few sizes)."""
    cpu = [r for r in rows if r["arch"] == "cpu"]
    serial, parallel = _drape(cpu, "biyon-serial"), _drape(cpu, "biyon-parallel")
    sizes = sorted(set(serial) & set(parallel))
    if len(sizes) < 2:
        return None
    faster = [n for n in sizes if parallel[n]["substeps_per_s"] > serial[n]["substeps_per_s"]]
    first = next((n for n in sizes if n in faster and all(m in faster for m in sizes if m >= n)), None)
    from sim.step import machine

    if first is None:  # the crossing lies above: at least the largest size, and no lower than before
        knots = max(sizes[-1] ** 2, machine.serial_max_knots())
        says = f"serial lanes were faster at every size measured, up to {sizes[-1]}² (threshold {knots:,} knots)"
    elif first == sizes[0]:  # ... below: at most half the smallest, and no higher than before
        knots = min(first * first // 2, machine.serial_max_knots())
        says = f"parallel lanes were faster at every size measured, from {first}² (threshold {knots:,} knots)"
    else:
        below = sizes[sizes.index(first) - 1]
        knots = below * first  # the geometric mean of the two sizes' knot counts
        says = f"parallel lanes overtake serial ones between {below}² and {first}² (threshold {knots:,} knots)"
    ratios = {n: parallel[n]["substeps_per_s"] / serial[n]["substeps_per_s"] for n in sizes}
    return {"lanes_serial_max_knots": knots, "says": says, "parallel_over_serial": ratios}


def plot(rows, path):
    """Knot-substeps per second and peak memory of the drape against its size, log–log; False if no rows."""
    drape = [r for r in rows if r["scene"] == "drape" and r["arch"] == "cpu" and not r.get("error")]
    if len({r["n"] for r in drape}) < 2:
        return False
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from ..chart import machine

    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7.5, 8.5), sharex=True)
    fig.suptitle(
        "The drape's physics (f32), n² knots at the 128² cloth's springs and time step\n"
        + machine().replace(", f64", ", f32"),
        fontsize=10,
    )
    for impl, (label, colour, marker) in STYLE.items():
        mine = sorted(_drape(drape, impl).values(), key=lambda r: r["n"])
        if not mine:
            continue
        knots = [r["n"] ** 2 for r in mine]
        top.loglog(knots, [r["knot_substeps_per_s"] for r in mine], marker=marker, color=colour, label=label)
        bottom.loglog(knots, [r["peak_mem_mb"] for r in mine], marker=marker, color=colour, label=label)
    cross = crossing(rows)
    if cross:
        for ax in (top, bottom):
            ax.axvline(cross["lanes_serial_max_knots"], color="0.6", linestyle=":", linewidth=1)
        top.annotate(
            "serial | parallel",
            (cross["lanes_serial_max_knots"], top.get_ylim()[0]),
            fontsize=8,
            ha="center",
            va="bottom",
            color="0.4",
        )
    top.set_ylabel("knot-substeps per second (flat: linear cost)")
    bottom.set_ylabel("peak memory of the process (MB)")
    bottom.set_xlabel("knots (n²)")
    sizes = sorted({r["n"] for r in drape})
    bottom.set_xticks([n * n for n in sizes], [f"{n}²" for n in sizes])
    bottom.minorticks_off()
    top.legend(fontsize=8)
    for ax in (top, bottom):
        ax.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=110, format="png")
    plt.close(fig)
    return True
