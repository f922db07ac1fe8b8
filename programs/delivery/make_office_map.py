#!/usr/bin/env python3
"""Writes office.map: the office floor of the delivery scenarios (Moving AI format).

40 m x 20 m at 0.2 m a cell (200 x 100 cells). The file's last row is y = 0; column c and
row-from-the-bottom j cover x in [0.2 c, 0.2 c + 0.2) and y in [0.2 j, 0.2 j + 0.2).
Two east-west corridors (y 5-7 m and 13-15 m) joined by three cross corridors (x 0.2-2.2,
19-21, 37.8-39.8); five rooms south, five north, four between the corridors (each with a
door to both). office_rooms.toml names the rooms and doors. Run: python3 make_office_map.py
"""

W, H = 200, 100
blocked = [[False] * W for _ in range(H)]


def block(c0, c1, j0, j1):
    """Blocks columns c0..c1-1 of rows j0..j1-1."""
    for j in range(j0, j1):
        for c in range(c0, c1):
            blocked[j][c] = True


block(0, W, 0, 1)
block(0, W, H - 1, H)
block(0, 1, 0, H)
block(W - 1, W, 0, H)
# Corridor walls; the cross corridors cross the two inner walls.
CROSS = [(1, 11), (95, 105), (189, 199)]
for j in (24, 75):
    block(0, W, j, j + 1)
for j in (35, 64):
    c = 0
    for a, b in CROSS:
        block(c, a, j, j + 1)
        c = b
    block(c, W, j, j + 1)
# Room walls.
for c in (40, 80, 120, 160):
    block(c, c + 1, 1, 24)
    block(c, c + 1, 76, 99)
for c in (11, 53, 94, 105, 147, 188):
    block(c, c + 1, 36, 64)
# Doors: 6-cell gaps (1.2 m).
for c in (18, 58, 98, 138, 178):
    for j in (24, 75):
        for cc in range(c, c + 6):
            blocked[j][cc] = False
for c in (29, 70, 123, 165):
    for j in (35, 64):
        for cc in range(c, c + 6):
            blocked[j][cc] = False
# Furniture: desks against the outer walls, shelves in the mailroom, lab benches, a table.
for c in (5, 45, 85, 125, 165):
    block(c, c + 5, 1, 4)  # south desks, 1.0 x 0.6 m
    block(c, c + 5, 96, 99)  # north desks
block(14, 16, 40, 60)  # mailroom shelves, 0.4 x 4 m along the west wall
block(60, 85, 48, 51)  # lab bench, 5 x 0.6 m
block(118, 136, 46, 54)  # library reading table, 3.6 x 1.6 m
block(176, 184, 55, 60)  # printer block

with open("office.map", "w") as f:
    f.write(f"type octile\nheight {H}\nwidth {W}\nmap\n")
    for j in reversed(range(H)):
        f.write("".join("@" if b else "." for b in blocked[j]) + "\n")
