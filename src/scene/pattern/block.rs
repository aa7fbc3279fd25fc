//! The patterns whose value is an entry's index: `checker`, `hexagon`, `brick`, `square`,
//! `triangular` and `cubic`. Each takes a list of colours, pigments, normals or textures, and
//! has POV-Ray's colours when given none.

use glam::DVec3;

use crate::scene::colour::Rgbft;

/// POV-Ray 3.7 nudges coordinates by 1e-10 so a surface at an integer (a floor at y = 0) does
/// not flicker between cells from rounding.
const NUDGE: f64 = 1e-10;

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Block {
    /// Parity of floor(x) + floor(y) + floor(z); even picks the first entry.
    Checker,
    /// Hexagons of side 1 in the x-z plane, three entries.
    Hexagon,
    /// Bricks of `size` with `mortar` between them: entry 0 is the mortar, 1 the brick.
    Brick { size: DVec3, mortar: f64 },
    /// Unit squares in the x-z plane, four entries in a 2×2 repeat.
    Square,
    /// Equilateral triangles of side 1 in the x-z plane, six entries around each vertex.
    Triangular,
    /// The six pyramids from the origin through the faces of a cube: +x, +y, +z, -x, -y, -z.
    Cubic,
}

impl Block {
    /// Which entry applies at `p` (pattern space).
    pub fn select(self, p: DVec3) -> usize {
        match self {
            Block::Checker => {
                let s = (p.x + NUDGE).floor() + (p.y + NUDGE).floor() + (p.z + NUDGE).floor();
                (s.rem_euclid(2.0) != 0.0) as usize
            }
            Block::Hexagon => hexagon(p.x, p.z),
            Block::Brick { size, mortar } => brick(p, size, mortar),
            Block::Square => {
                let odd = |v: f64| v.floor().rem_euclid(2.0) != 0.0;
                match (odd(p.x), odd(p.z)) {
                    (false, false) => 0,
                    (false, true) => 1,
                    (true, true) => 2,
                    (true, false) => 3,
                }
            }
            Block::Triangular => triangular(p.x, p.z),
            Block::Cubic => cubic(p),
        }
    }

    pub fn entries(self) -> usize {
        match self {
            Block::Checker | Block::Brick { .. } => 2,
            Block::Hexagon => 3,
            Block::Square => 4,
            Block::Triangular | Block::Cubic => 6,
        }
    }

    /// POV-Ray's colours when the pattern is given none.
    pub fn default_colours(self) -> Vec<Rgbft> {
        let rgb = |r, g, b| Rgbft::rgb(DVec3::new(r, g, b));
        let six = vec![
            rgb(1.0, 0.0, 0.0),
            rgb(0.0, 1.0, 0.0),
            rgb(0.0, 0.0, 1.0),
            rgb(1.0, 1.0, 0.0),
            rgb(0.0, 1.0, 1.0),
            rgb(1.0, 0.0, 1.0),
        ];
        match self {
            Block::Checker => vec![rgb(0.0, 0.0, 1.0), rgb(0.0, 1.0, 0.0)],
            Block::Hexagon => vec![rgb(0.0, 0.0, 1.0), rgb(0.0, 1.0, 0.0), rgb(1.0, 0.0, 0.0)],
            Block::Brick { .. } => vec![rgb(0.5, 0.5, 0.5), rgb(0.6, 0.15, 0.15)],
            Block::Square => six[..4].to_vec(),
            Block::Triangular | Block::Cubic => six,
        }
    }
}

/// The hexagon (0, 1 or 2) holding (x, z): regular hexagons of circumradius 1 centred on the
/// lattice i·(1.5, √3/2) + j·(0, √3), coloured (j − i) mod 3; the one at the origin is 0.
fn hexagon(x: f64, z: f64) -> usize {
    let h = 3f64.sqrt() / 2.0;
    // Lattice coordinates of the point, then the nearest of the candidate centres around it.
    let fi = x / 1.5;
    let fj = (z - fi * h) / (2.0 * h);
    let (i0, j0) = (fi.floor() as i64, fj.floor() as i64);
    let mut best = (f64::INFINITY, 0i64, 0i64);
    for di in -1..=2 {
        for dj in -1..=2 {
            let (i, j) = (i0 + di, j0 + dj);
            let cx = 1.5 * i as f64;
            let cz = h * i as f64 + 2.0 * h * j as f64;
            let d = (x - cx).powi(2) + (z - cz).powi(2);
            if d < best.0 {
                best = (d, i, j);
            }
        }
    }
    (best.2 - best.1).rem_euclid(3) as usize
}

/// POV-Ray's brick: 0 in the mortar, 1 in a brick. Mortar fills the top `mortar` of each cell
/// on every axis; odd rows shift by half a brick in x, even rows in z.
fn brick(p: DVec3, size: DVec3, mortar: f64) -> usize {
    // POV-Ray nudges the point by 1e-10, as for checker.
    let p = p + DVec3::splat(1e-10);
    let m = |v: f64, s: f64| v - s * (v / s).floor();
    let row = (p.y / size.y).floor();
    if p.y - row * size.y >= size.y - mortar {
        return 0;
    }
    let (mut x, mut z) = (p.x, p.z);
    if row.rem_euclid(2.0) != 0.0 {
        x += size.x / 2.0;
    } else {
        z += size.z / 2.0;
    }
    if m(x, size.x) >= size.x - mortar || m(z, size.z) >= size.z - mortar {
        0
    } else {
        1
    }
}

