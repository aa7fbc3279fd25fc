//! The primitive shapes: each one entry of the object registry, with the reader of its
//! arguments, and the flags it takes among its modifiers. A new shape is an entry here and its
//! geometry in `geometry/` (a `Primitive`, listed in `geometry/shape.rs`).

use glam::DVec3;

use super::super::{EResult, Evaluator};
use super::object::{ObjectEntry, ObjectOrLight};
use crate::diag::SourceRef;
use crate::diag::{Code, Diagnostic};
use crate::geometry::blob::Component;
use crate::geometry::polygon::PolygonError;
use crate::geometry::polynomial;
use crate::geometry::prism::{Spline, Sweep};
use crate::geometry::sor::SorError;
use crate::geometry::{
    Blob, BoxShape, Cone, Disc, Lathe, Plane, Poly, Polygon, Prism, Quadric, Shape, Sor, Sphere,
    Superellipsoid, Torus, Triangle,
};
use crate::lang::ast::{Block, Element, Expr};
use crate::math::Aabb;
use crate::scene::{CsgOp, Geometry, Object};

/// The primitive shapes. `--stats` counts their tests by `Shape::NAMES` (a cylinder as a cone).
pub(super) const SHAPES: &[ObjectEntry] = &[
    ObjectEntry::new("sphere", |ev, b| ev.primitive(b, sphere)),
    ObjectEntry::new("plane", |ev, b| ev.primitive(b, plane)),
    ObjectEntry::new("quadric", |ev, b| ev.primitive(b, quadric)),
    ObjectEntry::new("poly", |ev, b| ev.primitive(b, poly)),
    ObjectEntry::new("cubic", |ev, b| ev.primitive(b, poly)),
    ObjectEntry::new("quartic", |ev, b| ev.primitive(b, poly)),
    ObjectEntry::new("prism", |ev, b| ev.primitive(b, prism)),
    ObjectEntry::new("lathe", |ev, b| ev.primitive(b, lathe)),
    ObjectEntry::new("sor", |ev, b| ev.primitive(b, sor)),
    ObjectEntry::new("sphere_sweep", |ev, b| ev.primitive(b, sphere_sweep)),
    ObjectEntry::new("blob", |ev, b| ev.primitive(b, blob)),
    ObjectEntry::new("superellipsoid", |ev, b| ev.primitive(b, superellipsoid)),
    ObjectEntry::new("polygon", |ev, b| ev.primitive(b, polygon)),
    ObjectEntry::new("height_field", |ev, b| {
        ev.primitive(b, |ev, b| ev.height_field(b))
    }),
    ObjectEntry::new("julia_fractal", |ev, b| ev.primitive(b, julia)),
    ObjectEntry::new("bicubic_patch", |ev, b| ev.primitive(b, bicubic)),
    ObjectEntry::new("isosurface", |ev, b| ev.primitive(b, isosurface)),
    ObjectEntry::new("ovus", |ev, b| ev.primitive(b, ovus)),
    ObjectEntry::new("box", |ev, b| ev.primitive(b, box_shape)),
    ObjectEntry::new("cylinder", |ev, b| ev.primitive(b, cylinder)),
    ObjectEntry::new("cone", |ev, b| ev.primitive(b, cone)),
    ObjectEntry::new("torus", |ev, b| ev.primitive(b, torus)),
    ObjectEntry::new("disc", |ev, b| ev.primitive(b, disc)),
    ObjectEntry::new("triangle", |ev, b| ev.primitive(b, triangle)),
    ObjectEntry::new("smooth_triangle", |ev, b| ev.primitive(b, triangle)),
    // Text reads a font: its reader is build/text.rs.
    ObjectEntry::new("text", |ev, b| ev.text_block(b)),
    // A mesh reads its own block: its lists have a fast path of their own.
    ObjectEntry::new("mesh", |ev, b| {
        ev.count_object(b.span)?;
        Ok(ObjectOrLight::Object(Box::new(ev.mesh_block(b)?)))
    }),
    ObjectEntry::new("mesh2", |ev, b| {
        ev.count_object(b.span)?;
        Ok(ObjectOrLight::Object(Box::new(ev.mesh2_block(b)?)))
    }),
];

/// The words a shape takes among its modifiers (anywhere after its arguments, as POV-Ray
/// reads them), each setting the flag on the shapes that have it: false for any other.
type SetFlag = fn(&mut Shape) -> bool;

/// See `set_shape_flag`.
const SHAPE_FLAGS: &[(&str, SetFlag)] = &[
    ("open", |s| match s {
        Shape::Cone(c) => {
            c.open = true;
            true
        }
        Shape::Prism(p) => {
            std::sync::Arc::make_mut(p).open = true;
            true
        }
        Shape::Sor(s) => {
            std::sync::Arc::make_mut(s).open = true;
            true
        }
        Shape::Isosurface(i) => {
            std::sync::Arc::make_mut(i).open = true;
            true
        }
        _ => false,
    }),
    // The careful root finder is the only one.
    ("sturm", |s| {
        matches!(
            s,
            Shape::Torus(_)
                | Shape::Poly(_)
                | Shape::Prism(_)
                | Shape::Lathe(_)
                | Shape::Sor(_)
                | Shape::Blob(_)
                | Shape::Ovus(_)
        )
    }),
    // A smooth triangle or mesh says so before its modifiers; this is for the shapes that take
    // it as a flag.
    ("smooth", |_| false),
];

/// Whether `name` is a flag some shape takes.
pub(super) fn is_shape_flag(name: &str) -> bool {
    SHAPE_FLAGS.iter().any(|(k, _)| *k == name)
}

