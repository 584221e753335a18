#!/usr/bin/env python3
"""Summary of compare_suite_time.sh's ctest runs: bench/results/suite_time.{md,json}.

The figure that decides issue #13's "no more than 5 % slower" is the median wall time of the
common set (the tests both suites share, less those failing on the base commit) per side.
"""
import argparse
import json
import os
import statistics
import xml.etree.ElementTree as ET

LIMIT_RATIO = 1.05  # issue #13, done means: "the suite does not get slower by more than 5 %"


def junit(path):
    """{test name: (seconds, status)} of one ctest --output-junit file."""
    if not os.path.exists(path):
        return {}
    tests = {}
    for case in ET.parse(path).getroot().iter("testcase"):
        status = "passed"
        if case.find("failure") is not None or case.find("error") is not None:
            status = "failed"
        elif case.find("skipped") is not None:
            status = "skipped"
        tests[case.get("name")] = (float(case.get("time", "0")), status)
    return tests


def lines(path):
    with open(path) as f:
        return [l.strip() for l in f if l.strip()]


def load_runs(scratch):
    runs = []
    index = os.path.join(scratch, "runs", "index")
    for line in lines(index) if os.path.exists(index) else []:
        side, label, t0, t1, rc = line.split()
        stem = os.path.join(scratch, "runs", label)
        runs.append({
            "side": side, "label": label, "wall_s": round(float(t1) - float(t0), 2),
            "ctest_rc": int(rc),
            "loadavg_before": open(stem + ".load_before").read().split()[:3],
            "loadavg_after": open(stem + ".load_after").read().split()[:3],
            "tests": junit(stem + ".xml"),
        })
    return runs


def summarise(a):
    s = a.scratch
    base_tests, head_tests = lines(f"{s}/base.tests"), lines(f"{s}/head.tests")
    base_failed = lines(f"{s}/base_failed.tests")
    measured = lines(f"{s}/measured.tests")
    runs = load_runs(s)
    common = {side: [r for r in runs if r["label"].startswith(f"common_{side}_")]
              for side in ("base", "head")}
    rounds = min(len(common["base"]), len(common["head"]))
    for side in common:
        common[side] = common[side][:rounds]  # a base run without its head run is not compared
    med = {side: round(statistics.median([r["wall_s"] for r in common[side]]), 2)
           if rounds else None for side in common}
    ratio = med["head"] / med["base"] if rounds and med["base"] else None

    per_test = {}
    for name in measured:
        m = {}
        for side in common:
            times = [r["tests"][name][0] for r in common[side] if name in r["tests"]]
            m[side] = statistics.median(times) if times else None
        if m["base"] is not None and m["head"] is not None:
            per_test[name] = {"base_median_s": round(m["base"], 2),
                              "head_median_s": round(m["head"], 2),
                              "change_s": round(m["head"] - m["base"], 2)}
    most_changed = sorted(per_test.items(), key=lambda kv: -abs(kv[1]["change_s"]))[:10]
    sum_median = {side: round(sum(t[f"{side}_median_s"] for t in per_test.values()), 1)
                  for side in common}
    head_failed = sorted({n for r in common["head"] for n, (_, st) in r["tests"].items()
                          if st == "failed"})
    base_failed_later = sorted({n for r in common["base"] for n, (_, st) in r["tests"].items()
                                if st == "failed"})
    whole = {r["side"]: r for r in runs if r["label"].startswith("whole_")}
    whole_head_failed = sorted(n for n, (_, st) in whole["head"]["tests"].items()
                               if st == "failed") if "head" in whole else []

    return {
        "base_commit": a.base, "head_commit": a.head,
        "complete": not a.partial and rounds == a.runs,
        "rounds_planned": a.runs, "rounds_done": rounds,
        "ctest_flags": a.ctest_flags, "tests_regex": a.tests_regex or None,
        "load_start": a.load_start, "load_end": a.load_end,
        "common_set": {
            "tests": len(measured),
            "median_wall_s": med, "ratio_head_over_base": round(ratio, 4) if ratio else None,
            "within_5_percent": ratio <= LIMIT_RATIO if ratio else None,
            "wall_s_per_round": {side: [r["wall_s"] for r in common[side]] for side in common},
            "sum_of_test_medians_s": sum_median,
        },
        "most_changed_tests": [dict(name=n, **t) for n, t in most_changed],
        "tests_only_in_head": sorted(set(head_tests) - set(base_tests)),
        "tests_only_in_base": sorted(set(base_tests) - set(head_tests)),
        "excluded_failing_on_base": base_failed,
        "failed_on_base_in_common_rounds": base_failed_later,
        "failed_on_head_in_common_rounds": head_failed,
        "whole_suite": {side: {"tests": len(r["tests"]), "wall_s": r["wall_s"],
                               "ctest_rc": r["ctest_rc"]} for side, r in whole.items()},
        "whole_suite_failed_on_head": whole_head_failed,
        "runs": [{k: v for k, v in r.items() if k != "tests"} for r in runs],
    }


