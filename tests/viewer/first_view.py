"""Shared by the viewer's end-to-end tests: the mesh bar.off in the working folder, its box, and the pixel of a point
in the first view (the same framing as Camera::frame: 45 degrees vertical field of view, 15% margin, the view right
of the 320-pixel side panel of a 1280 x 800 window, looking down -z)."""
import math
def read_off(path):
    words = open(path).read().split()
    assert words[0] == "OFF", path
    nv, nf = int(words[1]), int(words[2])
    return [tuple(float(w) for w in words[4 + 3 * i: 7 + 3 * i]) for i in range(nv)], nf
rest, rest_faces = read_off("bar.off")
lo = [min(p[a] for p in rest) for a in range(3)]
hi = [max(p[a] for p in rest) for a in range(3)]
size = [h - l for l, h in zip(lo, hi)]
diagonal = math.sqrt(sum(s * s for s in size))
step = 0.01 * diagonal  # The default W step.
width, height, panel = 1280 - 320, 800, 320
fov = math.pi / 4
half = min(fov / 2, math.atan(math.tan(fov / 2) * width / height))
distance = 1.15 * 0.5 * diagonal / math.sin(half)
center = [(l + h) / 2 for l, h in zip(lo, hi)]
def pixel(p):
    depth = distance - (p[2] - center[2])
    f = 1 / math.tan(fov / 2)
    x = f * (p[0] - center[0]) / depth / (width / height)
    y = f * (p[1] - center[1]) / depth
    return [round(panel + (x + 1) / 2 * width), round((1 - y) / 2 * height)]
def world_per_pixel(z):
    return 2 * (distance - (z - center[2])) * math.tan(fov / 2) / height
def at(fx, fy, fz):  # A point given as fractions of the box.
    return [l + f * s for l, f, s in zip(lo, (fx, fy, fz), size)]
# The front (+z) vertex nearest the middle of the bar: pinned once the bar is bent.
middle = min((v for v in range(len(rest)) if rest[v][2] == hi[2]),
             key=lambda v: sum((a - b) ** 2 for a, b in zip(rest[v], at(0.5, 0.5, 1.0))))
def write_pixels(name, points):
    open(name + ".txt", "w").write(" ".join("%d %d" % tuple(p) for p in points) + "\n")
