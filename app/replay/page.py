"""The replay page: one self-contained HTML file (no network reference: the style, the replayer and the data are
inline) that plays one run, or two side by side (--compare), beside their energies on one chart."""

import html
import json

from .pack import MAX_FPS, MAX_SIDE, pack, stride_of

COLOURS = ("#d9480f", "#1971c2")  # the first run's, the second's (the live window's duel colours' spirit)


def runs_of(facts, traces):
    """[(label, trace arrays)] as the page's packed runs, each in its colour."""
    return [pack(facts, data, label, COLOURS[i % len(COLOURS)]) for i, (label, data) in enumerate(traces)]


def render(facts, traces):
    """The page's HTML for the scene `facts` (pack.scene_facts) and its runs `traces`: [(label, arrays)]."""
    from .script import CSS, PLAYER, REPLAYER

    runs = runs_of(facts, traces)
    stride = stride_of(facts["dt"])
    esc = html.escape
    title = f"Task {facts['task']}: {facts['title']}"
    labels = " against ".join(r["label"] for r in runs)
    size = (480, 400) if len(runs) == 1 else (400, 360)
    views = "".join(
        f"<div class=run><span class=name style='color:{r['colour']}'>{esc(r['label'])}</span>"
        f"<canvas id=view{i} class=motion width={size[0]} height={size[1]}></canvas></div>"
        for i, r in enumerate(runs)
    )
    kept = max(r["frames"] for r in runs)  # a duel's run that diverged ends early
    seconds = (kept - 1) * stride * facts["dt"]
    thinned = ""
    if facts["grid"] and len(runs[0]["knots"]) < facts["grid"][0] * facts["grid"][1]:
        thinned = f", the net thinned to {MAX_SIDE} knots a side"
    meta = (
        f"{labels}; {seconds:.3g} s simulated, dt = {facts['dt']:.6g} s, {kept} frames kept "
        f"(at most {MAX_FPS} a second){thinned}. Positions are stored as 16-bit integers inside each run's box: "
        "within 1/131068 of the box's side of the trace. " + ("Drag a view to turn it." if facts["dim"] == 3 else "")
    )
    data = {"task": facts["task"], "dt": facts["dt"], "stride": stride, "sphere": facts["sphere"], "runs": runs}
    payload = json.dumps(data, separators=(",", ":")).replace("</", "<\\/")
    controls = (
        "<div class=controls><button id=play>play</button><input id=time type=range min=0 max=0 step=1 value=0>"
        "<label>speed <select id=speed><option value=0.25>¼×</option><option value=0.5>½×</option>"
        "<option value=1 selected>1×</option><option value=2>2×</option></select></label>"
        "<label><input id=stretch type=checkbox> springs coloured by stretch</label><span id=counter></span></div>"
    )
    return (
        f"<!doctype html><html lang=en class=biyon-replay><head><meta charset=utf-8><title>{esc(title)}</title>"
        f"<meta name=viewport content='width=device-width'><style>{CSS}</style></head><body>"
        f"<h1>{esc(title)}</h1><p class=meta>{esc(meta)}</p>{controls}"
        f"<div class=stage>{views}<canvas id=energy width=420 height=260></canvas></div>"
        f"<script>const REPLAY={payload};</script><script>{REPLAYER}</script><script>{PLAYER}</script></body></html>"
    )


def index(pages):
    """The index page of a render --all: [(task, file name)] as links, each with the task's title."""
    from sim.setup.presets import TASK_TITLES

    from .script import CSS

    esc = html.escape
    items = "".join(
        f"<li><a href='{esc(name)}'>Task {esc(str(task))}: {esc(TASK_TITLES.get(str(task), ''))}</a></li>"
        for task, name in pages
    )
    return (
        "<!doctype html><html lang=en class=biyon-replay><head><meta charset=utf-8><title>biyon: the replays</title>"
        f"<style>{CSS}</style></head><body><h1>The handout's tasks, replayed</h1><p class=meta>Each page plays "
        f"in any browser, with no network: play, the time slider, drag to turn a net.</p><ul>{items}</ul></body></html>"
    )