/// Sets the flag `name` on the object's shape: false where the shape does not take it.
pub(super) fn set_shape_flag(geometry: &mut Geometry, name: &str) -> bool {
    match geometry {
        Geometry::Shape(s) => SHAPE_FLAGS.iter().any(|(k, set)| *k == name && set(s)),
        _ => false,
    }
}

/// Reads a shape's arguments, before its modifiers.
type Arguments = fn(&mut Evaluator<'_>, &Block) -> EResult<Geometry>;

impl Evaluator<'_> {
    /// A primitive: its arguments, then the modifiers every object takes.
    fn primitive(&mut self, b: &Block, arguments: Arguments) -> EResult<ObjectOrLight> {
        self.count_object(b.span)?;
        let obj = self.in_block(b, |ev| {
            let mut obj = Object::new(arguments(ev, b)?, SourceRef(b.span));
            ev.object_modifiers(&mut obj, b.keyword.name)?;
            Ok(obj)
        })?;
        Ok(ObjectOrLight::Object(Box::new(obj)))
    }
}

fn sphere(ev: &mut Evaluator<'_>, _: &Block) -> EResult<Geometry> {
    let c = ev.expect_vector("the sphere's centre")?;
    ev.skip_comma()?;
    let r = ev.expect_float("the sphere's radius")?;
    Ok(Geometry::Shape(Shape::Sphere(Sphere::new(c, r))))
}

fn plane(ev: &mut Evaluator<'_>, _: &Block) -> EResult<Geometry> {
    let e = ev.expect_expr("the plane's normal", "y or <0, 1, 0>")?;
    let n = ev.vector(&e, "the plane's normal")?;
    ev.skip_comma()?;
    let d = ev.expect_float("the plane's distance from the origin")?;
    let plane = Plane::new(n, d).ok_or_else(|| {
        Diagnostic::error(
            Code::EvalPlaneNormal,
            "a plane's normal cannot be <0, 0, 0>",
        )
        .at(e.span(), "zero normal")
        .help("give the direction the plane faces, like y")
    })?;
    Ok(Geometry::Shape(Shape::Plane(plane)))
}

/// `quadric { <A, B, C>, <D, E, F>, <G, H, I>, J }`.
fn quadric(ev: &mut Evaluator<'_>, _: &Block) -> EResult<Geometry> {
    let square = ev.expect_vector("the squares' coefficients <A, B, C>")?;
    ev.skip_comma()?;
    let mixed = ev.expect_vector("the mixed terms' coefficients <D, E, F> (xy, xz, yz)")?;
    ev.skip_comma()?;
    let linear = ev.expect_vector("the linear coefficients <G, H, I>")?;
    ev.skip_comma()?;
    let constant = ev.expect_float("the constant J")?;
    Ok(Geometry::Shape(Shape::Quadric(Quadric {
        square,
        mixed,
        linear,
        constant,
    })))
}

/// `poly { order, <coefficients> }`, `cubic { <20 coefficients> }`, `quartic { <35> }`.
fn poly(ev: &mut Evaluator<'_>, b: &Block) -> EResult<Geometry> {
    let k = b.keyword.name;
    let order = match k {
        "cubic" => 3,
        "quartic" => 4,
        _ => {
            let e = ev.expect_expr("the polynomial's order", "5")?;
            let n = ev.float(&e, "the polynomial's order")?;
            if !(2.0..=f64::from(polynomial::MAX_ORDER)).contains(&n) || n.fract() != 0.0 {
                return Err(Diagnostic::error(
                    Code::EvalDegenerateShape,
                    format!(
                        "a poly's order is a whole number from 2 to {}, found {n}",
                        polynomial::MAX_ORDER
                    ),
                )
                .at(e.span(), "this order"));
            }
            ev.skip_comma()?;
            n as u32
        }
    };
    let count = Poly::coefficient_count(order);
    let e = ev.expect_expr(
        "the polynomial's coefficients",
        "<1, 0, 0, 0, 2, 0, 0, 2, 0, -104, ...>",
    )?;
    // Longer than any vector: read component by component, as `matrix` reads its 12.
    let coefficients = match &*e {
        Expr::Vector(comps, _) => comps
            .iter()
            .map(|c| ev.float(c, "a coefficient"))
            .collect::<EResult<Vec<f64>>>()?,
        _ => vec![ev.float(&e, "the polynomial's coefficients")?],
    };
    let poly = Poly::new(order, &coefficients).ok_or_else(|| {
        Diagnostic::error(
            Code::EvalDegenerateShape,
            format!(
                "a {k} of order {order} has {count} coefficients, found {}",
                coefficients.len()
            ),
        )
        .at(e.span(), format!("{} coefficients", coefficients.len()))
        .help("POV-Ray orders them x⁴, x³y, x³z, x³, x²y², ... down to the constant")
    })?;
    // POV-Ray's `sturm` asks for the careful root finder Prism always uses.
    ev.take_flag("sturm")?;
    Ok(Geometry::Shape(Shape::Poly(std::sync::Arc::new(poly))))
}

/// The spline (and, for a prism, sweep) keywords before a prism's or a lathe's numbers, in any
/// order.
fn spline_and_sweep(ev: &mut Evaluator<'_>, sweeps: bool) -> EResult<(Spline, Sweep)> {
    let mut spline = Spline::Linear;
    let mut sweep = Sweep::Linear;
    loop {
        let found = [
            ("linear_spline", Some(Spline::Linear), None),
            ("quadratic_spline", Some(Spline::Quadratic), None),
            ("cubic_spline", Some(Spline::Cubic), None),
            ("bezier_spline", Some(Spline::Bezier), None),
            ("linear_sweep", None, Some(Sweep::Linear)),
            ("conic_sweep", None, Some(Sweep::Conic)),
        ]
        .into_iter()
        .filter(|(_, _, sw)| sweeps || sw.is_none())
        .find(|(k, ..)| matches!(ev.peek(), Ok(Some(Element::Keyword(w))) if w.name == *k));
        let Some((k, sp, sw)) = found else {
            return Ok((spline, sweep));
        };
        ev.take_flag(k)?;
        spline = sp.unwrap_or(spline);
        sweep = sw.unwrap_or(sweep);
    }
}

