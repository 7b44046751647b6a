"""`biyon doctor`: what works on this machine, and what to do about what does not, in a few lines.

Each line is `ok`, `--` (missing, and something else still works) or `!!` (the live window cannot open), the
thing, what was found, and what to do. Exit 0 when the live window can open here, 1 when it cannot. Probes that
could crash or hang (Taichi's start, a GGUI window) run in a child process with a timeout.
"""

import os
import platform
import shutil
import subprocess
import sys

PROBE_TIMEOUT = 60.0

# A 1-pixel headless GGUI window on the CPU backend: Vulkan works for Taichi's GGUI if this prints its pixel.
GGUI_PROBE = """
import os, sys
os.environ["ENABLE_TAICHI_HEADER_PRINT"] = "0"
import taichi as ti
ti.init(arch=ti.cpu, log_level=ti.ERROR, offline_cache=False)  # Taichi's default size would trim biyon's cache
w = ti.ui.Window("biyon doctor", (1, 1), show_window=False)
w.get_canvas().set_background_color((1.0, 0.0, 0.0))
print("GGUI-PIXEL", w.get_image_buffer_as_numpy()[0, 0, 0])
"""

TAICHI_PROBE = """
import os
os.environ["ENABLE_TAICHI_HEADER_PRINT"] = "0"
import taichi as ti
from sim.runtime import resolve_arch
print("TAICHI", ".".join(map(str, ti.__version__)), resolve_arch("auto"))
"""

INSTALL_HINT = {
    "linux": "pip install biyon's folder in a Python 3.10-3.13 venv (README: set-up)",
    "darwin": "python3 -m pip install -e . in a Python 3.10-3.13 venv (Apple silicon: taichi 1.7.4; Intel: 1.7.2)",
    "win32": "py -m pip install -e . in a Python 3.10-3.13 venv (Windows x64)",
}


def add_parser(sub):
    p = sub.add_parser(
        "doctor",
        help="say what works here (Python, Taichi, Vulkan/GGUI, display, sandbox, ffmpeg, a Japanese font) and what "
        "to do",
        description="Check this machine for biyon: Python, Taichi and the arch that auto picks, Vulkan and GGUI "
        "(a 1-pixel headless window), a display, the checker's sandbox (bubblewrap), ffmpeg (MP4) and a font that "
        "draws the window's verdict in Japanese. "
        "Exit 0 when the live window can open, 1 when it cannot.",
    )
    p.set_defaults(run=run)


def _child(code, timeout=PROBE_TIMEOUT):
    """(return code, output) of `code` in a fresh interpreter; (None, why) when it could not finish."""
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(filter(None, [root, os.environ.get("PYTHONPATH")])))
    try:
        r = subprocess.run(
            [sys.executable, "-c", code], capture_output=True, text=True, timeout=timeout, env=env, cwd=root
        )
    except subprocess.TimeoutExpired:
        return None, f"no answer within {timeout:g} s"
    return r.returncode, (r.stdout or "") + (r.stderr or "")


def _last_error(text):
    lines = [ln.strip() for ln in text.splitlines() if ln.strip() and not ln.startswith("[Taichi]")]
    errors = [ln for ln in lines if "Error" in ln or "error" in ln]
    return (errors or lines or ["no output"])[-1][:120]


def _wsl():
    try:
        with open("/proc/version") as fh:
            return "microsoft" in fh.read().lower()
    except OSError:
        return False


def check_python():
    v = sys.version_info
    ok = (3, 10) <= v[:2] < (3, 14)
    what = f"{platform.python_version()} ({platform.system()} {platform.machine()})"
    hint = "" if ok else "use Python 3.10 to 3.13 (Taichi has no wheel for this one)"
    return ("ok" if ok else "!!"), "python", what, hint


def check_taichi():
    code, text = _child(TAICHI_PROBE)
    found = next((ln.split() for ln in text.splitlines() if ln.startswith("TAICHI ")), None)
    if code == 0 and found:
        arch = {"cpu": "the CPU", "cuda": "CUDA"}.get(found[2], found[2])
        return "ok", "taichi", f"{found[1]}; --arch auto runs on {arch}", ""
    hint = INSTALL_HINT.get(sys.platform, "Taichi publishes wheels for Linux x86_64, Windows x64 and macOS")
    return "!!", "taichi", f"does not start: {_last_error(text)}", hint


def check_ggui():
    code, text = _child(GGUI_PROBE)
    if code == 0 and "GGUI-PIXEL" in text:
        return "ok", "vulkan+ggui", "a headless GGUI window opens (windows, render and screenshots work)", ""
    if sys.platform == "linux":
        hint = "sudo apt-get install mesa-vulkan-drivers libvulkan1 (software Vulkan), or a GPU driver with Vulkan"
        if _wsl():
            hint = "WSL2 has no GGUI (taichi#8055): run biyon on Windows itself; check and trace still work here"
    elif sys.platform == "win32":
        hint = "update the GPU driver (it brings Vulkan)"
    else:
        hint = "reinstall taichi (its wheel carries MoltenVK)"
    return "!!", "vulkan+ggui", f"no GGUI window: {_last_error(text)}", hint


