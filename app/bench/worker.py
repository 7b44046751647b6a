"""`biyon bench`'s worker: one implementation of one workload in a child process of its own (app/bench/command.py starts
it). It compiles, calibrates a timed batch, then answers the parent: one batch per "run", its peak memory on
"done", each answer a JSON line on stdout."""

import dataclasses
import json
import os
import sys
import time

MIN_RUN_S = 0.25  # each timed batch lasts at least this long


def _calibrate(step, sync):
    """Calls per timed batch: enough for MIN_RUN_S (the first call, a warm-up, is not counted)."""
    step()
    sync()
    calls, took = 1, 0.0
    while took < MIN_RUN_S:
        calls *= 2
        start = time.perf_counter()
        for _ in range(calls):
            step()
        sync()
        took = time.perf_counter() - start
    return calls


def _serve(step, substeps_per_call, sync, compile_s, **ready):
    """Answer the parent: one timed batch per "run", peak memory on "done"."""
    import resource

    calls = _calibrate(step, sync)
    print(json.dumps(dict(ready, compile_s=compile_s)), flush=True)
    for command in sys.stdin:
        if command.strip() == "run":
            start = time.perf_counter()
            for _ in range(calls):
                step()
            sync()
            print(json.dumps(dict(rate=calls * substeps_per_call / (time.perf_counter() - start))), flush=True)
        else:
            break
    print(json.dumps(dict(peak_mem_mb=resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024)), flush=True)


def worker(impl, scene, n, arch, parent=None):
    """One implementation of one workload, in this (child) process: see _serve."""
    from ..args import die_with_parent

    die_with_parent(parent)
    from sim import build

    # substeps fixed, not auto: the meter's planning (its Lanczos basis, 300 MB at 512²) is not the physics
    settings = {"size": n, "precision": "f32", "arch": arch, "substeps": 100}
    cfg = build("8" if scene == "net" else "drape", settings=settings)
    if scene == "drape":  # every size keeps the 128² cloth's springs, so one time step is stable at all
        cfg = cfg.with_settings({"spacing": 1 / n, "k": 3e4 * 128, "c": 1e4 / 128})
    frame = 100  # substeps per 1/60 s frame, for every scene (the drape's auto count is 98)
    h = 1 / 60 / frame
    if impl == "numpy":
        from sim.twins.numpy_net import NumpyNet

        net = NumpyNet(cfg)
        _serve(lambda: net.step(h), 1, lambda: None, 0.0)
    elif impl.startswith("biyon"):
        import taichi as ti

        from sim.facade.scene import Scene
        from sim.step import plan as plans

        auto = plans.plan(cfg)  # biyon-serial and biyon-parallel: the same layout, one schedule each
        flow = plans.FLOW if auto.lanes else plans.PARALLEL
        schedule = {"biyon-serial": plans.SERIAL, "biyon-parallel": flow}.get(impl, auto.schedule)
        sc = Scene(cfg, dataclasses.replace(auto, schedule=schedule, reason=f"{impl}: {auto.reason}"))
        per_call = max(frame, min(1000, 20000 // (n * n)))  # at least a whole frame, as the window runs it
        sc.retune(dataclasses.replace(cfg, substeps=per_call, dt=h * per_call))
        compile_s = _compile_time(lambda: sc.advance(1), ti.sync)
        _serve(lambda: sc.advance(1), per_call, ti.sync, compile_s, plan=sc.plan.line())
    else:
        import taichi as ti

        substep = _taichi_example(arch, n)
        _serve(substep, 1, ti.sync, _compile_time(substep, ti.sync))


def _compile_time(step, sync):
    """The first call's time less the second's."""
    start = time.perf_counter()
    step()
    sync()
    first = time.perf_counter() - start
    start = time.perf_counter()
    step()
    sync()
    return max(0.0, first - (time.perf_counter() - start))


EXAMPLE_SIZE = {  # its module-level constants at n² knots: 128²'s time step and springs (stable at every n)
    "n = 128": "n = {n}",
    "dt = 4e-2 / n": "dt = 4e-2 / 128",
    "spring_Y = 3e4": "spring_Y = 3e4 * 128 / n",
    "dashpot_damping = 1e4": "dashpot_damping = 1e4 * n / 128",
}


def _taichi_example(arch, n=128):
    """Import Taichi's cloth example with its ti.init pointed at `arch` and its net n×n (its source's constants
    replaced, EXAMPLE_SIZE); return its substep() (GUI left out)."""
    import types

    import taichi as ti

    path = os.path.join(os.path.dirname(ti.__file__), "examples", "ggui_examples", "mass_spring_3d_ggui.py")
    with open(path) as fh:
        source = fh.read()
    for old, new in EXAMPLE_SIZE.items():
        if old not in source:
            raise RuntimeError(f"Taichi's cloth example has no {old!r} to resize (taichi {ti.__version__})")
        source = source.replace(old, new.format(n=n), 1)
    from sim.runtime import OFFLINE_CACHE_BYTES

    real_init = ti.init
    # it asks for Vulkan/CUDA; and at Taichi's default cache size its exit would trim the cache that biyon's
    # processes share (least recently used kernels out), so the next window compiles them again
    ti.init = lambda *a, **k: real_init(
        arch=getattr(ti, arch), log_level=ti.WARN, offline_cache_max_size_of_files=OFFLINE_CACHE_BYTES
    )
    try:
        example = types.ModuleType("taichi_cloth_example")
        example.__file__ = path
        sys.modules[example.__name__] = example  # Taichi reads a kernel's source back through its module
        exec(compile(source, path, "exec"), example.__dict__)  # module level: fields, offsets; main() not called
    finally:
        ti.init = real_init
    example.initialize_mass_points()
    return example.substep