fn spline_name(spline: Spline) -> &'static str {
    match spline {
        Spline::Linear => "linear_spline",
        Spline::Quadratic => "quadratic_spline",
        Spline::Cubic => "cubic_spline",
        Spline::Bezier => "bezier_spline",
    }
}

/// A prism's, a lathe's or a sor's number of points: whole, at least `min`, and for a Bézier
/// spline a multiple of 4, as POV-Ray requires.
fn point_count(
    ev: &mut Evaluator<'_>,
    spline: Option<Spline>,
    min: usize,
    shape: &str,
    help: &str,
) -> EResult<usize> {
    let e = ev.expect_expr("the number of points", "5")?;
    let n = ev.float(&e, "the number of points")?;
    let bezier = spline == Some(Spline::Bezier);
    let whole = n.fract() == 0.0 && n >= min as f64 && n <= 1e7;
    if whole && (!bezier || n % 4.0 == 0.0) {
        return Ok(n as usize);
    }
    let want = if bezier {
        "a multiple of 4 points (each piece its own 4)".to_string()
    } else {
        format!("at least {min} points")
    };
    let what = match spline {
        Some(spline) => format!("{} {shape}", spline_name(spline)),
        None => shape.to_string(),
    };
    Err(Diagnostic::error(
        Code::EvalDegenerateShape,
        format!("a {what} takes {want}, found {n}"),
    )
    .at(e.span(), "this number of points")
    .help(help.to_string()))
}

/// `n` points `<a, b>`, each after an optional comma.
fn points_2d(ev: &mut Evaluator<'_>, n: usize, what: &str) -> EResult<Vec<glam::DVec2>> {
    let mut points = Vec::with_capacity(n);
    for _ in 0..n {
        ev.skip_comma()?;
        let p = ev.expect_vector(what)?;
        points.push(glam::DVec2::new(p.x, p.y));
    }
    Ok(points)
}

/// `blob { [threshold T] sphere { <c>, r, [strength] S } cylinder { <a>, <b>, r, [strength] S }
/// component S, r, <c> ... [sturm] [hierarchy] }`: the components come before the modifiers.
fn blob(ev: &mut Evaluator<'_>, b: &Block) -> EResult<Geometry> {
    let mut threshold = 1.0;
    let mut components = Vec::new();
    loop {
        match ev.peek()? {
            Some(Element::Keyword(k)) if k.name == "threshold" => {
                ev.advance();
                threshold = ev.expect_float("the blob's threshold")?;
            }
            Some(Element::Keyword(k)) if k.name == "component" => {
                ev.advance();
                let strength = ev.expect_float("the component's strength")?;
                ev.skip_comma()?;
                let radius = ev.expect_float("the component's radius")?;
                ev.skip_comma()?;
                let centre = ev.expect_vector("the component's centre")?;
                components.push(Component::sphere(centre, radius, strength));
            }
            Some(Element::Keyword(k)) if matches!(k.name, "sturm" | "hierarchy") => {
                ev.advance();
                if k.name == "hierarchy" {
                    ev.optional_float(1.0)?;
                }
            }
            Some(Element::Block(c)) if matches!(c.keyword.name, "sphere" | "cylinder") => {
                ev.advance();
                components.push(ev.blob_component(&c)?);
            }
            _ => break,
        }
    }
    let blob = Blob::new(components, threshold).ok_or_else(|| {
        Diagnostic::error(Code::EvalDegenerateShape, "a blob needs a component")
            .at(b.keyword.span, "this blob")
            .help("give it spheres or cylinders, like sphere { <0, 0, 0>, 1, strength 1 }")
    })?;
    Ok(Geometry::Shape(Shape::Blob(std::sync::Arc::new(blob))))
}

impl Evaluator<'_> {
    /// A blob's `sphere { }` or `cylinder { }` component, with its own transforms.
    fn blob_component(&mut self, b: &Block) -> EResult<Component> {
        self.in_block(b, |ev| {
            let mut c = if b.keyword.name == "sphere" {
                let centre = ev.expect_vector("the component's centre")?;
                ev.skip_comma()?;
                let radius = ev.expect_float("the component's radius")?;
                ev.skip_comma()?;
                ev.take_flag("strength")?;
                let strength = ev.expect_float("the component's strength")?;
                Component::sphere(centre, radius, strength)
            } else {
                let a = ev.expect_vector("the component's first end")?;
                ev.skip_comma()?;
                let e = ev.expect_expr("the component's second end", "<1, 0, 0>")?;
                let end = ev.vector(&e, "the component's second end")?;
                ev.skip_comma()?;
                let radius = ev.expect_float("the component's radius")?;
                ev.skip_comma()?;
                ev.take_flag("strength")?;
                let strength = ev.expect_float("the component's strength")?;
                Component::cylinder(a, end, radius, strength).ok_or_else(|| {
                    Diagnostic::error(
                        Code::EvalDegenerateShape,
                        "a blob's cylinder has both ends in one place",
                    )
                    .at(e.span(), "the same point as the first end")
                    .help("give the cylinder a length, or make it a sphere")
                })?
            };
            while let Some(el) = ev.next()? {
                match &el {
                    Element::Block(t) if t.keyword.name == "transform" => {
                        let t = ev.transform_block(t)?;
                        c.transform(&t);
                    }
                    Element::Block(t)
                        if matches!(
                            t.keyword.name,
                            "texture" | "pigment" | "normal" | "finish"
                        ) =>
                    {
                        ev.report(
                            Diagnostic::error(
                                Code::UnsupportedFeature,
                                "a texture on a blob's component is a POV-Ray feature Prism \
                                 does not support",
                            )
                            .at(t.keyword.span, "not supported")
                            .feature("blob component texture")
                            .help("give the texture to the whole blob"),
                        );
                    }
                    Element::Keyword(k) => match ev.transform_modifier(k)? {
                        Some(t) => c.transform(&t),
                        None => {
                            return Err(ev.unexpected(
                                &el,
                                b.keyword.name,
                                &["translate", "rotate", "scale", "matrix", "transform"],
                            ));
                        }
                    },
                    _ => {
                        return Err(ev.unexpected(
                            &el,
                            b.keyword.name,
                            &["translate", "rotate", "scale", "matrix", "transform"],
                        ));
                    }
                }
            }
            Ok(c)
        })
    }
}

