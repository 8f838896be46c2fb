import collections, glob, json, os
"""The eleventh round's tables from the JSON files beside this script (python table.py)."""
HERE = os.path.dirname(os.path.abspath(__file__))
# another round's script may hand in its own variants (name: path prefix, absolute or from here)
variants = globals().get("VARIANTS") or {"A: cubic, h 1.3 dx, lattice start (before)": "A_", "B: cubic, compressed start": "B_",
            "C: Wendland, h 1.3 dx, compressed start": "C_", "D: Wendland, h 1.5 dx, compressed start (the new default)": "D_"}
# D_zfinal_*: the D rows rerun on the final code, whose wave gauges measure from the compressed level
rows = collections.defaultdict(dict)
for v, prefix in variants.items():
    for path in sorted(glob.glob(os.path.join(HERE, prefix + "*.json"))):
        for r in json.load(open(path))["rows"]:
            if r["problem"] != "wave_decay":
                rows[(r["problem"], r["n_depth"])][v] = r   # a later file (a rerun) replaces an earlier one
def fmt(p, r):
    t = " (%.0f s)" % r["wall_time_s"]
    if p == "still_water": return "%.2f%%, %.2f%%, %.1e" % (100*r["error"], 100*r["noise"], r["max_speed"]) + t
    if p == "free_mode": return "%+.2f%%, %.1e" % (100*r["period_error"], r["nu_num"]) + t
    if p == "free_mode_long": return "%+.2f%%, %.1e, kept %.0e, net %.3f dx" % (100*r["period_error"], r["nu_num"], r["wave_energy_kept"], r["centre_drift_net_dx"]) + t
    if p == "surge_offres": return "%.3f" % r["error"] + t
    if p == "surge_t13": return "%.3f, net %+.3f dx, p99 %.1f%%" % (r["error"], r["centre_drift_net_dx"], 100*r["consistency_p99"]) + t
    if p.startswith("pitch"):
        amp = max(abs(r["P1_amplitude_error"]), abs(r["P2_amplitude_error"])); mean = max(abs(r["P1_mean_error"]), abs(r["P2_mean_error"]))
        return "%.1f%%, %.2f%%, %.1f / %.1f%%" % (100*amp, 100*mean, 100*r["P1_residual"], 100*r["P2_residual"]) + t
    return "?"
head = {"still_water": "still water 10 s: bottom p error, noise, vmax / sqrt(g h)", "free_mode": "free mode 4 periods: period error, nu_num",
        "free_mode_long": "free mode 50 periods", "surge_offres": "off-resonance surge: RMS / peak against linear", "surge_t13": "surge_t13 10 s: RMS against linear, centre net of waves, consistency p99",
        "pitch_4deg": "pitch 4 deg: worst amplitude error, worst mean, residual P1 / P2", "pitch_8deg": "pitch 8 deg: the same"}
names = list(variants)
for p in head:
    print("\n| %s, n | %s |" % (head[p], " | ".join(names)))
    print("|---|" + "---|" * len(names))
    for (pp, n) in sorted(k for k in rows if k[0] == p):
        print("| %d | %s |" % (n, " | ".join(fmt(p, rows[(pp, n)][v]) if v in rows[(pp, n)] else "" for v in names)))
