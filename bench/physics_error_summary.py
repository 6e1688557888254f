#!/usr/bin/python3
"""Summarises bench/physics_error_bench's CSV (bench/physics_error_vs_time.sh): the mean over the
held-out views of each point's seconds and relative RMSE, per renderer and setting; the
speed-up of the shipped presets over Cycles at equal error, read off Cycles' curve (log-log
interpolation between the two sample counts whose errors bracket lucent's); and each medium's
held-out error, and each view's (over the media). Writes the summary (text) and the plot's data (gnuplot, a block a renderer).
  physics_error_summary.py CSV SUMMARY DATA"""
import csv
import math
import statistics
import sys
from collections import defaultdict

CYCLES = "Cycles"
LUCENT = ("lucent bake kept", "lucent bake afresh")


def means(rows):
    """(renderer, setting) -> (mean seconds, mean relative error), in the CSV's order."""
    groups = defaultdict(list)
    for r in rows:
        groups[(r["renderer"], r["setting"])].append(r)
    return {key: (statistics.mean(float(r["seconds"]) for r in g), statistics.mean(float(r["relative"]) for r in g))
            for key, g in groups.items()}


def cycles_seconds_at(error, curve):
    """Cycles' seconds at `error` on its curve [(seconds, error)] by sample count; None outside it."""
    for (s0, e0), (s1, e1) in zip(curve, curve[1:]):
        if e0 >= error >= e1 and e0 > e1:
            t = math.log(e0 / error) / math.log(e0 / e1)
            return math.exp(math.log(s0) + t * (math.log(s1) - math.log(s0)))
    return None


def main():
    rows = list(csv.DictReader(open(sys.argv[1])))
    m = means(rows)
    curve = sorted((v for (renderer, _), v in m.items() if renderer == CYCLES), key=lambda p: p[0])
    views = len({(r["medium"], r["view"]) for r in rows})
    lines = [f"Means over {views} held-out views ({len({r['medium'] for r in rows})} media): seconds a view, relative RMSE "
             "against Cycles at 512 samples.", "", f"{'renderer':<22} {'setting':<18} {'seconds':>9} {'error':>8}"]
    for (renderer, setting), (seconds, error) in m.items():
        lines.append(f"{renderer:<22} {setting:<18} {seconds:>9.4f} {100 * error:>7.1f}%")
    lines.append("")
    for renderer in LUCENT:
        seconds, error = m[(renderer, "preset")]
        at = cycles_seconds_at(error, curve)
        if at is None:
            best = min(curve, key=lambda p: p[1])
            said = (f"below Cycles' lowest error ({100 * best[1]:.1f} % in {best[0]:.1f} s): at least {best[0] / seconds:.0f}x"
                    if error < best[1] else "above Cycles at 1 sample: no speed-up to read")
        else:
            said = f"Cycles reaches it in {at:.2f} s: {at / seconds:.0f}x"
        lines.append(f"Speed-up at equal error, {renderer}: the presets' {100 * error:.1f} % in {seconds:.4f} s; {said}")
    for by in ("medium", "view"):
        lines += ["", f"{by:<10} {'preset':>8} {'Cycles 16':>10} {'Cycles 64':>10}   (means over the {by}'s held-out views)"]
        for key in dict.fromkeys(r[by] for r in rows):
            def error_of(renderer, setting):
                return statistics.mean(float(r["relative"]) for r in rows
                                       if r[by] == key and r["renderer"] == renderer and r["setting"] == setting)
            lines.append(f"{key:<10} {100 * error_of(LUCENT[0], 'preset'):>7.1f}% {100 * error_of(CYCLES, '16 spp'):>9.1f}% "
                         f"{100 * error_of(CYCLES, '64 spp'):>9.1f}%")
    open(sys.argv[2], "w").write("\n".join(lines) + "\n")
    with open(sys.argv[3], "w") as data:
        for renderer in (CYCLES,) + LUCENT:
            data.write(f'"{renderer}" "seconds" "error" "label"\n')
            for (r, setting), (seconds, error) in m.items():
                if r == renderer:
                    data.write(f'"{setting}" {seconds} {error} "{setting}"\n')
            data.write("\n\n")


main()