/// `polygon { n, <p1>, <p2>, ... }` (2D points lie at z = 0).
fn polygon(ev: &mut Evaluator<'_>, b: &Block) -> EResult<Geometry> {
    let e = ev.expect_expr("the number of points", "4")?;
    let n = ev.float(&e, "the number of points")?;
    if n.fract() != 0.0 || !(3.0..=1e7).contains(&n) {
        return Err(Diagnostic::error(
            Code::EvalDegenerateShape,
            format!("a polygon takes at least 3 points, found {n}"),
        )
        .at(e.span(), "this number of points")
        .help("give the corners, and the first again to close each sub-polygon"));
    }
    let mut points = Vec::with_capacity(n as usize);
    for _ in 0..n as usize {
        ev.skip_comma()?;
        points.push(ev.expect_vector("a corner of the polygon")?);
    }
    let polygon = Polygon::new(&points).map_err(|why| {
        let (msg, help) = match why {
            PolygonError::NoArea => (
                "the polygon's points are all on one line",
                "give corners that span an area",
            ),
            PolygonError::NotFlat => (
                "the polygon's points are not in one plane",
                "a polygon is flat: for a bent surface use a mesh",
            ),
        };
        Diagnostic::error(Code::EvalDegenerateShape, msg)
            .at(b.keyword.span, "this polygon")
            .help(help)
    })?;
    Ok(Geometry::Shape(Shape::Polygon(std::sync::Arc::new(
        polygon,
    ))))
}

/// `superellipsoid { <e, n> }`.
fn superellipsoid(ev: &mut Evaluator<'_>, _: &Block) -> EResult<Geometry> {
    let e = ev.expect_expr("the superellipsoid's exponents <e, n>", "<0.5, 0.5>")?;
    let v = ev.vector(&e, "the superellipsoid's exponents <e, n>")?;
    let s = Superellipsoid::new(v.x, v.y).ok_or_else(|| {
        Diagnostic::error(
            Code::EvalDegenerateShape,
            format!(
                "a superellipsoid's exponents are above 0, found <{}, {}>",
                v.x, v.y
            ),
        )
        .at(e.span(), "these exponents")
        .help("e shapes the x-y section and n the profile along z: 1 is round, near 0 square")
    })?;
    Ok(Geometry::Shape(Shape::Superellipsoid(s)))
}

/// `lathe { [spline] n, <r, y>, ... }`.
fn lathe(ev: &mut Evaluator<'_>, b: &Block) -> EResult<Geometry> {
    let (spline, _) = spline_and_sweep(ev, false)?;
    let min = match spline {
        Spline::Linear => 2,
        Spline::Quadratic => 3,
        Spline::Cubic => 4,
        Spline::Bezier => 4,
    };
    let n = point_count(
        ev,
        Some(spline),
        min,
        "lathe",
        "a lathe's points are <radius, height>, the curve turned about the y axis",
    )?;
    let points = points_2d(ev, n, "a point of the lathe's curve, <radius, height>")?;
    let lathe = Lathe::new(spline, &points).ok_or_else(|| {
        Diagnostic::error(
            Code::EvalDegenerateShape,
            "the lathe's points make no curve",
        )
        .at(b.keyword.span, "this lathe")
        .help("give the points of the curve, <radius, height>")
    })?;
    Ok(Geometry::Shape(Shape::Lathe(std::sync::Arc::new(lathe))))
}

/// `prism { [spline] [sweep] h1, h2, n, <x, z>, ... }`.
fn prism(ev: &mut Evaluator<'_>, b: &Block) -> EResult<Geometry> {
    let (spline, sweep) = spline_and_sweep(ev, true)?;
    let h1 = ev.expect_float("the prism's first height")?;
    ev.skip_comma()?;
    let h2 = ev.expect_float("the prism's second height")?;
    ev.skip_comma()?;
    let help = match spline {
        Spline::Linear => "a linear_spline prism is a closed polygon: three points or more",
        Spline::Quadratic => {
            "a quadratic_spline curve is a control point, then its points, the first again"
        }
        Spline::Cubic => {
            "a cubic_spline curve is a control point, its points, the first again, a control point"
        }
        Spline::Bezier => "each bezier_spline piece is 4 points: end, control, control, end",
    };
    let n = point_count(ev, Some(spline), spline.min_points(), "prism", help)?;
    let points = points_2d(ev, n, "a point of the prism's curve, <x, z>")?;
    let prism = Prism::new(spline, sweep, h1, h2, &points).ok_or_else(|| {
        Diagnostic::error(
            Code::EvalDegenerateShape,
            format!("the prism's {} points make no curve", points.len()),
        )
        .at(b.keyword.span, "this prism")
        .help("close each curve by giving its first point again")
    })?;
    Ok(Geometry::Shape(Shape::Prism(std::sync::Arc::new(prism))))
}

