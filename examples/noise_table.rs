//! Measures the table behind POV-Ray's value noise (`noise_generator` 1 and 2, and the vector
//! noise of its turbulence) from POV-Ray itself, and writes it as `src/scene/pattern/
//! noise_table.rs`.
//!
//! The noise is linear in the table (src/scene/pattern/noise.rs explains why), so POV-Ray's
//! values at a set of points, read back through `#debug`, determine it: the table is the least
//! squares solution of those linear equations. Lattice points see one row each, the other
//! points mix eight, and `vturbulence` with one octave (the vector noise) reaches the rows only
//! it uses. Each entry comes out within 1e-12 of a number of six significant digits, which is
//! what the table is, so the entries are rounded to that.
//!
//!     cargo run --release --example noise_table [-- --check]
//!
//! needs `povray` on the PATH. With `--check` it writes nothing and fails if the table in the
//! source differs from the one measured.

use std::fmt::Write as _;
use std::process::Command;

use glam::DVec3;
use prism::scene::pattern::noise::{self, TABLE_LEN};

/// A small deterministic stream of points (xorshift), so that the measurement repeats.
struct Points(u64);

impl Points {
    fn unit(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }

    fn point(&mut self, scale: f64) -> DVec3 {
        DVec3::new(self.unit(), self.unit(), self.unit()) * 2.0 * scale - scale
    }
}

enum Probe {
    /// `noise_generator 1` bozo: the lattice noise plus 0.5.
    Scalar(DVec3),
    /// `vturbulence` with one octave: the vector noise.
    Vector(DVec3),
}

