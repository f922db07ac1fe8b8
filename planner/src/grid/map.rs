//! The grid type: a flat row-major array of cells with a one-cell blocked border.
//!
//! The border lets the planners look at all eight neighbours of any map cell without a
//! bounds check. Cells are addressed either by `(x, y)` (x the column, y the row, as in the
//! Moving AI files) or by their padded index, a `u32`.

use super::bits::LineBits;

/// A cell as `(x, y)`: x the column, y the row, both from 0.
pub type Cell = (u32, u32);

/// The eight moves as `(dx, dy)`: four straight ones first, then four diagonals.
pub const DIRS: [(i32, i32); 8] = [
    (1, 0),
    (-1, 0),
    (0, 1),
    (0, -1),
    (1, 1),
    (1, -1),
    (-1, 1),
    (-1, -1),
];

/// A rectangular map of free and blocked cells, stored with a blocked border.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Grid {
    width: u32,
    height: u32,
    stride: u32,
    /// `index / stride == (index * recip) >> shift` for every u32 index (Granlund and
    /// Montgomery's division by invariant integers), so finding a cell needs no division.
    recip: u128,
    shift: u32,
    /// 1 for free, 0 for blocked; `(width + 2) * (height + 2)` entries.
    free: Vec<u8>,
    /// The same cells as bitsets along padded rows and along padded columns.
    rows: LineBits,
    cols: LineBits,
}

impl Grid {
    /// A `width` x `height` grid with every cell free.
    ///
    /// # Panics
    /// If the padded grid would have more than `u32::MAX` cells.
    #[must_use]
    pub fn new(width: u32, height: u32) -> Self {
        Self::from_fn(width, height, |_, _| true)
    }

    /// A grid whose cell `(x, y)` is free when `is_free(x, y)` says so.
    ///
    /// # Panics
    /// If the padded grid would have more than `u32::MAX` cells.
    #[must_use]
    pub fn from_fn(width: u32, height: u32, mut is_free: impl FnMut(u32, u32) -> bool) -> Self {
        let stride = width + 2;
        let total = u64::from(stride) * u64::from(height + 2);
        assert!(
            total < u64::from(u32::MAX),
            "grid too large: {width} x {height}"
        );
        let mut free = vec![0u8; total as usize];
        let (pw, ph) = (stride as usize, height as usize + 2);
        let (mut rows, mut cols) = (LineBits::new(ph, pw), LineBits::new(pw, ph));
        for y in 0..height {
            for x in 0..width {
                let f = is_free(x, y);
                free[((y + 1) * stride + x + 1) as usize] = u8::from(f);
                rows.set(y as usize + 1, x as usize + 1, f);
                cols.set(x as usize + 1, y as usize + 1, f);
            }
        }
        let shift = 32 + (32 - (stride - 1).leading_zeros());
        Grid {
            width,
            height,
            stride,
            recip: (1u128 << shift) / u128::from(stride) + 1,
            shift,
            free,
            rows,
            cols,
        }
    }

    /// Number of columns.
    #[must_use]
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Number of rows.
    #[must_use]
    pub fn height(&self) -> u32 {
        self.height
    }

    /// Distance between vertically adjacent padded indices (`width + 2`).
    #[must_use]
    pub(crate) fn stride(&self) -> u32 {
        self.stride
    }

    /// Number of padded indices (the length of per-node arrays a planner needs).
    #[must_use]
    pub(crate) fn padded_len(&self) -> usize {
        self.free.len()
    }

    /// The padded index of cell `(x, y)`; the cell must be inside the map.
    #[inline]
    #[must_use]
    pub(crate) fn index(&self, (x, y): Cell) -> u32 {
        debug_assert!(x < self.width && y < self.height);
        (y + 1) * self.stride + x + 1
    }

    /// The cell of a padded index inside the map.
    #[inline]
    #[must_use]
    pub(crate) fn cell(&self, index: u32) -> Cell {
        let row = ((u128::from(index) * self.recip) >> self.shift) as u32;
        (index - row * self.stride - 1, row - 1)
    }

    /// True when `(x, y)` lies inside the map.
    #[must_use]
    pub(crate) fn contains(&self, x: i64, y: i64) -> bool {
        x >= 0 && y >= 0 && x < i64::from(self.width) && y < i64::from(self.height)
    }

    /// True when `(x, y)` is inside the map and free.
    #[inline]
    #[must_use]
    pub fn is_free(&self, (x, y): Cell) -> bool {
        x < self.width && y < self.height && self.free[self.index((x, y)) as usize] != 0
    }

    /// True when `(x, y)` (signed, possibly outside) is inside the map and free.
    #[inline]
    #[must_use]
    pub fn is_free_i(&self, x: i64, y: i64) -> bool {
        self.contains(x, y) && self.is_free((x as u32, y as u32))
    }

