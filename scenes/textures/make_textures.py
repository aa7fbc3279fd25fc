"""Writes the gallery's textures: planet.png (an equirectangular map, 512×256) and
tiles.png (terracotta floor tiles, 256×256). Deterministic: seeded noise."""
import numpy as np
from PIL import Image

rng = np.random.default_rng(7)

def smooth_noise(h, w, scales):
    out = np.zeros((h, w))
    for s, amp in scales:
        gh, gw = h // s, w // s
        g = rng.standard_normal((gh, gw))
        ys = np.linspace(0, h / s, h, endpoint=False)
        xs = np.linspace(0, w / s, w, endpoint=False)
        y0 = ys.astype(int); x0 = xs.astype(int)
        fy = (ys - y0)[:, None]; fx = (xs - x0)[None, :]
        fy = fy * fy * (3 - 2 * fy); fx = fx * fx * (3 - 2 * fx)
        # Periodic in both directions, so the maps tile and close around a sphere.
        y1 = (y0 + 1) % gh; x1 = (x0 + 1) % gw
        a = g[y0][:, x0]; b = g[y0][:, x1]; c = g[y1][:, x0]; d = g[y1][:, x1]
        out += amp * ((a * (1 - fx) + b * fx) * (1 - fy) + (c * (1 - fx) + d * fx) * fy)
    return out

h, w = 256, 512
n = smooth_noise(h, w, [(64, 1.0), (32, 0.5), (16, 0.25), (8, 0.12), (4, 0.06)])
lat = np.abs(np.linspace(-1, 1, h))[:, None]
land = n > 0.0
img = np.zeros((h, w, 3))
ocean_depth = np.clip(-n, 0, 1.0)
img[...] = np.stack([0.05 + 0.05 * (1 - ocean_depth), 0.2 + 0.2 * (1 - ocean_depth), 0.45 + 0.3 * (1 - ocean_depth)], -1)
height = np.clip(n / 1.2, 0, 1)
green = np.stack([0.2 + 0.5 * height, 0.45 + 0.15 * height - 0.2 * height ** 2, 0.15 + 0.2 * height], -1)
img = np.where(land[..., None], green, img)
ice = lat + 0.08 * n > 0.82
img = np.where(ice[..., None], np.array([0.92, 0.95, 0.98]), img)
Image.fromarray((np.clip(img, 0, 1) * 255).astype(np.uint8)).save("planet.png")

s = 256
y, x = np.mgrid[0:s, 0:s] / s
tile = smooth_noise(s, s, [(32, 0.3), (8, 0.15), (2, 0.08)])
base = np.stack([0.72 + 0.08 * tile, 0.36 + 0.05 * tile, 0.22 + 0.04 * tile], -1)
# Four tiles, each with its own shade, and grout between them.
shade = np.where((x < 0.5) ^ (y < 0.5), 0.88, 1.0)[..., None]
img = base * shade
gx = np.minimum(np.abs((x * 2) % 1 - 0), np.abs((x * 2) % 1 - 1))
gy = np.minimum(np.abs((y * 2) % 1 - 0), np.abs((y * 2) % 1 - 1))
grout = np.minimum(gx, gy) < 0.025
img = np.where(grout[..., None], np.array([0.8, 0.78, 0.72]), img)
Image.fromarray((np.clip(img, 0, 1) * 255).astype(np.uint8)).save("tiles.png")