def _x_answers(display):
    """Whether a local X server listens for DISPLAY (:N or unix:N); a remote one (host:N) is taken on trust."""
    import re
    import socket

    m = re.fullmatch(r"(unix)?:(\d+)(\.\d+)?", display)
    if not m:
        return True
    with socket.socket(socket.AF_UNIX, socket.SOCK_STREAM) as sock:
        sock.settimeout(2)
        try:
            sock.connect(f"/tmp/.X11-unix/X{m.group(2)}")
        except OSError:
            return False
    return True


def check_display():
    if sys.platform in ("darwin", "win32"):
        return "ok", "display", "the desktop", ""
    hint = (
        "the live window needs a screen: run in a desktop session, or start Xvfb :99 & and set DISPLAY=:99; "
        "meanwhile biyon render (and biyon demo) render headless"
    )
    x, wayland = os.environ.get("DISPLAY"), os.environ.get("WAYLAND_DISPLAY")
    if x:
        if _x_answers(x):
            return "ok", "display", f"DISPLAY={x}", ""
        return "!!", "display", f"DISPLAY={x}, but no X server answers there", hint
    if wayland:
        return "ok", "display", f"WAYLAND_DISPLAY={wayland}", ""
    return "!!", "display", "none (DISPLAY is not set)", hint


def check_sandbox():
    from exercises.checker.sandbox import sandbox_kind

    if sandbox_kind() == "bwrap":
        return "ok", "sandbox", "bubblewrap runs: the checker and the live window sandbox every file", ""
    if sys.platform == "linux" and shutil.which("bwrap"):
        why = "bwrap is installed but cannot start (user namespaces are off?)"
    else:
        why = "no bubblewrap" + ("" if sys.platform == "linux" else f" on {platform.system()}")
    hint = "a student's own file runs as a plain child process with the timeout; a class folder needs --no-sandbox"
    if sys.platform == "linux":
        hint = "sudo apt-get install bubblewrap; until then " + hint
    return "--", "sandbox", why, hint


def check_ffmpeg():
    try:
        import imageio_ffmpeg

        exe = imageio_ffmpeg.get_ffmpeg_exe()
        r = subprocess.run([exe, "-hide_banner", "-version"], capture_output=True, text=True, timeout=20)
        if r.returncode == 0:
            return "ok", "ffmpeg", f"{(r.stdout.split() or ['?', '?', '?'])[2]} (render --format mp4 works)", ""
        why = f"exits {r.returncode}"
    except Exception as exc:  # missing package, a binary that will not start
        why = f"{type(exc).__name__}: {str(exc)[:80]}"
    return "--", "ffmpeg", why, "pip install imageio-ffmpeg (MP4 needs it; GIF and PNG do not)"


def check_japanese():
    """A font with Japanese for the window's verdict (app/draw/text.py: Pillow, no Taichi)."""
    try:
        from .draw.text import ENV, japanese_font

        path, chosen = japanese_font(), os.environ.get(ENV, "").strip()
    except Exception as exc:  # Pillow missing or broken: the English box stays
        path, why = None, f"cannot look ({type(exc).__name__}: {str(exc)[:80]})"
    else:
        why = "no Japanese font: the window's verdict is in English"
        if chosen and chosen.lower() != "none":
            why = f"{ENV}={chosen} draws no Japanese: the window's verdict is in English"
    if path:
        return "ok", "japanese", f"the verdict window draws Japanese with {path} (Pillow)", ""
    hint = "install fonts-ipafont-gothic or fonts-noto-cjk" if sys.platform == "linux" else "install a Japanese font"
    return "--", "japanese", why, hint + " (or set BIYON_JA_FONT to a font file)"


def run(args):
    rows = [check_python()]
    rows.append(check_taichi())
    taichi_ok = rows[-1][0] == "ok"
    rows.append(check_ggui() if taichi_ok else ("!!", "vulkan+ggui", "not tried (Taichi does not start)", ""))
    rows += [check_display(), check_sandbox(), check_ffmpeg(), check_japanese()]
    for mark, name, what, hint in rows:
        print(f"{mark} {name:<12} {what}" + (f"; {hint}" if hint else ""))
    window = all(mark == "ok" for mark, name, *_ in rows if name in ("python", "taichi", "vulkan+ggui", "display"))
    if window:
        print("the live window can open here: biyon demo")
    else:
        print("the live window cannot open here (see the !! lines)")
    return 0 if window else 1