    /// True when the padded index is a free map cell (border indices are blocked).
    #[inline]
    #[must_use]
    pub(crate) fn free_at(&self, index: u32) -> bool {
        self.free[index as usize] != 0
    }

    /// The row and column bitsets (padded coordinates).
    pub(crate) fn line_bits(&self) -> (&LineBits, &LineBits) {
        (&self.rows, &self.cols)
    }

    /// The padded cells, 1 for free and 0 for blocked, row-major with stride [`Self::stride`].
    #[must_use]
    pub(crate) fn raw(&self) -> &[u8] {
        &self.free
    }

    /// Marks cell `(x, y)` free or blocked; cells outside the map are ignored.
    pub fn set_free(&mut self, (x, y): Cell, free: bool) {
        if x < self.width && y < self.height {
            let i = self.index((x, y)) as usize;
            self.free[i] = u8::from(free);
            self.rows.set(y as usize + 1, x as usize + 1, free);
            self.cols.set(x as usize + 1, y as usize + 1, free);
        }
    }

    /// Number of free cells.
    #[must_use]
    pub fn free_count(&self) -> usize {
        self.free.iter().filter(|&&f| f != 0).count()
    }

    /// The padded-index offsets of the eight moves, in the order of [`DIRS`].
    #[must_use]
    pub(crate) fn offsets(&self) -> [i64; 8] {
        let s = i64::from(self.stride);
        DIRS.map(|(dx, dy)| i64::from(dx) + i64::from(dy) * s)
    }

    /// Calls `visit(neighbour, is_diagonal)` for every legal move out of `index`:
    /// straight moves into free cells, diagonal moves into free cells whose two orthogonal
    /// neighbours are both free (no corner cutting). `index` must be a map cell.
    #[inline]
    pub(crate) fn for_each_move(&self, index: u32, mut visit: impl FnMut(u32, bool)) {
        let s = self.stride;
        let f = &self.free;
        let (e, w, so, n) = (index + 1, index - 1, index + s, index - s);
        let fe = f[e as usize] != 0;
        let fw = f[w as usize] != 0;
        let fs = f[so as usize] != 0;
        let fnn = f[n as usize] != 0;
        if fe {
            visit(e, false);
        }
        if fw {
            visit(w, false);
        }
        if fs {
            visit(so, false);
        }
        if fnn {
            visit(n, false);
        }
        if fe && fs && f[(so + 1) as usize] != 0 {
            visit(so + 1, true);
        }
        if fe && fnn && f[(n + 1) as usize] != 0 {
            visit(n + 1, true);
        }
        if fw && fs && f[(so - 1) as usize] != 0 {
            visit(so - 1, true);
        }
        if fw && fnn && f[(n - 1) as usize] != 0 {
            visit(n - 1, true);
        }
    }

    /// The map as text in the Moving AI body format: `.` free, `@` blocked, one row a line.
    #[must_use]
    pub fn to_ascii(&self) -> String {
        let mut s = String::with_capacity(((self.width + 1) * self.height) as usize);
        for y in 0..self.height {
            for x in 0..self.width {
                s.push(if self.is_free((x, y)) { '.' } else { '@' });
            }
            s.push('\n');
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn border_is_blocked_and_index_round_trips() {
        let g = Grid::new(3, 2);
        assert_eq!(g.padded_len(), 5 * 4);
        for y in 0..2 {
            for x in 0..3 {
                assert_eq!(g.cell(g.index((x, y))), (x, y));
                assert!(g.is_free((x, y)));
            }
        }
        assert!(!g.is_free((3, 0)));
        assert!(!g.free_at(0));
        assert!(!g.is_free_i(-1, 0));
    }

    #[test]
    fn cell_division_by_multiplication_is_exact() {
        for w in [1, 2, 3, 5, 6, 14, 30, 62, 126, 254, 510, 1000, 4094, 32766] {
            let g = Grid::new(w, 1);
            let s = g.stride();
            for i in (s..2 * s).chain([u32::MAX / 2, u32::MAX - 1, u32::MAX]) {
                let row = ((u128::from(i) * g.recip) >> g.shift) as u32;
                assert_eq!(row, i / s, "{i} / {s}");
            }
        }
    }

    #[test]
    fn corner_cutting_diagonals_are_not_moves() {
        // .@
        // ..
        let g = Grid::from_fn(2, 2, |x, y| !(x == 1 && y == 0));
        let mut moves = Vec::new();
        g.for_each_move(g.index((0, 1)), |n, d| moves.push((g.cell(n), d)));
        moves.sort_unstable();
        assert_eq!(moves, vec![((0, 0), false), ((1, 1), false)]);
        let mut from_corner = Vec::new();
        g.for_each_move(g.index((1, 1)), |n, d| from_corner.push((g.cell(n), d)));
        assert!(!from_corner.contains(&((0, 0), true)));
    }
}
