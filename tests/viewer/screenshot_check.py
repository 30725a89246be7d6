#!/usr/bin/env python3
"""Checks a viewer screenshot: the expected size, red (stable) and yellow (handle) markers, and a lit surface (many
shades of the bluish material) right of the side panel. Usage: screenshot_check.py PNG WIDTH HEIGHT. Exits 1 with
one line per problem."""
import subprocess
import sys

PANEL = 330  # The side panel's 320 pixels and a margin.


def main():
    path, width, height = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    data = subprocess.run(["convert", path, "-depth", "8", "rgb:-"], check=True, capture_output=True).stdout
    if len(data) != 3 * width * height:
        sys.exit("FAIL: %s is not %d x %d pixels" % (path, width, height))
    red = yellow = 0
    shades = set()
    for i in range(0, len(data), 3):
        if (i // 3) % width < PANEL:
            continue
        r, g, b = data[i], data[i + 1], data[i + 2]
        if r > 200 and g < 70 and b < 70:
            red += 1
        elif r > 200 and g > 170 and b < 90:
            yellow += 1
        elif b > r + 10 and b > 60:
            shades.add(r + g + b)  # As many brightness levels as the lighting gives.
    print("screenshot %s: %d red, %d yellow pixels, %d surface shades" % (path, red, yellow, len(shades)))
    failures = []
    if red < 30:
        failures.append("the screenshot shows no red markers")
    if yellow < 30:
        failures.append("the screenshot shows no yellow markers")
    if len(shades) < 20:
        failures.append("the screenshot shows no lit surface")
    for failure in failures:
        print("FAIL: " + failure)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
