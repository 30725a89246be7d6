#!/usr/bin/env python3
"""Checks that a viewer screenshot shows a texture, not the plain material. Usage: texture_check.py PNG KIND, KIND
'checker' (the test's magenta and green checker: both colours on the surface) or 'spot' (Spot's texture: dark and
light patches). Either way almost no pixel has the plain material's bluish tint. Exits 1 with one line per problem."""
import subprocess
import sys

PANEL = 330  # The side panel's 320 pixels and a margin.
BACKGROUND = (38, 41, 48)  # The clear colour, roughly.


def main():
    path, kind = sys.argv[1], sys.argv[2]
    size = subprocess.run(["identify", "-format", "%w %h", path], check=True, capture_output=True, text=True).stdout
    width, height = map(int, size.split())
    data = subprocess.run(["convert", path, "-depth", "8", "rgb:-"], check=True, capture_output=True).stdout
    counts = {"magenta": 0, "green": 0, "dark": 0, "light": 0, "bluish": 0, "surface": 0}
    for i in range(0, len(data), 3):
        if (i // 3) % width < PANEL:
            continue
        r, g, b = data[i], data[i + 1], data[i + 2]
        if max(abs(r - BACKGROUND[0]), abs(g - BACKGROUND[1]), abs(b - BACKGROUND[2])) < 12:
            continue
        counts["surface"] += 1
        if r > 120 and b > 120 and g < r / 2:
            counts["magenta"] += 1
        if g > 120 and r < g / 2 and b < g / 2:
            counts["green"] += 1
        if r + g + b < 200:
            counts["dark"] += 1
        if min(r, g, b) > 180:
            counts["light"] += 1
        if b > r + 25 and b > g + 5:
            counts["bluish"] += 1  # The plain material (0.62, 0.70, 0.82), lit.
    print("%s: %s" % (path, ", ".join("%d %s" % (n, k) for k, n in counts.items())))
    failures = []
    if counts["surface"] < 5000:
        failures.append("the mesh covers almost nothing of the screenshot")
    wanted = ("magenta", "green") if kind == "checker" else ("dark", "light")
    for colour in wanted:
        if counts[colour] < 0.05 * counts["surface"]:
            failures.append("the texture's %s is missing from the surface" % colour)
    if counts["bluish"] > 0.05 * counts["surface"]:
        failures.append("the surface has the plain material's colour, not the texture")
    for failure in failures:
        print("FAIL: " + failure)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
