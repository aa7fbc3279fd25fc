//! Prism's noise against POV-Ray's: tests/noise/probe.out holds what POV-Ray 3.7 gives at the
//! points tests/noise/probe.pov lists (recorded by tests/noise/record.sh): scalar noise for
//! each `noise_generator`, read through a `bozo` pattern function, and the vector turbulence
//! of `vturbulence` at several octaves, lambdas and omegas.

use glam::DVec3;
use prism::scene::pattern::noise::{self, Generator, Octaves};

const RECORDED: &str = include_str!("noise/probe.out");

fn numbers(s: &str) -> Vec<f64> {
    s.split_whitespace()
        .map(|w| w.parse().unwrap_or_else(|_| panic!("not a number: {w}")))
        .collect()
}

#[test]
fn scalar_noise_matches_povray_for_every_generator() {
    let mut seen = [0; 3];
    let mut worst = 0.0f64;
    for line in RECORDED.lines().filter(|l| l.starts_with("S ")) {
        let v = numbers(&line[2..]);
        let g = Generator::from_number(v[0]).expect("generator 1..3");
        let p = DVec3::new(v[1], v[2], v[3]);
        let n = noise::noise(p, g);
        let err = (n - v[4]).abs();
        // POV-Ray prints 15 decimals; far points (3000) lose a few bits to the cell offset.
        assert!(err < 1e-11, "{g:?} at {p}: Prism {n}, POV-Ray {}", v[4]);
        worst = worst.max(err);
        seen[v[0] as usize - 1] += 1;
    }
    assert!(
        seen.iter().all(|&n| n >= 90),
        "probes per generator: {seen:?}"
    );
    assert!(worst < 1e-11);
}

#[test]
fn vector_turbulence_matches_povray() {
    let lines: Vec<&str> = RECORDED.lines().collect();
    let mut count = 0;
    for pair in lines.windows(2).filter(|w| w[0].starts_with("V ")) {
        let a = numbers(&pair[0][2..]);
        let want = numbers(pair[1]);
        let oct = Octaves::new(a[0], a[2], a[1]);
        let p = DVec3::new(a[3], a[4], a[5]);
        let got = oct.vector(p);
        for k in 0..3 {
            assert!(
                (got[k] - want[k]).abs() < 1e-11,
                "{oct:?} at {p}: Prism {got}, POV-Ray {want:?}"
            );
        }
        count += 1;
    }
    assert_eq!(count, 100);
}