fn box_shape(ev: &mut Evaluator<'_>, _: &Block) -> EResult<Geometry> {
    let a = ev.expect_vector("the box's first corner")?;
    ev.skip_comma()?;
    let b = ev.expect_vector("the box's opposite corner")?;
    Ok(Geometry::Shape(Shape::Box(BoxShape::new(a, b))))
}

fn cylinder(ev: &mut Evaluator<'_>, b: &Block) -> EResult<Geometry> {
    let pa = ev.expect_vector("the cylinder's base point")?;
    ev.skip_comma()?;
    let pb = ev.expect_vector("the cylinder's cap point")?;
    ev.skip_comma()?;
    let r = ev.expect_float("the cylinder's radius")?;
    cone_of(ev, b, (pa, r, pb, r))
}

fn cone(ev: &mut Evaluator<'_>, b: &Block) -> EResult<Geometry> {
    let pa = ev.expect_vector("the cone's base point")?;
    ev.skip_comma()?;
    let ra = ev.expect_float("the cone's base radius")?;
    ev.skip_comma()?;
    let pb = ev.expect_vector("the cone's cap point")?;
    ev.skip_comma()?;
    let rb = ev.expect_float("the cone's cap radius")?;
    cone_of(ev, b, (pa, ra, pb, rb))
}

/// A cone (or cylinder) from its ends and radii, and an `open` right after them.
fn cone_of(
    ev: &mut Evaluator<'_>,
    b: &Block,
    (pa, ra, pb, rb): (DVec3, f64, DVec3, f64),
) -> EResult<Geometry> {
    let k = b.keyword.name;
    let open = ev.take_flag("open")?;
    let cone = Cone::new(pa, ra, pb, rb, open).ok_or_else(|| {
        Diagnostic::error(
            Code::EvalDegenerateShape,
            format!("a {k}'s two ends are the same point"),
        )
        .at(b.keyword.span, format!("this {k}"))
        .help("give the base and the cap different points")
    })?;
    Ok(Geometry::Shape(Shape::Cone(cone)))
}

fn torus(ev: &mut Evaluator<'_>, _: &Block) -> EResult<Geometry> {
    let major = ev.expect_float("the torus's major radius")?;
    ev.skip_comma()?;
    let minor = ev.expect_float("the torus's minor radius")?;
    Ok(Geometry::Shape(Shape::Torus(Torus::new(major, minor))))
}

fn disc(ev: &mut Evaluator<'_>, _: &Block) -> EResult<Geometry> {
    let c = ev.expect_vector("the disc's centre")?;
    ev.skip_comma()?;
    let e = ev.expect_expr("the disc's normal", "y")?;
    let n = ev.vector(&e, "the disc's normal")?;
    ev.skip_comma()?;
    let r = ev.expect_float("the disc's radius")?;
    let mut hole = 0.0;
    if let Some(Element::Comma(_)) = ev.peek()? {
        ev.advance();
        hole = ev.expect_float("the disc's hole radius")?;
    } else if let Some(Element::Expr(_)) = ev.peek()? {
        hole = ev.expect_float("the disc's hole radius")?;
    }
    let disc = Disc::new(c, n, r, hole).ok_or_else(|| {
        Diagnostic::error(Code::EvalDiscNormal, "a disc's normal cannot be <0, 0, 0>")
            .at(e.span(), "zero normal")
            .help("give the direction the disc faces, like y")
    })?;
    Ok(Geometry::Shape(Shape::Disc(disc)))
}

/// `triangle` and `smooth_triangle`; one POV-Ray leaves out is an empty union.
fn triangle(ev: &mut Evaluator<'_>, b: &Block) -> EResult<Geometry> {
    let smooth = b.keyword.name == "smooth_triangle";
    let mut corners = [DVec3::ZERO; 3];
    let mut normals = [DVec3::ZERO; 3];
    for i in 0..3 {
        if i > 0 {
            ev.skip_comma()?;
        }
        corners[i] = ev.expect_vector("a corner")?;
        if smooth {
            ev.skip_comma()?;
            normals[i] = ev.expect_vector("the corner's normal")?;
        }
    }
    let tri = Triangle::new(
        corners[0],
        corners[1],
        corners[2],
        smooth.then_some(normals),
    )
    .filter(|t| {
        let ok = t.normals_consistent();
        if !ok {
            ev.warn(
                Diagnostic::warning(
                    Code::EvalInconsistentNormals,
                    "a smooth_triangle whose normals point to both sides is left out, as POV-Ray leaves it",
                )
                .at(b.keyword.span, "inconsistent normals"),
            );
        }
        ok
    });
    Ok(match tri {
        Some(t) => Geometry::Shape(Shape::Triangle(Box::new(t))),
        None => {
            // POV-Ray drops a degenerate triangle with a warning.
            ev.warn(
                Diagnostic::warning(
                    Code::EvalDegenerateTriangle,
                    "a triangle with no area is left out",
                )
                .at(b.keyword.span, "degenerate"),
            );
            Geometry::Csg(CsgOp::Union, Vec::new())
        }
    })
}

/// `sor { n, <r, h>, ... }`: the radius as a function of the height, the first and last points
/// only setting the end slopes.
fn sor(ev: &mut Evaluator<'_>, b: &Block) -> EResult<Geometry> {
    let help = "a sor's points are <radius, height>, the heights rising from the second point to \
                the last but one";
    let n = point_count(ev, None, 4, "sor", help)?;
    let points = points_2d(ev, n, "a point of the sor's curve, <radius, height>")?;
    let sor = Sor::new(&points).map_err(|e| {
        let message = match e {
            SorError::TooFew => "a sor takes at least 4 points".to_string(),
            SorError::NotRising(i) => format!(
                "the sor's heights must rise from point {} to point {}, found {} then {}",
                i + 1,
                i + 2,
                points[i].y,
                points[i + 1].y
            ),
            SorError::NoSlope(i) => format!(
                "the neighbours of the sor's point {} are at one height ({}), so its slope is \
                 undefined",
                i + 1,
                points[i - 1].y
            ),
        };
        Diagnostic::error(Code::EvalDegenerateShape, message)
            .at(b.keyword.span, "this sor")
            .help(help)
    })?;
    Ok(Geometry::Shape(Shape::Sor(std::sync::Arc::new(sor))))
}