fn main() -> Result<(), String> {
    let check = std::env::args().any(|a| a == "--check");
    let mut probes = Vec::new();
    for x in 0..16 {
        for y in 0..16 {
            for z in 0..4 {
                probes.push(Probe::Scalar(DVec3::new(
                    x as f64,
                    y as f64,
                    z as f64 - 2.0,
                )));
            }
        }
    }
    let mut rng = Points(0x9E37_79B9_7F4A_7C15);
    for _ in 0..1500 {
        probes.push(Probe::Scalar(rng.point(40.0)));
    }
    for _ in 0..1500 {
        probes.push(Probe::Vector(rng.point(40.0)));
    }

    let mut pov = String::from(
        "#declare N = function { pattern { bozo noise_generator 1 } }\n\
         #macro S(X, Y, Z) #debug concat(str(N(X, Y, Z), 0, 17), \"\\n\") #end\n\
         #macro V(X, Y, Z) #debug concat(vstr(3, vturbulence(2, 0.5, 1, <X, Y, Z>), \" \", 0, 17), \"\\n\") #end\n",
    );
    for p in &probes {
        let (m, q) = match p {
            Probe::Scalar(q) => ("S", q),
            Probe::Vector(q) => ("V", q),
        };
        writeln!(pov, "{m}({:.17e}, {:.17e}, {:.17e})", q.x, q.y, q.z).unwrap();
    }
    let dir = std::env::temp_dir().join(format!("prism-noise-table-{}", std::process::id()));
    std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    let scene = dir.join("probe.pov");
    std::fs::write(&scene, pov).map_err(|e| e.to_string())?;
    let out = Command::new("povray")
        .arg(format!("+I{}", scene.display()))
        .args(["+W1", "+H1", "-D", "-V", "+GD", "-GR", "-GS", "-GW", "-O-"])
        .current_dir(&dir)
        .output()
        .map_err(|e| format!("cannot run povray: {e}"))?;
    let _ = std::fs::remove_dir_all(&dir);
    let text =
        String::from_utf8_lossy(&out.stderr).into_owned() + &String::from_utf8_lossy(&out.stdout);
    let values: Vec<Vec<f64>> = text
        .lines()
        .filter_map(|l| {
            let v: Result<Vec<f64>, _> = l.split_whitespace().map(str::parse).collect();
            v.ok().filter(|v| v.len() == 1 || v.len() == 3)
        })
        .collect();
    if values.len() != probes.len() {
        return Err(format!(
            "povray printed {} values for {} probes:\n{text}",
            values.len(),
            probes.len()
        ));
    }

    // The linear equations: each row's coefficients are the noise of the unit tables.
    let unit = |i: usize| {
        let mut t = [0.0; TABLE_LEN];
        t[i] = 1.0;
        t
    };
    let units: Vec<[f64; TABLE_LEN]> = (0..TABLE_LEN).map(unit).collect();
    let mut rows: Vec<(Vec<f64>, f64)> = Vec::new();
    for (p, v) in probes.iter().zip(&values) {
        match p {
            Probe::Scalar(q) => {
                // A clamped value says nothing exact.
                if v[0] <= 0.0 || v[0] >= 1.0 {
                    continue;
                }
                let a = units.iter().map(|u| noise::lattice_with(u, *q)).collect();
                rows.push((a, v[0] - 0.5));
            }
            Probe::Vector(q) => {
                let cols: Vec<DVec3> = units.iter().map(|u| noise::vector_with(u, *q)).collect();
                for k in 0..3 {
                    rows.push((cols.iter().map(|c| c[k]).collect(), v[k]));
                }
            }
        }
    }
    let table = least_squares(&rows)?;
    let mut worst = 0.0f64;
    let mut rounded = [0.0; TABLE_LEN];
    for (r, &t) in rounded.iter_mut().zip(&table) {
        *r = format!("{t:.5e}")
            .parse::<f64>()
            .map_err(|e| e.to_string())?;
        worst = worst.max((*r - t).abs());
    }
    if worst > 1e-9 {
        return Err(format!(
            "the fit is {worst:e} from six-digit numbers: not the table"
        ));
    }
    let residual = rows
        .iter()
        .map(|(a, b)| (a.iter().zip(&rounded).map(|(x, y)| x * y).sum::<f64>() - b).abs())
        .fold(0.0, f64::max);
    println!(
        "{} equations from {} probes; fit within {worst:.1e} of six digits; worst residual {residual:.1e}",
        rows.len(),
        probes.len()
    );

    let mut src = String::from(
        "//! The table behind POV-Ray's value noise, as `examples/noise_table.rs` measured it from\n\
         //! POV-Ray 3.7 (`cargo run --release --example noise_table` writes this file again).\n\n\
         #[rustfmt::skip]\n         pub(super) const VALUES: [f64; super::noise::TABLE_LEN] = [\n",
    );
    for chunk in rounded.chunks(6) {
        let line: Vec<String> = chunk.iter().map(|v| format!("{v:?}")).collect();
        writeln!(src, "    {},", line.join(", ")).unwrap();
    }
    src.push_str("];\n");
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/src/scene/pattern/noise_table.rs"
    );
    if check {
        // The numbers, whatever the layout (rustfmt's or this program's).
        let old = std::fs::read_to_string(path).map_err(|e| e.to_string())?;
        let body = old.split_once("= [").map_or("", |(_, b)| b);
        let old: Vec<f64> = body
            .split(|c: char| c == ',' || c == ']' || c.is_whitespace())
            .filter_map(|w| w.parse().ok())
            .collect();
        if old != rounded {
            return Err("the table in the source is not the one POV-Ray gives".into());
        }
        println!("{path} matches POV-Ray");
    } else {
        std::fs::write(path, src).map_err(|e| e.to_string())?;
        println!("wrote {path}");
    }
    Ok(())
}

/// The least squares solution of the equations `a · x = b`, through the normal equations.
fn least_squares(rows: &[(Vec<f64>, f64)]) -> Result<Vec<f64>, String> {
    let n = TABLE_LEN;
    let mut m = vec![vec![0.0; n + 1]; n];
    for (a, b) in rows {
        let nz: Vec<usize> = (0..n).filter(|&i| a[i] != 0.0).collect();
        for &i in &nz {
            for &j in &nz {
                m[i][j] += a[i] * a[j];
            }
            m[i][n] += a[i] * b;
        }
    }
    for col in 0..n {
        let pivot = (col..n)
            .max_by(|&x, &y| m[x][col].abs().total_cmp(&m[y][col].abs()))
            .unwrap_or(col);
        if m[pivot][col].abs() < 1e-12 {
            return Err(format!("no probe reaches table entry {col}"));
        }
        m.swap(col, pivot);
        let pivot_row = m[col].clone();
        for (r, row) in m.iter_mut().enumerate() {
            if r != col {
                let f = row[col] / pivot_row[col];
                if f != 0.0 {
                    for (x, p) in row[col..].iter_mut().zip(&pivot_row[col..]) {
                        *x -= f * p;
                    }
                }
            }
        }
    }
    Ok((0..n).map(|i| m[i][n] / m[i][i]).collect())
}
