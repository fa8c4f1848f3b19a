"""The table of FLUSI's suite after its tests ran: each test's expectation, verdict, happy and
sad counts and time, from the per-test JSON files run_suite_test.sh writes; written as one JSON.
Exit 77 (skipped) when no test wrote one (FLUSI's suite absent). Fails on a test whose verdict
was 'fail', so the summary's status agrees with the tests'."""
import glob
import json
import os
import sys

folder, out = sys.argv[1], sys.argv[2]
rows = [json.load(open(f)) for f in sorted(glob.glob(os.path.join(folder, "*.json")))]
if not rows:
    print(f"no results in {folder}: FLUSI's suite did not run (shared data absent), summary skipped")
    sys.exit(77)
print(f"{'test':45s} {'expected':14s} {'verdict':9s} {'happy':>5s} {'sad':>4s} {'s':>7s}")
for r in rows:
    expected = r["expected"].split(":")[0]
    print(f"{r['test']:45s} {expected:14s} {r['verdict']:9s} {r['happy']:5d} {r['sad']:4d} {r['seconds']:7.1f}")
for r in (r for r in rows if r["verdict"] != "refused"):
    for d in r.get("sad_details", []):
        print(f"  {r['test']}: sad {d}")
counts = {v: sum(r["verdict"] == v for r in rows) for v in ("pass", "known-sad", "refused", "fail")}
total = sum(r["seconds"] for r in rows)
print(f"{len(rows)} tests: {counts['pass']} pass every check, {counts['known-sad']} run with known sad checks, "
      f"{counts['refused']} refused (feature missing), {counts['fail']} failed; "
      f"{sum(r['happy'] for r in rows)} happy and {sum(r['sad'] for r in rows)} sad checks; {total:.0f} s")
json.dump({"tests": rows, "counts": counts, "seconds": round(total, 1)}, open(out, "w"), indent=1)
print(f"wrote {out}")
sys.exit(1 if counts["fail"] else 0)