/// `sphere_sweep { linear_spline | b_spline | cubic_spline n, <c1>, r1, ... [tolerance T] }`:
/// the spline first, the number truncated to a whole one, every comma optional, the tolerance
/// only straight after the spheres (as POV-Ray reads them). Radii may be negative, as in
/// POV-Ray (the spheres' normals turn inward and their bounds inside out).
fn sphere_sweep(ev: &mut Evaluator<'_>, b: &Block) -> EResult<Geometry> {
    use crate::geometry::sphere_sweep::{SphereSweep, SweepSpline};
    let spline = match ev.peek()? {
        Some(Element::Keyword(k)) if k.name == "linear_spline" => SweepSpline::Linear,
        Some(Element::Keyword(k)) if k.name == "b_spline" => SweepSpline::BSpline,
        Some(Element::Keyword(k)) if k.name == "cubic_spline" => SweepSpline::Cubic,
        other => {
            return Err(Diagnostic::error(
                Code::EvalExpectedValue,
                "a sphere_sweep starts with its spline: linear_spline, b_spline or cubic_spline",
            )
            .at(
                other.map_or(b.keyword.span, |e| e.span()),
                "expected the spline here",
            )
            .help("write sphere_sweep { linear_spline 2, <0, 0, 0>, 0.5, <1, 0, 0>, 0.25 }"));
        }
    };
    ev.advance();
    let e = ev.expect_expr("the number of spheres", "4")?;
    let n = ev.float(&e, "the number of spheres")?.trunc();
    let min = spline.min_spheres();
    if !(n >= min as f64 && n <= 1e7) {
        let help = match spline {
            SweepSpline::Linear => "a linear_spline sweep joins each sphere to the next: give two \
                                    or more"
                .to_string(),
            _ => format!(
                "a {} sweep's first and last spheres only steer its ends: give 4 or more",
                spline.name()
            ),
        };
        return Err(Diagnostic::error(
            Code::EvalDegenerateShape,
            format!(
                "a {} sphere_sweep takes at least {min} spheres, found {n}",
                spline.name()
            ),
        )
        .at(e.span(), "this number of spheres")
        .help(help));
    }
    let mut spheres = Vec::with_capacity((n as usize).min(1 << 12));
    for _ in 0..n as usize {
        ev.skip_comma()?;
        let c = ev.expect_vector("the centre of a sphere of the sweep")?;
        ev.skip_comma()?;
        let r = ev.expect_float("the radius of a sphere of the sweep")?;
        spheres.push((c, r));
    }
    ev.skip_comma()?;
    let mut tolerance = 1e-6;
    if let Some(Element::Keyword(k)) = ev.peek()?
        && k.name == "tolerance"
    {
        ev.advance();
        tolerance = ev.expect_float("the sweep's tolerance")?;
    }
    let sweep = SphereSweep::new(spline, &spheres, tolerance).expect("counted above");
    Ok(Geometry::Shape(Shape::SphereSweep(std::sync::Arc::new(
        sweep,
    ))))
}

/// A 4-D vector (a float fills all four).
fn vector4(ev: &mut Evaluator<'_>, what: &str) -> EResult<[f64; 4]> {
    let e = ev.expect_expr(what, "<0.1, 0.2, 0.3, 0.4>")?;
    match ev.eval(&e)? {
        crate::lang::eval::value::Value::Float(f) => Ok([f; 4]),
        crate::lang::eval::value::Value::Vector(v) => {
            let c = v.values();
            Ok([0, 1, 2, 3].map(|i| c.get(i).copied().unwrap_or(0.0)))
        }
        other => Err(
            crate::lang::eval::expr::type_error("a 4-D vector", &other, e.span())
                .help(format!("{what} is a 4-D vector, like <0.1, 0.2, 0.3, 0.4>")),
        ),
    }
}

