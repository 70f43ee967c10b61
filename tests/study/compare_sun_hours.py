#!/usr/bin/env python3
"""Compare two sun_hours.json files of the same study, but their timings.

    compare_sun_hours.py A/sun_hours.json B/sun_hours.json [--ignore KEY]...

A whole run writes a top-level "stats" object (step counts and wall-clock seconds of the run); a
merge of shards writes none. Everything else — every face's exact hours and areas, every region,
every point, the steps — must be equal: the sun-hours map does not depend on how the steps were
split (lib/include/sciagraph/study/sunstudy.h). Values are compared as JSON values with ==; no
tolerance (the doubles are printed from the same exact numbers, so they are equal too).

Exit status 0 when equal, 1 naming the first difference as a JSON path
(e.g. `faces[3].regions[1].hours_exact: "5/3" vs "2"`), 2 on unreadable input.
"""
import argparse
import json
import sys

# Top-level keys that hold the run's timings and counts of work, not the map.
TIMING_KEYS = ("stats",)


def first_difference(a, b, path="$"):
    """The first place where a and b differ, as (path, a_value, b_value), or None."""
    if type(a) is not type(b) and not (isinstance(a, (int, float)) and isinstance(b, (int, float))
                                       and not isinstance(a, bool) and not isinstance(b, bool)):
        return path, a, b
    if isinstance(a, dict):
        for k in a:
            if k not in b:
                return f"{path}.{k}", a[k], "<missing>"
            d = first_difference(a[k], b[k], f"{path}.{k}")
            if d:
                return d
        for k in b:
            if k not in a:
                return f"{path}.{k}", "<missing>", b[k]
        return None
    if isinstance(a, list):
        for i, (x, y) in enumerate(zip(a, b)):
            d = first_difference(x, y, f"{path}[{i}]")
            if d:
                return d
        if len(a) != len(b):
            return f"{path} (length)", len(a), len(b)
        return None
    return None if a == b else (path, a, b)


def load(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        print(f"compare_sun_hours: {path}: {e}", file=sys.stderr)
        sys.exit(2)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("a")
    ap.add_argument("b")
    ap.add_argument("--ignore", action="append", default=[], metavar="KEY",
                    help="another top-level key to leave out (besides the timings)")
    args = ap.parse_args()
    a, b = load(args.a), load(args.b)
    for doc, name in ((a, args.a), (b, args.b)):
        if not isinstance(doc, dict) or "faces" not in doc:
            print(f"compare_sun_hours: {name}: not a sun_hours.json (no \"faces\")", file=sys.stderr)
            return 2
        for k in (*TIMING_KEYS, *args.ignore):
            doc.pop(k, None)
    d = first_difference(a, b)
    if d:
        path, x, y = d
        print(f"compare_sun_hours: {args.a} and {args.b} differ at {path}: "
              f"{json.dumps(x)[:200]} vs {json.dumps(y)[:200]}", file=sys.stderr)
        return 1
    print(f"compare_sun_hours: equal but the timings ({len(a['faces'])} faces, "
          f"{sum(len(f.get('regions') or []) for f in a['faces'])} regions)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
