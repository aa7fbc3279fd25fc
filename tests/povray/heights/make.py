"""Writes the height-field images of parity scene 70: one height surface in each file kind a
height field reads, the heights spelled as POV-Ray reads each kind (palette indices, red and green
bytes, grey levels). Run from this folder: python3 make.py (needs numpy and Pillow)."""
import numpy as np
from PIL import Image

W, H = 24, 18
x = np.linspace(0, 1, W)[None, :]
z = np.linspace(0, 1, H)[:, None]
# Two bumps and a ridge, 0 to 1, rows from the top of the image.
f = 0.55 * np.exp(-((x - 0.3) ** 2 + (z - 0.35) ** 2) / 0.03) \
    + 0.4 * np.exp(-((x - 0.7) ** 2 + (z - 0.7) ** 2) / 0.05) \
    + 0.25 * (0.5 + 0.5 * np.sin(9 * x + 4 * z))
f = f / f.max()

g8 = np.round(f * 255).astype(np.uint8)
g16 = np.round(f * 65535).astype(np.uint16)

Image.fromarray(g8, "L").save("gray8.png")
Image.fromarray(g16.astype(np.int32), "I").convert("I;16").save("gray16.png")

# A palette image whose colours say nothing of the heights: the index is the height.
pal = Image.fromarray(g8, "P")
colours = []
for i in range(256):
    colours += [(i * 97) % 256, (i * 31) % 256, 255 - i]
pal.putpalette(colours)
pal.save("palette.png")
pal.save("palette.gif", optimize=False)

# Red the high byte, green the low byte.
rgb = np.zeros((H, W, 3), np.uint8)
rgb[..., 0] = g16 >> 8
rgb[..., 1] = g16 & 255
rgb[..., 2] = 77
Image.fromarray(rgb, "RGB").save("rgb.png")
Image.fromarray(rgb, "RGB").save("rgb.tga")
Image.fromarray(rgb, "RGB").save("rgb.ppm")
Image.fromarray(g8, "L").save("gray8.pgm")

# POT: a GIF twice as wide, the high bytes on the left, the low bytes on the right.
pot = np.concatenate([(g16 >> 8).astype(np.uint8), (g16 & 255).astype(np.uint8)], axis=1)
p = Image.fromarray(pot, "P")
p.putpalette([v for i in range(256) for v in (i, i, i)])
p.save("heights.pot", format="GIF", optimize=False)