def markdown(r):
    c = r["common_set"]
    out = ["# Release suite time: base against head (issue #13)", ""]
    out.append(f"Base `{r['base_commit'][:7]}`, head `{r['head_commit'][:7]}`; ctest "
               f"`{r['ctest_flags']}`" + (f", only tests matching `{r['tests_regex']}`"
                                          if r["tests_regex"] else "") +
               f"; {r['rounds_done']} of {r['rounds_planned']} alternating rounds"
               + ("" if r["complete"] else " (measurement not complete)") + ".")
    out.append(f"Made by `bench/suite_time/compare_suite_time.sh {r['base_commit'][:7]} "
               f"--runs {r['rounds_planned']}"
               + (f" --tests '{r['tests_regex']}'" if r["tests_regex"] else "") + "`.")
    out.append("")
    if c["ratio_head_over_base"] is None:
        out.append("**No complete round yet: no verdict.**")
    else:
        pct = (c["ratio_head_over_base"] - 1) * 100
        verdict = "within" if c["within_5_percent"] else "NOT within"
        out.append(f"**Head is {verdict} 5 % of base on the common set**: median wall time "
                   f"{c['median_wall_s']['head']:.1f} s against {c['median_wall_s']['base']:.1f} s"
                   f", ratio head/base {c['ratio_head_over_base']:.3f} ({pct:+.1f} %).")
    out += ["", "| | base | head |", "|---|---|---|",
            f"| common set ({c['tests']} tests), wall s per round | "
            f"{', '.join(f'{x:.1f}' for x in c['wall_s_per_round']['base'])} | "
            f"{', '.join(f'{x:.1f}' for x in c['wall_s_per_round']['head'])} |",
            f"| common set, median wall s | {c['median_wall_s']['base'] or '-'} | "
            f"{c['median_wall_s']['head'] or '-'} |",
            f"| common set, sum of per-test medians s | {c['sum_of_test_medians_s']['base']} | "
            f"{c['sum_of_test_medians_s']['head']} |"]
    for side in ("base", "head"):
        w = r["whole_suite"].get(side)
        if w:
            out.append(f"| whole {side} suite once ({w['tests']} tests), wall s | "
                       + (f"{w['wall_s']:.1f} | - |" if side == "base" else f"- | {w['wall_s']:.1f} |"))
    out += ["", f"Machine load (uptime) at start: `{r['load_start'].strip()}`; at end: "
            f"`{r['load_end'].strip()}`. Load average before each run is in suite_time.json "
            "(`runs`); the machine's 2 cores were shared with other builds, so single-run figures "
            "are noisy and the medians are what to read.", ""]
    out += ["## The 10 tests whose median time changed most", "",
            "| test | base median s | head median s | change s |", "|---|---|---|---|"]
    out += [f"| {t['name']} | {t['base_median_s']} | {t['head_median_s']} | {t['change_s']:+} |"
            for t in r["most_changed_tests"]]
    out += ["", f"Tests only in head: {len(r['tests_only_in_head'])}; only in base: "
            f"{len(r['tests_only_in_base'])} (names in suite_time.json)."]
    out.append("Excluded from the common set, failing on base: "
               + (", ".join(r["excluded_failing_on_base"]) or "none") + ".")
    for key, what in (("failed_on_base_in_common_rounds", "Failed on base in a common round"),
                      ("failed_on_head_in_common_rounds", "Failed on head in a common round"),
                      ("whole_suite_failed_on_head", "Failed in the whole head suite")):
        out.append(f"{what}: " + (", ".join(r[key]) or "none") + ".")
    return "\n".join(out) + "\n"


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--failed-of", help="print the failed tests of one junit file and exit")
    p.add_argument("--scratch"), p.add_argument("--out"), p.add_argument("--runs", type=int)
    p.add_argument("--base"), p.add_argument("--head"), p.add_argument("--ctest-flags")
    p.add_argument("--tests-regex"), p.add_argument("--load-start"), p.add_argument("--load-end")
    p.add_argument("--partial", action="store_true")
    a = p.parse_args()
    if a.failed_of:
        for name, (_, status) in sorted(junit(a.failed_of).items()):
            if status == "failed":
                print(name)
        return
    r = summarise(a)
    with open(os.path.join(a.out, "suite_time.json"), "w") as f:
        json.dump(r, f, indent=1)
        f.write("\n")
    with open(os.path.join(a.out, "suite_time.md"), "w") as f:
        f.write(markdown(r))


if __name__ == "__main__":
    main()
