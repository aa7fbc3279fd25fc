//! The random streams of `seed(n)` and `rand(S)`, drawing POV-Ray 3.7's own sequence so that
//! scenes which scatter objects with `rand` put them where POV-Ray puts them.
//!
//! The generator is a 32-bit linear congruential generator, the textbook kind (Knuth, TAOCP
//! vol. 2, 3.2.1): the state is an unsigned 32-bit integer, each draw replaces it by
//! `state * 1812433253 + 12345` modulo 2^32 and returns the new state divided by 2^32 − 1, so
//! the numbers are multiples of 1/(2^32 − 1) from 0 to 1, both ends included. The constants and
//! the seed's conversion were found from POV-Ray's printed output (the first draws of a stream
//! from `seed(0)` are 12345/(2^32 − 1), then the next state, and so on); `tests/random.rs` holds
//! those outputs and checks this code against them.

use std::cell::Cell;

/// The multiplier of each step (also the one Mersenne Twister's initialisation uses).
const MULTIPLIER: u32 = 1_812_433_253;
/// The increment of each step.
const INCREMENT: u32 = 12_345;
/// What a state is divided by to give a number in [0, 1]: the largest state, so 1 is reachable.
const SCALE: f64 = u32::MAX as f64;

/// The state of one `seed()` stream. `rand(S)` advances it in place (through a shared `Rc` in
/// the value), so every name the stream is known by draws from the same sequence.
#[derive(Debug)]
pub struct RandomStream {
    state: Cell<u32>,
}

impl RandomStream {
    /// A stream seeded as POV-Ray's `seed(n)` seeds one.
    pub fn new(seed: f64) -> RandomStream {
        RandomStream {
            state: Cell::new(seed_state(seed)),
        }
    }

    /// The next number in [0, 1] (both included), advancing the stream.
    pub fn next_unit(&self) -> f64 {
        let s = self
            .state
            .get()
            .wrapping_mul(MULTIPLIER)
            .wrapping_add(INCREMENT);
        self.state.set(s);
        f64::from(s) / SCALE
    }
}

/// The first state of a stream from `seed(n)`: `n` truncated toward zero (so -1.5 gives -1 and
/// 0.9 gives 0) to a signed 32-bit integer, whose bits are the state. A seed that does not fit
/// (2^31 and more, below -2^31, or not a number) gives -2^31, the value an x86 processor's
/// float-to-int conversion answers out of range, which is what POV-Ray 3.7 does on this
/// platform: `seed(4294967299)`, `seed(1e12)` and `seed(-1e20)` all draw `seed(-2147483648)`'s
/// sequence.
fn seed_state(seed: f64) -> u32 {
    let t = seed.trunc();
    let n = if (-2_147_483_648.0..=2_147_483_647.0).contains(&t) {
        t as i32
    } else {
        i32::MIN
    };
    n as u32
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_first_draw_from_seed_zero_is_the_increment() {
        let r = RandomStream::new(0.0);
        assert_eq!(r.next_unit(), 12345.0 / SCALE);
        assert_eq!(r.next_unit(), 2_003_875_766.0 / SCALE);
    }

    #[test]
    fn seeds_truncate_toward_zero_and_out_of_range_seeds_are_int_min() {
        assert_eq!(seed_state(0.5), 0);
        assert_eq!(seed_state(-0.5), 0);
        assert_eq!(seed_state(-1.5), u32::MAX);
        assert_eq!(seed_state(2.9999), 2);
        assert_eq!(seed_state(2_147_483_647.0), 2_147_483_647);
        assert_eq!(seed_state(2_147_483_647.9), 2_147_483_647);
        assert_eq!(seed_state(-2_147_483_648.5), 1 << 31);
        for s in [
            2_147_483_648.0,
            4_294_967_299.0,
            1e12,
            -1e20,
            f64::NAN,
            f64::INFINITY,
        ] {
            assert_eq!(seed_state(s), 1 << 31, "seed {s}");
        }
    }

    #[test]
    fn both_ends_of_the_range_are_reached() {
        // Seeds whose first step lands on the largest and smallest states.
        assert_eq!(RandomStream::new(1_595_832_142.0).next_unit(), 1.0);
        assert_eq!(RandomStream::new(-178_849_861.0).next_unit(), 0.0);
    }
}