/// `julia_fractal { <c> [quaternion | hypercomplex] [sqr | cube | ... | pwr(a, b)]
/// [max_iteration N] [precision P] [slice <s>, d] }`: the words in any order, the last winning.
fn julia(ev: &mut Evaluator<'_>, b: &Block) -> EResult<Geometry> {
    use crate::geometry::julia::{Algebra, JuliaFn};
    let c = vector4(ev, "the julia parameter")?;
    let (mut algebra, mut func, mut func_span) = (Algebra::Quaternion, JuliaFn::Sqr, None);
    let (mut iterations, mut precision) = (20usize, 20.0);
    let (mut slice, mut distance) = ([0.0, 0.0, 0.0, 1.0], 0.0);
    while let Some(Element::Keyword(k)) = ev.peek()? {
        match k.name {
            "quaternion" => algebra = Algebra::Quaternion,
            "hypercomplex" => algebra = Algebra::Hypercomplex,
            "max_iteration" | "precision" | "slice" | "pwr" => {}
            name => match JuliaFn::from_keyword(name) {
                Some(f) => {
                    func = f;
                    func_span = Some(k.span);
                }
                None => break,
            },
        }
        ev.advance();
        match k.name {
            "max_iteration" => {
                let n = ev.expect_float("the most iterations")?.floor();
                iterations = if n >= 1.0 { n.min(1e6) as usize } else { 1 };
            }
            "precision" => precision = ev.expect_float("the precision")?,
            "slice" => {
                let at = ev.peek()?.map_or(k.span, |e| e.span());
                let s = vector4(ev, "the slice's 4-D normal")?;
                ev.skip_comma()?;
                distance = ev.expect_float("the slice's distance")?;
                let zero = s.iter().map(|v| v * v).sum::<f64>() < 1e-10;
                if zero || s[3].abs() < 1e-10 {
                    return Err(Diagnostic::error(
                        Code::EvalDegenerateShape,
                        if zero {
                            "the slice's normal is zero".to_string()
                        } else {
                            "the slice's normal has no fourth component, so it cuts no 3-D slice"
                                .to_string()
                        },
                    )
                    .at(at, "this normal")
                    .help("the slice is the 3-D space s · <x, y, z, w> = d: give s a fourth component"));
                }
                slice = s;
            }
            "pwr" => {
                ev.expect_op("(", "to start pwr's exponent")?;
                let a = ev.expect_float("the exponent's real part")?;
                ev.skip_comma()?;
                let bb = ev.expect_float("the exponent's imaginary part")?;
                ev.expect_op(")", "to close pwr's exponent")?;
                func = JuliaFn::Pwr(a, bb);
                func_span = Some(k.span);
            }
            _ => {}
        }
    }
    let julia =
        crate::geometry::Julia::new(c, algebra, func, iterations, precision, slice, distance)
            .ok_or_else(|| {
                Diagnostic::error(
                    Code::EvalDegenerateShape,
                    "quaternion julia fractals take only sqr and cube",
                )
                .at(func_span.unwrap_or(b.keyword.span), "this function")
                .help("write `hypercomplex` for the other functions")
            })?;
    Ok(Geometry::Shape(Shape::Julia(julia)))
}

/// `bicubic_patch { type T [flatness F] [u_steps U] [v_steps V] [accuracy A]
/// [uv_vectors <a>, <b>, <c>, <d>] <16 points> }`: the words in any order (`uv_vectors` last),
/// then the points, four to a row.
fn bicubic(ev: &mut Evaluator<'_>, b: &Block) -> EResult<Geometry> {
    let mut kind = None;
    let (mut flatness, mut u_steps, mut v_steps) = (0.0, 0u32, 0u32);
    let mut uv_vectors = [
        glam::DVec2::ZERO,
        glam::DVec2::X,
        glam::DVec2::ONE,
        glam::DVec2::Y,
    ];
    let steps = |v: f64| if v > 0.0 { v.min(16.0) as u32 } else { 0 };
    while let Some(Element::Keyword(k)) = ev.peek()? {
        match k.name {
            "type" => {
                ev.advance();
                kind = Some((ev.expect_float("the patch's type")?, k.span));
            }
            "flatness" => {
                ev.advance();
                flatness = ev.expect_float("the flatness")?;
            }
            "u_steps" => {
                ev.advance();
                u_steps = steps(ev.expect_float("the most halvings in u")?);
            }
            "v_steps" => {
                ev.advance();
                v_steps = steps(ev.expect_float("the most halvings in v")?);
            }
            // POV-Ray reads it and does nothing with it.
            "accuracy" => {
                ev.advance();
                ev.expect_float("the accuracy")?;
            }
            "uv_vectors" => {
                ev.advance();
                for (i, uv) in uv_vectors.iter_mut().enumerate() {
                    if i > 0 {
                        ev.skip_comma()?;
                    }
                    let v = ev.expect_vector("a corner's uv")?;
                    *uv = glam::DVec2::new(v.x, v.y);
                }
                break;
            }
            _ => break,
        }
    }
    if kind.is_none_or(|(t, _)| t < 0.0) {
        return Err(Diagnostic::error(
            Code::EvalDegenerateShape,
            "a bicubic patch needs its type, 0 or 1",
        )
        .at(kind.map_or(b.keyword.span, |(_, s)| s), "this patch")
        .help("write `bicubic_patch { type 1 flatness 0.01 u_steps 4 v_steps 4 <16 points> }`"));
    }
    let mut points = [[DVec3::ZERO; 4]; 4];
    for (k, p) in points.iter_mut().flatten().enumerate() {
        ev.skip_comma()?;
        *p = ev.expect_vector(&format!("control point {} of 16", k + 1))?;
    }
    let patch = crate::geometry::Bicubic::new(points, flatness, u_steps, v_steps, uv_vectors);
    Ok(Geometry::Shape(Shape::Bicubic(std::sync::Arc::new(patch))))
}

