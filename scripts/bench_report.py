#!/usr/bin/env python3
"""The performance tables of docs/benchmarks.md, generated from build/bench.json (scripts/bench).

usage: bench_report.py BENCH_JSON [--docs FILE]

Prints the tables (Markdown); with --docs FILE (--readme FILE is the same option, kept for old
callers) replaces the text between the markers <!-- BEGIN bench_report --> and
<!-- END bench_report --> of FILE (scripts/bench passes docs/benchmarks.md). Each performance
target is checked against the records and marked met / not met, so the documentation cannot claim
what the benchmark did not show.
"""
import json
import sys

BEGIN, END = "<!-- BEGIN bench_report -->", "<!-- END bench_report -->"
ENERGIES = ["Covariance", "CovarianceMax", "Combinatorial", "CombinatorialMax",
            "IntrinsicCovariance", "IntrinsicMaxWidth"]


def verdict(ok):
    return "**met**" if ok else "**not met**"


def by(records, **keys):
    return [r for r in records if all(r.get(k) == v for k, v in keys.items())]


def report(records):
    lines = []
    energy = by(records, benchmark="energy_gradient")
    sizes = sorted({r["vertices"] for r in energy})
    largest = sizes[-1] if sizes else 0
    reference_size = min(sizes, key=lambda n: abs(n - 10_000)) if sizes else 0

    def ns(name, vertices, threads):
        hits = by(energy, energy=name, vertices=vertices, threads=threads)
        return 1e9 * hits[0]["seconds_per_eval"] / vertices if hits else None

    shown = [n for n in sizes if n in (2562, 10242, 163842, 655362, 2621442)] or sizes
    lines.append("Energy and gradient, one evaluation, nanoseconds per vertex (median of repeated "
                 "runs, perturbed icospheres):")
    lines.append("")
    lines.append("| `EnergyType` | " + " | ".join("1 thread, %s v." % format(n, ",") for n in shown)
                 + " | 2 threads, %s v. | speed-up 1 → 2 threads | %s v. / %s v. (1 thread) |"
                 % (format(largest, ","), format(largest, ","), format(reference_size, ",")))
    lines.append("|---" * (len(shown) + 4) + "|")
    for name in ENERGIES:
        one = [ns(name, n, 1) for n in shown]
        if all(v is None for v in one):
            continue
        two_large, one_large, one_ref = ns(name, largest, 2), ns(name, largest, 1), ns(name, reference_size, 1)
        cells = ["%.0f" % v if v is not None else "–" for v in one]
        cells.append("%.0f" % two_large if two_large else "–")
        cells.append("%.2f×" % (one_large / two_large) if one_large and two_large else "–")
        cells.append("%.2f" % (one_large / one_ref) if one_large and one_ref else "–")
        lines.append("| `%s` | %s |" % (name, " | ".join(cells)))
    lines.append("")

    targets = []
    cov_large, cov_ref, cov_two = ns("Covariance", largest, 1), ns("Covariance", reference_size, 1), ns("Covariance", largest, 2)
    if cov_large:
        targets.append(("Covariance ≤ 1 µs per vertex on one thread at %s vertices" % format(largest, ","),
                        "%.0f ns" % cov_large, largest >= 1_000_000 and cov_large <= 1000))
        targets.append(("time per vertex at 10⁶ within 1.5× of 10⁴ (linear scaling)",
                        "%.2f×" % (cov_large / cov_ref), cov_large / cov_ref <= 1.5))
    if cov_large and cov_two:
        targets.append(("≥ 1.6× faster on 2 threads than on 1 (Covariance, %s v.)" % format(largest, ","),
                        "%.2f×" % (cov_large / cov_two), cov_large / cov_two >= 1.6))
    ratios = [ns(n, largest, 1) / cov_large for n in ENERGIES[1:] if cov_large and ns(n, largest, 1)]
    if ratios:
        targets.append(("every other energy within 10× of Covariance", "at most %.1f×" % max(ratios),
                        max(ratios) <= 10))

    flows = [r for r in by(records, benchmark="flow") if "initial_covariance_energy" in r]
    bunny = {r["threads"]: r for r in flows
             if r.get("mesh") == "bunny" and r.get("subdivision_levels") == 0}
    if flows:
        lines.append("Flow, default options (L-BFGS, remeshing, `MaximumDisplacement` 0.02, at most "
                     "200 iterations per level, a level after the first ending when its energy "
                     "stalls; CLI; median of 5 runs), with `Examples/flow_metrics.py` (flat: interior vertices with "
                     "|Ω| < 1e-3 rad; distance to the input surface, % of its diagonal):")
        lines.append("")
        lines.append("| mesh | `SubdivisionLevels` | vertices | threads | seconds | evaluations / iteration "
                     "| Σλ before → after | flat share | max / mean distance | smallest angle |")
        lines.append("|---|---|---|---|---|---|---|---|---|---|")
        for r in flows:
            drop = r["initial_covariance_energy"] / r["covariance_energy"] if r["covariance_energy"] > 0 else float("inf")
            lines.append("| %s | %d | %s | %d | %.3g | %s | %.4g → %.4g (%.1f×) | %s | %s | %s |" % (
                r["mesh"], r["subdivision_levels"], format(r["vertices"], ","), r["threads"], r["seconds"],
                "%.2f" % r["evaluations_per_iteration"] if "evaluations_per_iteration" in r else "–",
                r["initial_covariance_energy"], r["covariance_energy"], drop,
                "%.1f %%" % (100 * r["flat_fraction"]) if "flat_fraction" in r else "–",
                "%.2f / %.2f %%" % (r["max_distance_pct"], r["mean_distance_pct"]) if "max_distance_pct" in r else "–",
                "%.2f°" % r["min_angle_deg"] if "min_angle_deg" in r else "–"))
        lines.append("")
    cuts = {r["mesh"]: r for r in by(records, benchmark="cut")}
    flats = {r["mesh"]: r for r in by(records, benchmark="flatten") if "seconds_per_100k_triangles" not in r}
    if cuts or flats:
        lines.append("Seam Cut and Flatten after the default flow (`SubdivisionLevels` 2), default "
                     "options, 2 threads, medians of 3 runs:")
        lines.append("")
        lines.append("| mesh | cut: punctures / pieces / seam length / seconds | flatten: pieces / glued "
                     "crack edges / flipped / mean, max \\|log σ\\| / max QC / overlapping / seconds |")
        lines.append("|---|---|---|")
        for mesh in cuts:
            c, f = cuts[mesh], flats.get(mesh)
            lines.append("| %s | %d / %d / %.3g / %.3g | %s |" % (
                mesh, c["punctures"], c["pieces"], c["seam_length"], c["seconds"],
                "%d / %d / %d / %.4f, %.3f / %.3g / %d / %.3g" % (
                    f["pieces"], f["glued_crack_edges"], f["flipped_triangles"],
                    f["mean_abs_log_conformal_factor"], f["max_abs_log_conformal_factor"],
                    f["max_quasi_conformal_distortion"], f["overlapping_pieces"], f["seconds"]) if f else "–"))
        lines.append("")
    patterns = by(records, benchmark="pattern")
    if patterns:
        lines.append("The cutting pattern after the default flow, cut and flatten (`developability "
                     "metrics` of the flattened mesh against the input):")
        lines.append("")
        lines.append("| mesh | pieces | seam length | pieces < 1 % of the largest | folds inside pieces "
                     "| mean / max \\|log σ\\| | max distance / symmetric (% of the diagonal) |")
        lines.append("|---|---|---|---|---|---|---|")
        for r in patterns:
            lines.append("| %s | %d | %.3g | %d | %d | %.4f / %.3f | %.2f / %.2f |" % (
                r["mesh"], r["pieces"], r["seam_length"], r["tiny_pieces"], r["folds_inside_pieces"],
                r["mean_abs_log_conformal_factor"], r["max_abs_log_conformal_factor"],
                r["max_distance_pct"], r["max_distance_sym_pct"]))
        lines.append("")
        # The pattern before the seam curves, distortion slits, piece merging and fold cut (the
        # cut through the punctures alone at an angle defect threshold of 0.05 rad, no slits):
        # pieces, seam length, mean |log σ|, measured on the same flow.
        baseline = {"bunny": (42, 22.3, 0.0213), "spot_low_resolution": (57, 29.6, 0.0061),
                    "fish_low_resolution": (11, 16.3, 0.0270), "hand_lowres": (19, 5.52, 0.0192),
                    "torus": (1, 6.00, 0.299)}
        for r in patterns:
            if r["mesh"] in baseline:
                pieces, seam, mean = baseline[r["mesh"]]
                targets.append(("%s pattern: pieces ≤ %d and seam length ≤ %.3g (before), mean "
                                "\\|log σ\\| ≤ %.4f" % (r["mesh"], pieces, seam, mean),
                                "%d, %.3g, %.4f" % (r["pieces"], r["seam_length"],
                                                    r["mean_abs_log_conformal_factor"]),
                                r["pieces"] <= pieces and r["seam_length"] <= seam and
                                r["mean_abs_log_conformal_factor"] <= mean))
            targets.append(("%s pattern: mean \\|log σ\\| ≤ 0.005, max ≤ 0.05" % r["mesh"],
                            "%.4f, %.3f" % (r["mean_abs_log_conformal_factor"], r["max_abs_log_conformal_factor"]),
                            r["mean_abs_log_conformal_factor"] <= 0.005 and r["max_abs_log_conformal_factor"] <= 0.05))
            targets.append(("%s pattern: no piece under 1 %% of the largest" % r["mesh"],
                            "%d" % r["tiny_pieces"], r["tiny_pieces"] == 0))
            targets.append(("%s pattern: no fold inside a piece" % r["mesh"],
                            "%d" % r["folds_inside_pieces"], r["folds_inside_pieces"] == 0))
            targets.append(("%s: symmetric distance ≤ 2.5 %% of the diagonal" % r["mesh"],
                            "%.2f %%" % r["max_distance_sym_pct"], r["max_distance_sym_pct"] <= 2.5))
    default_bunny = [r for r in by(records, benchmark="flow", mesh="bunny", subdivision_levels=2)
                     if r.get("threads") == 2 and "flat_fraction" in r]
    for r in default_bunny:
        targets.append(("bunny default flow (`SubdivisionLevels` 2, 2 threads): ≥ 90 % flat and max "
                        "distance ≤ 2 % of the diagonal in ≤ 3 s",
                        "%.1f %% flat, %.2f %%, %.2f s" % (100 * r["flat_fraction"], r["max_distance_pct"],
                                                        r["seconds"]),
                        r["flat_fraction"] >= 0.9 and r["max_distance_pct"] <= 2.0 and r["seconds"] <= 3.0))
    if 1 in bunny:
        targets.append(("bunny flow, 200 iterations, one thread ≤ 0.7 s (aim 0.35 s)",
                        "%.3f s" % bunny[1]["seconds"], bunny[1]["seconds"] <= 0.7))
        if "evaluations_per_iteration" in bunny[1]:
            targets.append(("≤ 1.5 evaluations per iteration (bunny)",
                            "%.2f" % bunny[1]["evaluations_per_iteration"],
                            bunny[1]["evaluations_per_iteration"] <= 1.5))

    # The peers were measured side by side with this project's build of that time (the bunny, one
    # thread, 5 alternating rounds, medians): the authors' 2018 code (Covariance, their L-BFGS,
    # 200 iterations) 5.49 s for 527 evaluations, 10.4 ms each, against this project's 5.3 ms (a
    # lead of 2.0×); a VCG-based re-implementation of CombinatorialMax 2.7 ms per evaluation
    # against this project's gradient descent 2.5 ms (1.1×). That build (commit 923c5aa), timed
    # beside the current one on the bench machine (medians of 7): 2.12 ms per evaluation for
    # Covariance (0.472 s for its 200 iterations) and 0.721 ms for CombinatorialMax. A lead is that
    # run's lead times the speed-up since, and the authors' 200 iterations are 5.49 s × 0.472 /
    # 1.18 = 2.20 s on the bench machine.
    peers = {"Covariance": ("the authors' code", 2.0, 2.12, 5.0),
             "CombinatorialMax": ("the VCG re-implementation", 1.1, 0.721, 3.0)}
    for r in by(records, benchmark="flow_per_evaluation", mesh="bunny"):
        if r["energy"] not in peers:
            continue
        peer, lead_then, ms_then, wanted = peers[r["energy"]]
        lead = lead_then * ms_then / r["ms_per_evaluation"]
        targets.append(("%s per evaluation (bunny, %s, one thread) ≥ %.0f× cheaper than %s"
                        % (r["energy"], r["optimizer"], wanted, peer),
                        "%.2f× (%.2f ms; %.2f ms in the build of the side-by-side run)"
                        % (lead, r["ms_per_evaluation"], ms_then), lead >= wanted))
    authors_seconds = 5.49 * 0.472 / 1.18
    for r in by(records, benchmark="time_to_energy", mesh="bunny"):
        seconds = r.get("seconds")
        targets.append(("bunny: time to Σλ ≤ %.2f (the authors' 200-iteration energy) ≤ 1/20 of their "
                        "200 iterations (%.2f s here)" % (r["target_energy"], authors_seconds),
                        "%.3f s, %d iterations (1/%.1f)" % (seconds, r["iterations"], authors_seconds / seconds)
                        if seconds else "not reached in 400 iterations",
                        seconds is not None and seconds <= authors_seconds / 20))

    memory = [r for r in by(records, benchmark="flow") if "peak_rss_bytes_per_vertex" in r]
    pipelines = by(records, benchmark="pipeline")
    if pipelines or memory:
        lines.append("Whole pipeline and memory (2 threads; peak resident set of the CLI process):")
        lines.append("")
        lines.append("| run | vertices | seconds | peak memory | per vertex |")
        lines.append("|---|---|---|---|---|")
        for r in pipelines:
            stages = ", ".join("%s %.1f s" % (k, v) for k, v in r.get("stage_seconds", {}).items()
                               if v is not None)
            lines.append("| `developability pipeline` %s, `SubdivisionLevels` %d (%s) | %s | %.1f | %.0f MB | %.0f B |" % (
                r["mesh"], r["subdivision_levels"], stages, format(r["vertices"], ","), r["seconds"],
                r["peak_rss_bytes"] / 2**20, r["peak_rss_bytes_per_vertex"]))
        for r in memory:
            lines.append("| flow, %s, %d iterations | %s | %.1f | %.0f MB | %.0f B |" % (
                r["mesh"], r["iterations"], format(r["vertices"], ","), r["seconds"],
                r["peak_rss_bytes"] / 2**20, r["peak_rss_bytes_per_vertex"]))
        lines.append("")
    for r in memory:
        if r["vertices"] >= 1_000_000:
            targets.append(("flow peak memory ≤ 1 KB per vertex at 10⁶ vertices",
                            "%.0f B at %s v." % (r["peak_rss_bytes_per_vertex"], format(r["vertices"], ",")),
                            r["peak_rss_bytes_per_vertex"] <= 1024))

    threads = {(r["load"], r["threads"]): r for r in by(records, benchmark="threads")}
    if threads:
        lines.append("Threads beside a busy process (bunny flow, `SubdivisionLevels` 1; medians of 5 runs; the threads wait passively):")
        lines.append("")
        lines.append("| other load | threads | wall seconds | CPU seconds |")
        lines.append("|---|---|---|---|")
        for (load, count), r in sorted(threads.items()):
            lines.append("| %s | %d | %.2f | %.2f |" % ("one busy process" if load == "busy" else "none",
                                                      count, r["seconds"], r["cpu_seconds"]))
        lines.append("")
        if ("busy", 1) in threads and ("busy", 2) in threads:
            one, two = threads[("busy", 1)], threads[("busy", 2)]
            targets.append(("beside a busy process, 2 threads no slower than 1 (within 2 % noise)", "%.2f s vs %.2f s" % (
                two["seconds"], one["seconds"]), two["seconds"] <= one["seconds"] * 1.02))
            targets.append(("beside a busy process, CPU time on 2 threads ≤ 1.2× that on 1", "%.2f×" % (
                two["cpu_seconds"] / one["cpu_seconds"]), two["cpu_seconds"] <= 1.2 * one["cpu_seconds"]))
        if ("none", 1) in threads and ("none", 2) in threads:
            speedup = threads[("none", 1)]["seconds"] / threads[("none", 2)]["seconds"]
            targets.append(("unloaded, flow speed-up 1 → 2 threads ≥ 1.7×", "%.2f×" % speedup, speedup >= 1.7))

    scaling = sorted(by(records, benchmark="pipeline_scaling"), key=lambda r: r["vertices"])
    if scaling:
        names = ["flow", "cut", "flatten", "pattern", "metrics"]
        lines.append("Pipeline scaling (`developability pipeline --subdivision-levels 0 --maximum-iterations 20`, the boat subdivided; 2 threads): microseconds per vertex of each stage (flow: per iteration), peak memory per vertex:")
        lines.append("")
        lines.append("| mesh | vertices | " + " | ".join(names) + " | whole pipeline | peak memory per vertex |")
        lines.append("|---|---|" + "---|" * len(names) + "---|---|")
        for r in scaling:
            per = r["stage_seconds_per_vertex"]
            lines.append("| %s | %s | %s | %.0f s | %.0f B |" % (r["mesh"], format(r["vertices"], ","),
                " | ".join("%.2f" % (1e6 * per[n]) if n in per else "—" for n in names), r["seconds"],
                r["peak_rss_bytes_per_vertex"]))
        lines.append("")
        small, big = scaling[0], scaling[-1]
        if big["vertices"] >= 900_000 and small["vertices"] <= 30_000:
            for n in names:
                if n in small["stage_seconds_per_vertex"] and n in big["stage_seconds_per_vertex"]:
                    ratio = big["stage_seconds_per_vertex"][n] / small["stage_seconds_per_vertex"][n]
                    targets.append(("%s: time per vertex at %s v. within 2× of %s v." % (
                        n, format(big["vertices"], ","), format(small["vertices"], ",")),
                        "%.2f×" % ratio, ratio <= 2.0))
            targets.append(("whole pipeline peak memory ≤ 2 KB per vertex at %s v." % format(big["vertices"], ","),
                            "%.0f B" % big["peak_rss_bytes_per_vertex"], big["peak_rss_bytes_per_vertex"] <= 2048))

    large = [r for r in by(records, benchmark="flatten") if "seconds_per_100k_triangles" in r]
    if large:
        lines.append("Flatten of one large piece (boundary first flattening alone, `--distortion-tolerance 0`; 2 threads, median of 3 runs):")
        lines.append("")
        lines.append("| triangles | seconds | seconds per 100k triangles |")
        lines.append("|---|---|---|")
        for r in large:
            lines.append("| %s | %.2f | %.2f |" % (format(r["triangles"], ","), r["seconds"],
                                                  r["seconds_per_100k_triangles"]))
        lines.append("")
        biggest = max(large, key=lambda r: r["triangles"])
        targets.append(("Flatten ≤ 1 s per 100k faces (largest piece, %s triangles)" % format(biggest["triangles"], ","),
                        "%.2f s" % biggest["seconds_per_100k_triangles"],
                        biggest["seconds_per_100k_triangles"] <= 1.0))

    if targets:
        lines.append("Targets, checked on these records:")
        lines.append("")
        lines.append("| target | measured | |")
        lines.append("|---|---|---|")
        for text, value, ok in targets:
            lines.append("| %s | %s | %s |" % (text, value, verdict(ok)))
        lines.append("")
    return "\n".join(lines)


def main():
    args = sys.argv[1:]
    if len(args) not in (1, 3) or (len(args) == 3 and args[1] not in ("--docs", "--readme")):
        sys.exit(__doc__)
    source = args[0]
    records = json.load(open(source))
    text = report(records)
    print(text)
    if len(args) == 3:
        path = args[2]
        document = open(path).read()
        if BEGIN not in document or END not in document:
            sys.exit("%s has no %s … %s markers" % (path, BEGIN, END))
        head, rest = document.split(BEGIN, 1)
        _, tail = rest.split(END, 1)
        generated = "%s\n<!-- generated by scripts/bench_report.py from %s -->\n%s\n%s" % (
            BEGIN, source, text, END)
        open(path, "w").write(head + generated + tail)
        print("updated %s" % path)


if __name__ == "__main__":
    main()
