//! Free cells as bitsets along rows and along columns, so jump point search can scan 64
//! cells at a time (the block-based jumping of Harabor and Grastien, "Improving Jump Point
//! Search", ICAPS 2014).

/// Leading zero bits before position 0 of every line, so downward scans never index below.
const PAD: usize = 64;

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

    /// Bits `bit .. bit + 64` of a line (bit 0 of the result is `bit`).
    #[inline(always)]
    fn word(&self, line: usize, bit: usize) -> u64 {
        let base = line * self.words_per_line + bit / 64;
        let o = bit % 64;
        let lo = self.bits[base] >> o;
        if o == 0 {
            lo
        } else {
            lo | (self.bits[base + 1] << (64 - o))
        }
    }

    /// Scans from `pos` towards higher positions (exclusive) to the first cell that is
    /// blocked or has a forced neighbour on line `line - 1` or `line + 1` (free there while
    /// the cell before it is blocked there).
    #[inline]
    pub fn scan_up(&self, line: usize, pos: u32) -> Stop {
        let mut p = pos as usize;
        loop {
            let b = PAD + p;
            let cur = self.word(line, b + 1);
            let (uc, up) = (self.word(line - 1, b + 1), self.word(line - 1, b));
            let (dc, dp) = (self.word(line + 1, b + 1), self.word(line + 1, b));
            let stop = !cur | (uc & !up) | (dc & !dp);
            if stop != 0 {
                let i = stop.trailing_zeros() as usize;
                return Stop {
                    pos: (p + 1 + i) as u32,
                    blocked: (cur >> i) & 1 == 0,
                };
            }
            p += 64;
        }
    }

    /// As [`Self::scan_up`], towards lower positions. Position 0 must be blocked (the
    /// grid's border), which ends every scan.
    #[inline]
    pub fn scan_down(&self, line: usize, pos: u32) -> Stop {
        let mut p = pos as usize;
        loop {
            let b = PAD + p;
            let cur = self.word(line, b - 64).reverse_bits();
            let (uc, up) = (
                self.word(line - 1, b - 64).reverse_bits(),
                self.word(line - 1, b - 63).reverse_bits(),
            );
            let (dc, dp) = (
                self.word(line + 1, b - 64).reverse_bits(),
                self.word(line + 1, b - 63).reverse_bits(),
            );
            let stop = !cur | (uc & !up) | (dc & !dp);
            if stop != 0 {
                let i = stop.trailing_zeros() as usize;
                return Stop {
                    pos: (p - 1 - i) as u32,
                    blocked: (cur >> i) & 1 == 0,
                };
            }
            p -= 64;
        }
    }
}
