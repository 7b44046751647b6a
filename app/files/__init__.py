"""Every output, all or nothing: destinations checked before any work (paths.py), written staged and renamed into
place (staging.py), what dead runs left swept (leftovers.py), the process's own TMPDIR (temp.py). Imports sim/setup/."""