/// `isosurface { function { F } [contained_by { box { A, B } | sphere { C, R } }]
/// [threshold T] [accuracy A] [max_gradient G] [evaluate P0, P1, P2] [open]
/// [max_trace N | all_intersections] }`, with POV-Ray's defaults and its warnings for values
/// out of range.
fn isosurface(ev: &mut Evaluator<'_>, b: &Block) -> EResult<Geometry> {
    use crate::geometry::isosurface::{Container, Evaluate, Gradients};
    let function = match ev.next()? {
        Some(Element::Block(fb)) if fb.keyword.name == "function" => ev.function_block(&fb)?,
        other => {
            return Err(Diagnostic::error(
                Code::EvalExpectedValue,
                "an isosurface starts with its function",
            )
            .at(
                other.map_or(b.keyword.span, |e| e.span()),
                "expected `function { ... }` here",
            )
            .help("write isosurface { function { x*x + y*y + z*z - 1 } }"));
        }
    };
    if function.params < 3 {
        return Err(Diagnostic::error(
            Code::EvalFunctionArguments,
            "an isosurface's function takes x, y and z",
        )
        .at(b.keyword.span, "this isosurface")
        .help("write its function as a float function of x, y and z"));
    }
    let mut iso = crate::geometry::Isosurface {
        function,
        container: Container::Box(Aabb::new(DVec3::splat(-1.0), DVec3::ONE)),
        threshold: 0.0,
        accuracy: 0.001,
        max_gradient: 1.1,
        evaluate: None,
        open: false,
        max_trace: 1,
        to_world: glam::DMat3::IDENTITY,
        gradients: std::sync::Arc::new(Gradients::default()),
    };
    loop {
        match ev.peek()? {
            Some(Element::Block(cb)) if cb.keyword.name == "contained_by" => {
                ev.advance();
                iso.container = ev.in_block(&cb, |ev| container(ev, &cb))?;
            }
            Some(Element::Keyword(k)) => {
                let warn = |ev: &mut Evaluator<'_>, what: &str| {
                    ev.warn(
                        Diagnostic::warning(Code::EvalIgnored, what.to_string())
                            .at(k.span, "this value")
                            .help("POV-Ray uses its default here, as Prism does"),
                    )
                };
                match k.name {
                    "threshold" => {
                        ev.advance();
                        iso.threshold = ev.expect_float("the threshold")?;
                    }
                    "accuracy" => {
                        ev.advance();
                        let a = ev.expect_float("the accuracy")?;
                        if a > 0.0 {
                            iso.accuracy = a;
                        } else {
                            warn(
                                ev,
                                "the isosurface's accuracy is not positive: 0.001 is used",
                            );
                        }
                    }
                    "max_gradient" => {
                        ev.advance();
                        let g = ev.expect_float("the largest gradient")?;
                        if g > 0.0 {
                            iso.max_gradient = g;
                        } else {
                            warn(
                                ev,
                                "the isosurface's max_gradient is not positive: 1.1 is used",
                            );
                        }
                    }
                    "evaluate" => {
                        ev.advance();
                        let min = ev.expect_float("evaluate's least gradient")?;
                        ev.skip_comma()?;
                        let grow = ev.expect_float("evaluate's growth factor")?;
                        ev.skip_comma()?;
                        let decay = ev.expect_float("evaluate's decay factor")?;
                        iso.evaluate = Some(Evaluate { min, grow, decay });
                    }
                    "open" => {
                        ev.advance();
                        iso.open = true;
                    }
                    "max_trace" => {
                        ev.advance();
                        let n = ev.expect_float("the most roots a ray finds")?;
                        iso.max_trace = if n > 10.0 {
                            warn(ev, "an isosurface's max_trace is at most 10: 10 is used");
                            10
                        } else if n < 1.0 {
                            warn(ev, "the isosurface's max_trace is not positive: 1 is used");
                            1
                        } else {
                            n as u32
                        };
                    }
                    "all_intersections" => {
                        ev.advance();
                        iso.max_trace = 10;
                    }
                    _ => break,
                }
            }
            _ => break,
        }
    }
    Ok(Geometry::Shape(Shape::Isosurface(std::sync::Arc::new(iso))))
}

/// `contained_by { box { A, B } }` or `contained_by { sphere { C, R } }`: only the shape's
/// arguments count.
fn container(
    ev: &mut Evaluator<'_>,
    cb: &Block,
) -> EResult<crate::geometry::isosurface::Container> {
    use crate::geometry::isosurface::Container;
    let inner = match ev.next()? {
        Some(Element::Block(s)) if matches!(s.keyword.name, "box" | "sphere") => s,
        other => {
            return Err(Diagnostic::error(
                Code::EvalExpectedValue,
                "contained_by takes a box or a sphere",
            )
            .at(
                other.map_or(cb.keyword.span, |e| e.span()),
                "expected `box { }` or `sphere { }`",
            )
            .help("write contained_by { box { -1, 1 } }"));
        }
    };
    ev.in_block(&inner, |ev| {
        let c = if inner.keyword.name == "box" {
            let a = ev.expect_vector("the box's first corner")?;
            ev.skip_comma()?;
            let b = ev.expect_vector("the box's second corner")?;
            Container::Box(Aabb::new(a.min(b), a.max(b)))
        } else {
            let centre = ev.expect_vector("the sphere's centre")?;
            ev.skip_comma()?;
            let radius = ev.expect_float("the sphere's radius")?;
            Container::Sphere { centre, radius }
        };
        // Whatever else the shape says (a texture, a transform) plays no part.
        while ev.next()?.is_some() {}
        Ok(c)
    })
}

/// `ovus { bottom_radius, top_radius }`: radii not negative; a top radius of twice the bottom
/// one or more (or a bottom radius of 0) makes a sphere of the top radius on the bottom one's
/// pole, with POV-Ray's warning.
fn ovus(ev: &mut Evaluator<'_>, b: &Block) -> EResult<Geometry> {
    let at = ev.peek()?.map_or(b.keyword.span, |e| e.span());
    let bottom = ev.expect_float("the bottom radius")?;
    ev.skip_comma()?;
    let top = ev.expect_float("the top radius")?;
    let at = at.to(ev.end_span());
    if bottom < 0.0 || top < 0.0 {
        return Err(Diagnostic::error(
            Code::EvalDegenerateShape,
            "an ovus's radii cannot be negative",
        )
        .at(at, "these radii")
        .help("write ovus { 1, 0.5 }: the bottom radius, then the top one"));
    }
    if top >= 2.0 * bottom {
        ev.warn(
            Diagnostic::warning(
                Code::EvalDegenerateShape,
                "an ovus's top radius must be less than twice its bottom one: this one is a sphere",
            )
            .at(at, "these radii")
            .help("POV-Ray makes it a sphere of the top radius on the bottom sphere's pole too"),
        );
        return Ok(Geometry::Shape(Shape::Sphere(Sphere::new(
            DVec3::new(0.0, bottom, 0.0),
            top,
        ))));
    }
    Ok(Geometry::Shape(Shape::Ovus(crate::geometry::Ovus::new(
        bottom, top,
    ))))
}