/// The triangle (0..5) holding (x, z): triangles of side 1, the six around a vertex numbered
/// counter-clockwise, in POV-Ray's arrangement.
fn triangular(x: f64, z: f64) -> usize {
    let s3 = 3f64.sqrt();
    let mut xs = x - 3.0 * (x / 3.0).floor();
    let mut zs = z - s3 * (z / s3).floor();
    let a = xs.floor();
    xs -= a;
    let b = zs >= s3 / 2.0;
    if b {
        zs = s3 - zs;
    }
    let k = 1.0 - xs;
    let ans: f64 = if xs != 0.0 && k != 0.0 {
        let c = (zs / xs < s3) as u8 + 2 * (zs / k < s3) as u8;
        match c {
            3 => 0.0,
            2 => 1.0,
            _ => 3.0,
        }
    } else {
        1.0
    };
    let ans = if ans as i64 % 2 == 1 {
        (ans + 2.0 * a) % 6.0
    } else {
        (6.0 + ans - 2.0 * a) % 6.0
    };
    let ans = if b { 5.0 - ans } else { ans };
    ans as usize
}

/// The face of the cube around the origin that `p` looks through.
fn cubic(p: DVec3) -> usize {
    let (ax, ay, az) = (p.x.abs(), p.y.abs(), p.z.abs());
    if p.x >= 0.0 && p.x >= ay && p.x >= az {
        0
    } else if p.y >= 0.0 && p.y >= ax && p.y >= az {
        1
    } else if p.z >= 0.0 && p.z >= ax && p.z >= ay {
        2
    } else if p.x < 0.0 && p.x <= -ay && p.x <= -az {
        3
    } else if p.y < 0.0 && p.y <= -ax && p.y <= -az {
        4
    } else {
        5
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn checker_cell_at_origin_is_the_first_colour() {
        let c = Block::Checker;
        assert_eq!(c.select(DVec3::new(0.5, 0.0, 0.5)), 0);
        assert_eq!(c.select(DVec3::new(1.5, 0.0, 0.5)), 1);
        assert_eq!(c.select(DVec3::new(-0.5, 0.0, 0.5)), 1);
        // A hit on plane y = 0 computed as y = -1e-17 stays in the cell above.
        assert_eq!(c.select(DVec3::new(0.5, -1e-17, 0.5)), 0);
        assert_eq!(c.select(DVec3::new(0.5, -1e-9, 0.5)), 1);
    }

    #[test]
    fn hexagons_are_coloured_as_pov_ray_colours_them() {
        let h = |x, z| Block::Hexagon.select(DVec3::new(x, 7.0, z));
        // The cell at the origin, its corners at (±1, 0) and flat sides at z = ±√3/2.
        assert_eq!(h(0.0, 0.0), 0);
        assert_eq!(h(0.95, 0.0), 0);
        assert_eq!(h(0.0, 0.85), 0);
        assert_eq!(h(0.0, 3f64.sqrt()), 1);
        assert_eq!(h(1.5, 3f64.sqrt() / 2.0), 2);
        assert_eq!(h(0.0, 0.9), 1);
        assert_eq!(h(1.5, -3f64.sqrt() / 2.0), 1);
    }

    #[test]
    fn bricks_have_mortar_on_top_and_alternate_rows() {
        let b = |x, y, z| {
            Block::Brick {
                size: DVec3::new(8.0, 3.0, 4.5),
                mortar: 0.5,
            }
            .select(DVec3::new(x, y, z))
        };
        assert_eq!(b(1.0, 1.0, 1.0), 1);
        assert_eq!(b(1.0, 2.6, 1.0), 0); // the top half-unit of the row
        // Row 0 shifts z by half a brick: mortar where z + 2.25 is in 4.0..4.5.
        assert_eq!(b(1.0, 1.0, 1.9), 0);
        assert_eq!(b(1.0, 1.0, 1.7), 1);
        // Row 1 shifts x by 4: mortar where x + 4 is in 7.5..8.
        assert_eq!(b(3.6, 4.0, 1.0), 0);
        assert_eq!(b(3.4, 4.0, 1.0), 1);
        // Mortar is closed below, open above: x = 7.5 is mortar, x = 8 is brick (row 0, no shift).
        assert_eq!(b(7.5, 1.0, 1.0), 0);
        assert_eq!(b(8.0, 1.0, 1.0), 1);
        // Points are nudged by 1e-10 first (measured on POV-Ray): y = -0.99e-10 is row 0.
        assert_eq!(b(1.0, -0.99e-10, 1.0), 1);
        assert_eq!(b(1.0, -1.01e-10, 1.0), 0);
        assert_eq!(b(7.5 - 1.01e-10, 1.0, 1.0), 1);
        assert_eq!(b(7.5 - 0.99e-10, 1.0, 1.0), 0);
    }

    #[test]
    fn squares_cubes_and_triangles_use_every_entry() {
        let mut seen = [[false; 6]; 3];
        for i in 0..400 {
            let p = DVec3::new(
                (i % 20) as f64 * 0.29 - 3.0,
                (i / 20) as f64 * 0.31 - 3.0,
                (i % 7) as f64 * 0.41 - 1.4,
            );
            seen[0][Block::Square.select(p)] = true;
            seen[1][Block::Triangular.select(p)] = true;
            seen[2][Block::Cubic.select(p)] = true;
        }
        assert!(seen[0][..4].iter().all(|&s| s));
        assert!(seen[1].iter().all(|&s| s));
        assert!(seen[2].iter().all(|&s| s));
    }
}
