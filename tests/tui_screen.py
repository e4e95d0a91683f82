#!/usr/bin/env python3
"""Reads a control-panel screen (tmux capture-pane -p) from standard input and checks what a
person would look at on the film's h(x) plot, its braille decoded to dots.

    tui_screen.py bump     the highest point of h(x) is over the centre (x = Lambda/2)
    tui_screen.py fronts   two maxima, one on each side of the centre, and lower at the centre

Prints what it found; exits 1 if the check fails, 2 if there is no h(x) plot."""
import sys

# Braille bit of dot row r (0..3, top first) in dot column c (0, 1) of a cell.
BITS = [[0x01, 0x02, 0x04, 0x40], [0x08, 0x10, 0x20, 0x80]]


def surface_rows(lines):
    """The rows of the h(x) plot: below the film's top border, down to the flow row."""
    top = next((i for i, l in enumerate(lines) if 'film h(x)' in l), None)
    flow = next((i for i, l in enumerate(lines) if top is not None and i > top and 'flow' in l), None)
    if top is None or flow is None:
        return None
    return lines[top + 1:flow]


def heights(rows):
    """Per dot column, the height of its topmost dot (0: the bottom row's lowest dot; -1: none).
    The canvas starts after the y axis (column 9) and ends before the right border."""
    cells = [r[10:len(r) - 1] for r in rows]
    width = min(len(c) for c in cells)
    n_dots = 4 * len(cells)
    out = []
    for col in range(2 * width):
        top = -1
        for j, row in enumerate(cells):
            ch = ord(row[col // 2])
            if not 0x2800 <= ch <= 0x28FF:
                continue
            for r in range(4):
                if (ch - 0x2800) & BITS[col % 2][r]:
                    top = max(top, n_dots - 1 - (4 * j + r))
        out.append(top)
    return out


def plateau_centre(h, lo, hi):
    """The middle of the highest run of columns in [lo, hi)."""
    best = max(h[lo:hi])
    at = [i for i in range(lo, hi) if h[i] == best]
    return best, (at[0] + at[-1]) / 2


def main():
    lines = sys.stdin.read().split('\n')
    rows = surface_rows(lines)
    if not rows:
        print('no h(x) plot on the screen')
        return 2
    h = heights(rows)
    n = len(h)
    mid = (n - 1) / 2
    if sys.argv[1] == 'bump':
        top, at = plateau_centre(h, 0, n)
        runs = [i for i in range(n) if h[i] == top]
        one = runs[-1] - runs[0] + 1 == len(runs)  # one hump, not two of the same height
        far = max(h[:n // 4] + h[3 * n // 4:])
        print(f'highest dot {top} at x = {at / (n - 1):.3f} Lambda over {len(runs)} columns '
              f'({"one run" if one else "apart"}); away from the centre {far}')
        return 0 if one and abs(at - mid) <= 0.02 * n and far <= top - 2 else 1
    left, at_l = plateau_centre(h, 0, int(mid))
    right, at_r = plateau_centre(h, int(mid) + 1, n)
    centre = max(h[int(mid) - 1:int(mid) + 2])
    print(f'maxima {left} at x = {at_l / (n - 1):.3f} and {right} at x = {at_r / (n - 1):.3f} '
          f'Lambda; {centre} at the centre')
    away = min(mid - at_l, at_r - mid) >= 0.005 * n
    symmetric = abs((mid - at_l) - (at_r - mid)) <= 0.02 * n
    return 0 if away and symmetric and centre <= min(left, right) - 1 else 1


if __name__ == '__main__':
    sys.exit(main())
