//! Free cells as bitsets along rows and along columns, so jump point search can scan 63
//! cells at a time (the block-based jumping of Harabor and Grastien, "Improving Jump Point
//! Search", ICAPS 2014).
//!
//! A scan reads one 64-bit window of each of three lines (the line it moves along and its
//! two neighbours) per step: the window holds the cells it looks at and, one bit further,
//! the cells beside the previous ones, so the forced-neighbour test is `w & !(w shifted)`.

/// Leading zero bits before position 0 of every line, so downward scans never index below.
const PAD: usize = 64;

/// Positions a scan step decides (one less than a word: the window's last bit is the
/// previous cell of its first one).
const STEP: u32 = 63;

/// Bitsets of `lines` lines of `len` positions; bit set = free.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct LineBits {
    words_per_line: usize,
    bits: Vec<u64>,
}

/// Where a scan stopped: the position, and whether it stopped because that cell is
/// blocked (a dead end) rather than because it has a forced neighbour.
pub(crate) struct Stop {
    pub pos: u32,
    pub blocked: bool,
}

impl LineBits {
    /// All positions blocked.
    pub fn new(lines: usize, len: usize) -> Self {
        let words_per_line = (len + PAD).div_ceil(64) + 2;
        LineBits {
            words_per_line,
            bits: vec![0; lines * words_per_line],
        }
    }

    /// Sets position `pos` of line `line` free or blocked.
    pub fn set(&mut self, line: usize, pos: usize, free: bool) {
        let b = PAD + pos;
        let w = line * self.words_per_line + b / 64;
        if free {
            self.bits[w] |= 1 << (b % 64);
        } else {
            self.bits[w] &= !(1 << (b % 64));
        }
    }

    /// Positions `pos .. pos + 64` of a line (bit 0 of the result is `pos`); `pos` may be
    /// as low as `-PAD`.
    #[inline(always)]
    fn word(&self, line: usize, pos: i64) -> u64 {
        let bit = (PAD as i64 + pos) as usize;
        let base = line * self.words_per_line + bit / 64;
        let pair = u128::from(self.bits[base]) | (u128::from(self.bits[base + 1]) << 64);
        (pair >> (bit % 64)) as u64
    }

    /// Scans from `pos` towards higher positions (exclusive) to the first cell that is
    /// blocked or has a forced neighbour on line `line - 1` or `line + 1` (free there while
    /// the cell before it is blocked there). The line's end must be blocked (the grid's
    /// border), which ends every scan.
    #[inline(always)]
    pub fn scan_up(&self, line: usize, pos: u32) -> Stop {
        let mut p = i64::from(pos);
        loop {
            // Bit i is position p + i; the result's bit i is position p + 1 + i.
            let (cur, a, b) = (
                self.word(line, p + 1),
                self.word(line - 1, p),
                self.word(line + 1, p),
            );
            let forced = ((a >> 1) & !a) | ((b >> 1) & !b);
            let stop = (!cur | forced) & (u64::MAX >> 1);
            if stop != 0 {
                let i = stop.trailing_zeros();
                return Stop {
                    pos: (p + 1) as u32 + i,
                    blocked: (cur >> i) & 1 == 0,
                };
            }
            p += i64::from(STEP);
        }
    }

    /// As [`Self::scan_up`], towards lower positions. Position 0 must be blocked (the
    /// grid's border), which ends every scan.
    #[inline(always)]
    pub fn scan_down(&self, line: usize, pos: u32) -> Stop {
        let mut p = i64::from(pos);
        loop {
            // Bit j is position p - 63 + j, for the cells (j < 63) and their previous cells
            // (j + 1).
            let base = p - i64::from(STEP);
            let (cur, a, b) = (
                self.word(line, base),
                self.word(line - 1, base),
                self.word(line + 1, base),
            );
            let forced = (a & !(a >> 1)) | (b & !(b >> 1));
            let stop = (!cur | forced) & (u64::MAX >> 1);
            if stop != 0 {
                let j = 63 - stop.leading_zeros();
                return Stop {
                    pos: (base + i64::from(j)) as u32,
                    blocked: (cur >> j) & 1 == 0,
                };
            }
            p = base;
        }
    }
}
