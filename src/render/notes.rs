//! What a render has to say about the scene once it is done: an isosurface whose
//! `max_gradient` turned out too low (it may have holes) or far too high (it renders slower than
//! it need), judged as POV-Ray judges it at the end of a render, from the steepest slope its
//! rays met.

use std::sync::Arc;

use crate::diag::{Code, Diagnostic};
use crate::geometry::Shape;
use crate::geometry::isosurface::Isosurface;
use crate::scene::{Geometry, Object, Scene};

/// The warnings about the scene's isosurfaces, one per isosurface written (its copies share
/// what their rays met).
pub fn after_render(scene: &Scene) -> Vec<Diagnostic> {
    let mut seen: Vec<*const crate::geometry::isosurface::Gradients> = Vec::new();
    let mut out = Vec::new();
    let mut visit = |o: &Object, iso: &Isosurface| {
        let key = Arc::as_ptr(&iso.gradients);
        if seen.contains(&key) {
            return;
        }
        seen.push(key);
        if let Some(d) = gradient_note(iso) {
            out.push(d.at(o.source.0, "this isosurface"));
        }
    };
    for o in &scene.objects {
        walk(o, &mut visit);
    }
    out
}

fn walk(o: &Object, f: &mut dyn FnMut(&Object, &Isosurface)) {
    match &o.geometry {
        Geometry::Shape(Shape::Isosurface(i)) => f(o, i),
        Geometry::Shape(_) => {}
        Geometry::Csg(_, children) => {
            for c in children {
                walk(c, f);
            }
        }
    }
}

/// POV-Ray's rule: the slope found against the `max_gradient` given.
fn gradient_note(iso: &Isosurface) -> Option<Diagnostic> {
    if iso.evaluate.is_some() {
        return None;
    }
    let (found, given) = (iso.gradients.seen(), iso.max_gradient);
    if found <= 1e-10 || given <= 1e-10 {
        return None;
    }
    let (diff, ratio) = (given - found, (given / found).abs());
    let holes = (ratio <= 0.9 && diff <= -0.5) || ((ratio <= 0.95 || diff <= -0.1) && given < 10.0);
    let slower = diff >= 10.0 || (ratio >= 1.1 && diff >= 0.5);
    // POV-Ray prints the values in single precision.
    let (found, given) = (found as f32, given as f32);
    if holes {
        Some(
            Diagnostic::warning(
                Code::RenderMaxGradient,
                format!(
                    "the steepest gradient found was {found:.3}, but the isosurface's \
                     max_gradient is {given:.3}: it may have holes"
                ),
            )
            .help(format!(
                "raise its max_gradient to {found:.3} or a little more"
            )),
        )
    } else if slower {
        Some(
            Diagnostic::warning(
                Code::RenderMaxGradient,
                format!(
                    "the steepest gradient found was {found:.3}, but the isosurface's \
                     max_gradient is {given:.3}: it renders slower than it need"
                ),
            )
            .help(format!("lower its max_gradient to about {found:.3}")),
        )
    } else {
        None
    }
}
