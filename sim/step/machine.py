"""What `biyon bench --record` measured on this machine that scenes use (through plan.py): up to how many knots
the SIMD lanes of a frame run faster in one serial launch than shared by every core (the lanes' flow). Kept in the
user's cache folder, keyed by the CPU's model and count, so a copy carried to another machine is ignored there (its
scenes use the default)."""

import json
import os
import platform

# where nothing was recorded: the 2-core machine's crossing when it was set (between 32² and 64²); its bench now
# records 512 (docs/performance.md), and a machine's own `biyon bench --record` replaces this
DEFAULT_SERIAL_MAX_KNOTS = 2048


def path():
    cache = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return os.path.join(cache, "biyon", "machine.json")


def cpu_model():
    """The CPU's model name (the charts' captions say it too)."""
    name = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as fh:
            name = next((ln.split(":", 1)[1].strip() for ln in fh if ln.startswith("model name")), name)
    except OSError:
        pass
    return name


def key():
    """The CPU's model name and count, as this process sees them."""
    return f"{cpu_model()} × {os.cpu_count()}"


def measured():
    """The crossing `biyon bench --record` kept for this machine, or None."""
    try:
        with open(path()) as fh:
            saved = json.load(fh)
        if saved.get("key") == key() and int(saved["lanes_serial_max_knots"]) > 0:
            return int(saved["lanes_serial_max_knots"])
    except (OSError, ValueError, KeyError, TypeError, AttributeError):
        pass
    return None


def serial_max_knots():
    """The bench's crossing for this machine, or the default when it has not measured one here."""
    return measured() or DEFAULT_SERIAL_MAX_KNOTS


def record(knots, evidence):
    """Keep the crossing (written whole: a temporary file renamed over the old one)."""
    target = path()
    os.makedirs(os.path.dirname(target), exist_ok=True)
    tmp = f"{target}.{os.getpid()}.tmp"
    with open(tmp, "w") as fh:
        json.dump({"key": key(), "lanes_serial_max_knots": int(knots), "evidence": evidence}, fh, indent=1)
    os.replace(tmp, target)
    return target
