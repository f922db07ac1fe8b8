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
    pub(crate) pos: u32,
    pub(crate) blocked: bool,
}

/// What a straight arrival at a cell sees along its line: whether the next cell is free,
/// forced neighbours at the cell on lines `line - 1` and `line + 1`, and where a scan on
/// stops (meaningful only when `ahead`).
pub(crate) struct Probe {
    pub(crate) ahead: bool,
    pub(crate) forced_lo: bool,
    pub(crate) forced_hi: bool,
    pub(crate) stop: Stop,
}

impl LineBits {
    /// All positions blocked.
    pub(crate) fn new(lines: usize, len: usize) -> Self {
        let words_per_line = (len + PAD).div_ceil(64) + 2;
        LineBits {
            words_per_line,
            bits: vec![0; lines * words_per_line],
        }
    }

    /// Sets position `pos` of line `line` free or blocked.
    pub(crate) fn set(&mut self, line: usize, pos: usize, free: bool) {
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
    pub(crate) fn scan_up(&self, line: usize, pos: u32) -> Stop {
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

    /// The [`Probe`] of an arrival at `pos` moving towards higher positions: one window per
    /// line serves the forced-neighbour tests at `pos` and the scan's first 62 cells.
    #[inline(always)]
    pub(crate) fn probe_up(&self, line: usize, pos: u32) -> Probe {
        // Bit j is position pos - 1 + j.
        let p = i64::from(pos) - 1;
        let (cur, a, b) = (
            self.word(line, p),
            self.word(line - 1, p),
            self.word(line + 1, p),
        );
        let ahead = (cur >> 2) & 1 != 0;
        let forced_lo = a & 0b11 == 0b10;
        let forced_hi = b & 0b11 == 0b10;
        let stop = if !ahead {
            Stop { pos, blocked: true }
        } else {
            // Bit i is position pos + 1 + i.
            let forced = ((a >> 2) & !(a >> 1)) | ((b >> 2) & !(b >> 1));
            let stop = (!(cur >> 2) | forced) & (u64::MAX >> 2);
            if stop == 0 {
                self.scan_up(line, pos + 62)
            } else {
                let i = stop.trailing_zeros();
                Stop {
                    pos: pos + 1 + i,
                    blocked: (cur >> (i + 2)) & 1 == 0,
                }
            }
        };
        Probe {
            ahead,
            forced_lo,
            forced_hi,
            stop,
        }
    }

    /// As [`Self::probe_up`], towards lower positions.
    #[inline(always)]
    pub(crate) fn probe_down(&self, line: usize, pos: u32) -> Probe {
        // Bit j is position pos - 62 + j: bit 62 is `pos`, bit 63 the cell before it.
        let base = i64::from(pos) - 62;
        let (cur, a, b) = (
            self.word(line, base),
            self.word(line - 1, base),
            self.word(line + 1, base),
        );
        let ahead = (cur >> 61) & 1 != 0;
        let forced_lo = a >> 62 == 0b01;
        let forced_hi = b >> 62 == 0b01;
        let stop = if !ahead {
            Stop { pos, blocked: true }
        } else {
            // Positions base ..= pos - 1 (bits 0 to 61); position 0 is blocked, so a base
            // at or below it always stops here.
            let forced = (a & !(a >> 1)) | (b & !(b >> 1));
            let stop = (!cur | forced) & (u64::MAX >> 2);
            if stop == 0 {
                self.scan_down(line, base as u32)
            } else {
                let j = 63 - stop.leading_zeros();
                Stop {
                    pos: (base + i64::from(j)) as u32,
                    blocked: (cur >> j) & 1 == 0,
                }
            }
        };
        Probe {
            ahead,
            forced_lo,
            forced_hi,
            stop,
        }
    }

    /// As [`Self::scan_up`], towards lower positions. Position 0 must be blocked (the
    /// grid's border), which ends every scan.
    #[inline(always)]
    pub(crate) fn scan_down(&self, line: usize, pos: u32) -> Stop {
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
