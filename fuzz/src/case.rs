//! Cases: the input of case `index` of a target under a seed, always the same bytes.

use crate::corpus::Corpus;
use crate::targets::Target;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// The random stream of case `index` of `target` under `seed`: independent of every other
/// case, so that a case can be made again from its three numbers alone.
#[must_use]
pub fn rng(seed: u64, target: Target, index: u64) -> ChaCha8Rng {
    let mut r = ChaCha8Rng::seed_from_u64(seed);
    r.set_stream((target as u64) << 48 | (index & ((1 << 48) - 1)));
    r
}

/// The input of case `index` of `target` under `seed`.
#[must_use]
pub fn input(corpus: &Corpus, seed: u64, target: Target, index: u64) -> Vec<u8> {
    target.generate(corpus, &mut rng(seed, target, index))
}
