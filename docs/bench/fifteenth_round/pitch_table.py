"""The fifteenth round's pitch table (python pitch_table.py): the residual of P1 / P2 against the
steady swing alone, with the start's first mode fitted (noise), and against linear theory from
rest (theory.pitch_start_pressure), for G (h = 1.5 dx) and the default (1.4 dx)."""
import glob, json, os
HERE = os.path.dirname(os.path.abspath(__file__))
rows = {}
for path in sorted(glob.glob(os.path.join(HERE, "*_pitch*", "accuracy.json"))):
    for r in json.load(open(path))["rows"]:
        rows[(r["problem"], r["preset"], r["n_depth"])] = r
print("| problem | n | variant | worst amplitude error | worst mean | residual P1 / P2 | with the free mode fitted | **from rest** | wall |")
print("|---|---|---|---|---|---|---|---|---|")
for (problem, preset, n), r in sorted(rows.items(), key=lambda kv: (kv[0][0], kv[0][2], kv[0][1])):
    amp = max(abs(r["P1_amplitude_error"]), abs(r["P2_amplitude_error"]))
    mean = max(abs(r["P1_mean_error"]), abs(r["P2_mean_error"]))
    print("| %s | %d | %s | %.1f%% | %.2f%% | %.1f / %.1f%% | %.1f / %.1f%% | **%.1f / %.1f%%** | %.0f s |" % (
        problem, n, preset, 100 * amp, 100 * mean, 100 * r["P1_residual"], 100 * r["P2_residual"],
        100 * r["P1_noise"], 100 * r["P2_noise"], 100 * r["P1_residual_from_rest"], 100 * r["P2_residual_from_rest"],
        r["wall_time_s"]))
