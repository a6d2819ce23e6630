#!/usr/bin/python3
"""The streaming summary of docs/results.md: MPJPE and accel of each streaming method against the
lookahead, read from the `mdn eval --streaming L --markdown` tables (docs/results/streaming_L*.md;
nothing typed). Usage: streaming_summary.py TABLE.md..."""
import re, sys

rows = {}  # method family -> {lookahead: (mpjpe, accel, chosen)}
lookaheads = []
for path in sys.argv[1:]:
    text = open(path, encoding="utf-8").read()
    m = re.search(r"streaming at lookahead (\d+)", text)
    if not m:
        continue
    L = int(m.group(1))
    lookaheads.append(L)
    header = None
    for line in text.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if line.startswith("| method"):
            header = cells
            continue
        if header and line.startswith("| ") and not line.startswith("|---"):
            r = dict(zip(header, cells))
            name = r["method"]
            rows.setdefault(name.split(":")[0], {})[L] = (r["MPJPE mm"], r["accel mm/f^2"], name)
        elif header and not line.startswith("|"):
            header = None
lookaheads.sort()
print("| method | " + " | ".join(f"lookahead {L} ({1000 * L / 30:.0f} ms)" for L in lookaheads) + " |")
print("|---|" + "---|" * len(lookaheads))
for family, by in rows.items():
    print(f"| {family} | " + " | ".join(f"{by[L][0]} / {by[L][1]}" if L in by else "-" for L in lookaheads) + " |")
print()
print("Each cell: MPJPE mm / accel mm/frame^2, parameters chosen on validation at that lookahead:")
print()
for family, by in rows.items():
    print(f"- {family}: " + ", ".join(f"{L}: `{by[L][2]}`" for L in lookaheads if L in by))
