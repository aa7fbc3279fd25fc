//! The one place Prism uses `unsafe`, for two measured speed-ups (`prism bench-rays`, see
//! docs/performance.md): SSE intrinsics for the binary BVH's box tests, which test both
//! children of a node in one pass (their slabs side by side in the lanes), and the traversal
//! stack, which is not zeroed when a ray starts (zeroing its 1.5 KB cost 6% of a ray).
//!
//! Safety of the intrinsics: every one used here needs only SSE or SSE2, which every x86_64
//! processor has (they are part of the x86_64 baseline the compiler targets), and none reads or
//! writes memory through a pointer: the operands are values already in registers. So no call
//! here can be unsound. On other architectures the same test is written in plain Rust.
//!
//! Safety of the stack: see `Stack`.
#![allow(unsafe_code)]

use std::mem::MaybeUninit;

use glam::Vec4;

/// A stack of at most `N` copyable entries whose storage starts uninitialised.
///
/// Invariant: `items[..len]` are initialised. `push` writes `items[len]` before it raises
/// `len` (and panics, writing nothing, when the stack is full: the traversals size `N` by the
/// deepest tree the build makes); `pop` lowers `len` and then reads `items[len]`, below the old
/// `len`, so it reads only what a push wrote.
pub struct Stack<T: Copy, const N: usize> {
    items: [MaybeUninit<T>; N],
    len: usize,
}

impl<T: Copy, const N: usize> Stack<T, N> {
    #[inline(always)]
    pub fn new() -> Self {
        Stack {
            items: [const { MaybeUninit::uninit() }; N],
            len: 0,
        }
    }

    #[inline(always)]
    pub fn push(&mut self, item: T) {
        self.items[self.len] = MaybeUninit::new(item);
        self.len += 1;
    }

    #[inline(always)]
    pub fn pop(&mut self) -> Option<T> {
        if self.len == 0 {
            return None;
        }
        self.len -= 1;
        // SAFETY: `items[..len]` are initialised (the invariant above), and this `len` is
        // below the old one.
        Some(unsafe { self.items[self.len].assume_init() })
    }
}

impl<T: Copy, const N: usize> Default for Stack<T, N> {
    fn default() -> Self {
        Self::new()
    }
}

/// A ray prepared for pair tests: each component splatted over four lanes.
#[derive(Clone, Copy, Debug)]
pub struct PairRay {
    ox: Vec4,
    oy: Vec4,
    oz: Vec4,
    ix: Vec4,
    iy: Vec4,
    iz: Vec4,
}

impl PairRay {
    pub fn new(origin: [f32; 3], inv_dir: [f32; 3]) -> PairRay {
        PairRay {
            ox: Vec4::splat(origin[0]),
            oy: Vec4::splat(origin[1]),
            oz: Vec4::splat(origin[2]),
            ix: Vec4::splat(inv_dir[0]),
            iy: Vec4::splat(inv_dir[1]),
            iz: Vec4::splat(inv_dir[2]),
        }
    }
}

