#!/usr/bin/env python3
"""The overlay's cost against the steps (bench/sunstudy.sh): regions and overlay seconds of the
DH_01 regions runs against the steps with sun, log-log, as a small hand-written SVG."""
import csv, math, sys

rows = [r for r in csv.DictReader(open(sys.argv[1])) if r["mode"] == "regions" and r["scene"].startswith("DH_01")]
rows.sort(key=lambda r: int(r["steps_with_sun"]))
W, H, m = 640, 400, 60
xs = [int(r["steps_with_sun"]) for r in rows]
series = [("regions", [int(r["regions"]) for r in rows], "#7e03a8"),
          ("overlay ms", [1000 * float(r["overlay_s"]) for r in rows], "#f89540"),
          ("light passes ms", [1000 * float(r["light_s"]) for r in rows], "#0d8b8b")]
lo_x, hi_x = math.log10(min(xs)) - 0.1, math.log10(max(xs)) + 0.1
ys = [v for _, vs, _ in series for v in vs if v > 0]
lo_y, hi_y = math.floor(math.log10(min(ys))), math.ceil(math.log10(max(ys)))
px = lambda x: m + (math.log10(x) - lo_x) / (hi_x - lo_x) * (W - 2 * m)
py = lambda y: H - m - (math.log10(max(y, 1e-9)) - lo_y) / (hi_y - lo_y) * (H - 2 * m)
o = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" font-family="sans-serif" font-size="11">',
     f'<rect width="{W}" height="{H}" fill="white"/>',
     f'<text x="{m}" y="20" font-size="13" font-weight="bold">DH_01 sun-hours overlay against the steps (June days, hourly; log-log)</text>']
for k in range(lo_y, hi_y + 1):
    y = py(10 ** k)
    o.append(f'<line x1="{m}" y1="{y:.1f}" x2="{W - m}" y2="{y:.1f}" stroke="#ddd"/><text x="{m - 6}" y="{y + 4:.1f}" text-anchor="end">1e{k}</text>')
for x in xs:
    o.append(f'<text x="{px(x):.1f}" y="{H - m + 16}" text-anchor="middle">{x}</text>')
o.append(f'<text x="{W / 2}" y="{H - 20}" text-anchor="middle">steps with sun</text>')
# the slope-2 guide through the first regions point
if xs:
    r0 = series[0][1][0]
    o.append(f'<line x1="{px(xs[0]):.1f}" y1="{py(r0):.1f}" x2="{px(xs[-1]):.1f}" y2="{py(r0 * (xs[-1] / xs[0]) ** 2):.1f}" stroke="#999" stroke-dasharray="4 3"/>')
    o.append(f'<text x="{px(xs[-1]) - 4:.1f}" y="{py(r0 * (xs[-1] / xs[0]) ** 2) - 6:.1f}" text-anchor="end" fill="#777">slope 2 (quadratic)</text>')
for i, (name, vs, c) in enumerate(series):
    pts = " ".join(f"{px(x):.1f},{py(v):.1f}" for x, v in zip(xs, vs))
    o.append(f'<polyline points="{pts}" fill="none" stroke="{c}" stroke-width="2"/>')
    o += [f'<circle cx="{px(x):.1f}" cy="{py(v):.1f}" r="3" fill="{c}"/>' for x, v in zip(xs, vs)]
    o.append(f'<rect x="{m + 10}" y="{34 + 16 * i}" width="12" height="10" fill="{c}"/><text x="{m + 28}" y="{43 + 16 * i}">{name}</text>')
o.append("</svg>")
open(sys.argv[2], "w").write("\n".join(o) + "\n")
