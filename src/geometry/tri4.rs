//! Up to four of a mesh's triangles side by side, one BVH leaf, tested together: the watertight
//! test of `triangle::intersect`, lane by lane in the same operations (so the same hits, bit
//! for bit), on corners stored in f32 coordinate by coordinate. That layout makes the ray's
//! axis permutation a choice of row, not a gather per triangle, and lets the compiler run the
//! lanes through SIMD arithmetic; a leaf reads 144 bytes instead of four scattered triangles.

use glam::{DVec3, Vec3};

use super::triangle::Shear;

const LANES: usize = 4;

/// `v[corner][axis][lane]`; lanes past the leaf's count hold zeros and are never reported.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[repr(C, align(16))]
pub struct Tri4 {
    v: [[[f32; LANES]; 3]; 3],
}

const _: () = assert!(std::mem::size_of::<Tri4>() == 144);

impl Tri4 {
    /// Packs at most four triangles (more is a bug in the caller).
    pub fn pack(tris: &[[Vec3; 3]]) -> Tri4 {
        assert!(tris.len() <= LANES, "a leaf of more than four triangles");
        let mut out = Tri4::default();
        for (lane, t) in tris.iter().enumerate() {
            for (corner, p) in t.iter().enumerate() {
                for axis in 0..3 {
                    out.v[corner][axis][lane] = p[axis];
                }
            }
        }
        out
    }

    /// The corners' coordinates on `axis` relative to the origin's, as `intersect` forms them
    /// (`a - origin`, component by component).
    #[inline(always)]
    fn rel(&self, corner: usize, axis: usize, origin: f64) -> [f64; LANES] {
        self.v[corner][axis].map(|x| x as f64 - origin)
    }

    /// The nearest of the first `count` triangles the ray crosses with `tmin < t < tmax`: its
    /// lane, `t` and barycentric weights; on a tie the lower lane, as testing them in turn
    /// would give.
    #[inline(always)]
    pub fn nearest(
        &self,
        count: usize,
        origin: [f64; 3],
        s: &Shear,
        tmin: f64,
        tmax: f64,
    ) -> Option<(usize, f64, DVec3)> {
        let mut best = None;
        let mut tmax = tmax;
        self.crossings(count, origin, s, |lane, u, v, w| {
            if let Some((t, bary)) = solve(u, v, w, s, lane, self, origin, tmin, tmax) {
                tmax = t;
                best = Some((lane, t, bary));
            }
        });
        best
    }

    /// Calls `f(lane, t, bary)` for each of the first `count` triangles the ray crosses with
    /// `tmin < t < tmax`, in lane order.
    #[inline(always)]
    pub fn each(
        &self,
        count: usize,
        origin: [f64; 3],
        s: &Shear,
        tmin: f64,
        tmax: f64,
        mut f: impl FnMut(usize, f64, DVec3),
    ) {
        self.crossings(count, origin, s, |lane, u, v, w| {
            if let Some((t, bary)) = solve(u, v, w, s, lane, self, origin, tmin, tmax) {
                f(lane, t, bary);
            }
        });
    }

    /// A corner's x and y in the ray's sheared frame, as `intersect` computes them.
    #[inline(always)]
    fn sheared(&self, corner: usize, o: [f64; 3], s: &Shear) -> ([f64; LANES], [f64; LANES]) {
        let px = self.rel(corner, s.kx, o[s.kx]);
        let py = self.rel(corner, s.ky, o[s.ky]);
        let pz = self.rel(corner, s.kz, o[s.kz]);
        let mut x = [0.0; LANES];
        let mut y = [0.0; LANES];
        for l in 0..LANES {
            x[l] = px[l] - s.sx * pz[l];
            y[l] = py[l] - s.sy * pz[l];
        }
        (x, y)
    }

    /// The lanes whose edge functions put the ray's line inside the triangle (all of one
    /// sign, as `intersect` accepts), with the edge functions.
    #[inline(always)]
    fn crossings(
        &self,
        count: usize,
        o: [f64; 3],
        s: &Shear,
        mut f: impl FnMut(usize, f64, f64, f64),
    ) {
        let (ax, ay) = self.sheared(0, o, s);
        let (bx, by) = self.sheared(1, o, s);
        let (cx, cy) = self.sheared(2, o, s);
        let mut u = [0.0; LANES];
        let mut v = [0.0; LANES];
        let mut w = [0.0; LANES];
        let mut inside = [false; LANES];
        for l in 0..LANES {
            u[l] = cx[l] * by[l] - cy[l] * bx[l];
            v[l] = ax[l] * cy[l] - ay[l] * cx[l];
            w[l] = bx[l] * ay[l] - by[l] * ax[l];
            let neg = (u[l] < 0.0) | (v[l] < 0.0) | (w[l] < 0.0);
            let pos = (u[l] > 0.0) | (v[l] > 0.0) | (w[l] > 0.0);
            inside[l] = !(neg & pos);
        }
        for l in 0..count.min(LANES) {
            if inside[l] {
                f(l, u[l], v[l], w[l]);
            }
        }
    }
}

/// The rest of `intersect` for one lane that passed the edge test.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn solve(
    u: f64,
    v: f64,
    w: f64,
    s: &Shear,
    lane: usize,
    tri: &Tri4,
    o: [f64; 3],
    tmin: f64,
    tmax: f64,
) -> Option<(f64, DVec3)> {
    let det = u + v + w;
    if det == 0.0 {
        return None;
    }
    let z = |corner: usize| s.sz * (tri.v[corner][s.kz][lane] as f64 - o[s.kz]);
    let t = (u * z(0) + v * z(1) + w * z(2)) / det;
    if !(t > tmin && t < tmax) {
        return None;
    }
    Some((t, DVec3::new(u, v, w) / det))
}

#[cfg(test)]
mod tests {
    use super::super::triangle::intersect;
    use super::*;

    /// Random-ish triangles and rays: every lane's answer equals `intersect`'s, bit for bit.
    #[test]
    fn lanes_agree_with_the_single_triangle_test() {
        let mut seed = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        let mut hits = 0;
        for _ in 0..2000 {
            let tris: Vec<[Vec3; 3]> = (0..4)
                .map(|_| {
                    let c = Vec3::new(next() as f32, next() as f32, next() as f32);
                    [0, 1, 2]
                        .map(|_| c + Vec3::new(next() as f32, next() as f32, next() as f32) * 0.5)
                })
                .collect();
            let origin = DVec3::new(next(), next(), next()) * 3.0;
            // Aimed near one of the triangles, so most rays hit something.
            let [a, b, c] = tris[(next().abs() * 3.99) as usize].map(|p| p.as_dvec3());
            let target = (a + b + c) / 3.0 + DVec3::new(next(), next(), next()) * 0.05;
            let dir = (target - origin).normalize();
            let shear = Shear::new(dir);
            for count in 1..=4 {
                let block = Tri4::pack(&tris[..count]);
                let mut want = None;
                let mut tmax = f64::INFINITY;
                for (lane, t) in tris[..count].iter().enumerate() {
                    let [a, b, c] = t.map(|p| p.as_dvec3());
                    if let Some((t, bary)) = intersect(origin, &shear, a, b, c, 0.0, tmax) {
                        tmax = t;
                        want = Some((lane, t, bary));
                    }
                }
                let got = block.nearest(count, origin.to_array(), &shear, 0.0, f64::INFINITY);
                assert_eq!(got, want);
                hits += got.is_some() as usize;
            }
        }
        assert!(hits > 2000, "the rays should hit often: {hits}");
    }
}