/// Entry distances of the ray into boxes `a` and `b` (each `lo` and `hi` with the box in
/// lanes x, y, z), infinity for a miss or an entry beyond `tmax`. The exit is widened by the
/// rounding of the slab products, so a box the ray grazes is not missed.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
pub fn entry_pair(
    a_lo: Vec4,
    a_hi: Vec4,
    b_lo: Vec4,
    b_hi: Vec4,
    r: &PairRay,
    tmax: f32,
) -> (f32, f32) {
    use std::arch::x86_64::*;
    // SAFETY: see the module's documentation: SSE/SSE2 only, no memory access.
    unsafe {
        let (alo, ahi, blo, bhi): (__m128, __m128, __m128, __m128) =
            (a_lo.into(), a_hi.into(), b_lo.into(), b_hi.into());
        // Lanes [a min, b min, a max, b max] for each axis.
        let lo01 = _mm_unpacklo_ps(alo, blo);
        let hi01 = _mm_unpacklo_ps(ahi, bhi);
        let x = _mm_movelh_ps(lo01, hi01);
        let y = _mm_movehl_ps(hi01, lo01);
        let lo23 = _mm_unpackhi_ps(alo, blo);
        let hi23 = _mm_unpackhi_ps(ahi, bhi);
        let z = _mm_movelh_ps(lo23, hi23);
        let tx = _mm_mul_ps(_mm_sub_ps(x, r.ox.into()), r.ix.into());
        let ty = _mm_mul_ps(_mm_sub_ps(y, r.oy.into()), r.iy.into());
        let tz = _mm_mul_ps(_mm_sub_ps(z, r.oz.into()), r.iz.into());
        // The halves swapped: [a max, b max, a min, b min].
        let sx = _mm_shuffle_ps(tx, tx, 0b01_00_11_10);
        let sy = _mm_shuffle_ps(ty, ty, 0b01_00_11_10);
        let sz = _mm_shuffle_ps(tz, tz, 0b01_00_11_10);
        let near = _mm_max_ps(
            _mm_max_ps(_mm_min_ps(tx, sx), _mm_min_ps(ty, sy)),
            _mm_max_ps(_mm_min_ps(tz, sz), _mm_setzero_ps()),
        );
        let far = _mm_min_ps(
            _mm_min_ps(_mm_max_ps(tx, sx), _mm_max_ps(ty, sy)),
            _mm_min_ps(_mm_max_ps(tz, sz), _mm_set1_ps(tmax)),
        );
        let far = _mm_mul_ps(far, _mm_set1_ps(1.0 + 8.0 * f32::EPSILON));
        let hit = _mm_movemask_ps(_mm_cmple_ps(near, far));
        let ta = _mm_cvtss_f32(near);
        let tb = _mm_cvtss_f32(_mm_shuffle_ps(near, near, 0b01));
        (
            if hit & 1 != 0 { ta } else { f32::INFINITY },
            if hit & 2 != 0 { tb } else { f32::INFINITY },
        )
    }
}

#[cfg(not(target_arch = "x86_64"))]
#[inline(always)]
pub fn entry_pair(
    a_lo: Vec4,
    a_hi: Vec4,
    b_lo: Vec4,
    b_hi: Vec4,
    r: &PairRay,
    tmax: f32,
) -> (f32, f32) {
    let one = |lo: Vec4, hi: Vec4| {
        let t0x = (lo.x - r.ox.x) * r.ix.x;
        let t1x = (hi.x - r.ox.x) * r.ix.x;
        let t0y = (lo.y - r.oy.x) * r.iy.x;
        let t1y = (hi.y - r.oy.x) * r.iy.x;
        let t0z = (lo.z - r.oz.x) * r.iz.x;
        let t1z = (hi.z - r.oz.x) * r.iz.x;
        let near = t0x.min(t1x).max(t0y.min(t1y)).max(t0z.min(t1z)).max(0.0);
        let far =
            t0x.max(t1x).min(t0y.max(t1y)).min(t0z.max(t1z)).min(tmax) * (1.0 + 8.0 * f32::EPSILON);
        if near <= far { near } else { f32::INFINITY }
    };
    (one(a_lo, a_hi), one(b_lo, b_hi))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_stack_pops_what_was_pushed_last_first() {
        let mut s: Stack<(u32, f32), 3> = Stack::new();
        assert_eq!(s.pop(), None);
        s.push((1, 1.0));
        s.push((2, 2.0));
        assert_eq!(s.pop(), Some((2, 2.0)));
        s.push((3, 3.0));
        s.push((4, 4.0));
        assert_eq!(s.pop(), Some((4, 4.0)));
        assert_eq!(s.pop(), Some((3, 3.0)));
        assert_eq!(s.pop(), Some((1, 1.0)));
        assert_eq!(s.pop(), None);
    }

    #[test]
    #[should_panic]
    fn a_full_stack_refuses_a_push() {
        let mut s: Stack<u8, 2> = Stack::new();
        for i in 0..3 {
            s.push(i);
        }
    }

    #[test]
    fn pair_test_agrees_with_the_slab_test() {
        let r = PairRay::new([0.0, 0.0, -5.0], [1e30, 1e30, 1.0]);
        let a = (
            Vec4::new(-1.0, -1.0, -1.0, 0.0),
            Vec4::new(1.0, 1.0, 1.0, 0.0),
        );
        let b = (
            Vec4::new(2.0, -1.0, -1.0, 0.0),
            Vec4::new(3.0, 1.0, 1.0, 0.0),
        );
        let (ta, tb) = entry_pair(a.0, a.1, b.0, b.1, &r, f32::INFINITY);
        assert_eq!(ta, 4.0);
        assert_eq!(tb, f32::INFINITY);
        // Beyond tmax: a miss.
        let (ta, _) = entry_pair(a.0, a.1, b.0, b.1, &r, 3.5);
        assert_eq!(ta, f32::INFINITY);
    }
}
