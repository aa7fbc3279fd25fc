//! Hard cases stay numerically stable: scale and distance from the origin do not change the
//! image, no shadow acne at any size or angle, closed meshes are watertight, nested glass keeps
//! the right ior, and random rays and random scenes never produce a point off the surface, a
//! normal of the wrong length, a NaN or a ray past the recursion limit.

mod common;

use common::*;
use glam::{DVec2, DVec3};
use prism::geometry::blob::Component;
use prism::geometry::prism::{Spline, Sweep};
use prism::geometry::sphere_sweep::SweepSpline;
use prism::geometry::text::{Glyph, Segment};
use prism::geometry::transform::Transform;
use prism::geometry::{
    Blob, BoxShape, Cone, Disc, HeightField, Lathe, Plane, Poly, Polygon, Prism, Quadric, Shape,
    Sor, Sphere, SphereSweep, Superellipsoid, Text, Torus, Triangle,
};
use prism::math::Ray;
use prism::render::optics::{fresnel, refract};
use prism::{Antialias, RenderOptions};
use proptest::prelude::*;

/// The linear film of a scene: for finiteness checks the 8-bit image would hide.
fn film(text: &str, w: u32, h: u32) -> (prism::Film, prism::Stats) {
    let loaded = load_text(text, &root()).unwrap_or_else(|f| {
        let msgs: Vec<String> = f.diagnostics.iter().map(|d| d.plain(&f.sources)).collect();
        panic!("scene did not load:\n{text}\n{}", msgs.join("\n"))
    });
    let p = prism::prepare(&loaded.scene, &Antialias::off()).expect("prepares");
    let opts = RenderOptions {
        width: w,
        height: h,
        aa: Antialias::off(),
    };
    prism::render(&p, &opts, None, None).expect("not cancelled")
}

fn all_finite(f: &prism::Film, w: u32, h: u32) -> bool {
    (0..h).all(|y| (0..w).all(|x| f.get(x, y).is_finite()))
}

/// A scene and the same scene with every light `shadowless`: where nothing should cast a
/// shadow, shadow rays must change nothing. (Shadowless lights make no highlights in POV-Ray,
/// so these scenes use diffuse finishes only.)
fn shadows_change_nothing(text: &str) {
    let with = render_text(text, 120, 90);
    let without = render_text(
        &text.replace("color rgb 1 }", "color rgb 1 shadowless }"),
        120,
        90,
    );
    assert_ne!(
        text,
        text.replace("color rgb 1 }", "color rgb 1 shadowless }")
    );
    let bad = with
        .pixels()
        .zip(without.pixels())
        .filter(|(a, b)| a != b)
        .count();
    assert_eq!(bad, 0, "{bad} pixels shadowed by acne in:\n{text}");
}

// ---------------------------------------------------------------------------------------------
// Scale and distance
// ---------------------------------------------------------------------------------------------

/// The same scene with every length multiplied by `k` and everything moved by `shift` (camera
/// too).
fn scene_at(k: f64, shift: DVec3) -> String {
    format!(
        "#declare K = {k:e};
#declare S = <{}, {}, {}>;
global_settings {{ assumed_gamma 1.0 max_trace_level 6 }}
camera {{ location <0, 2, -6>*K + S look_at <0, 0.8, 0>*K + S angle 55 }}
light_source {{ <4, 8, -5>*K + S color rgb 1 }}
plane {{ y, S.y pigment {{ checker color rgb 0.9 color rgb 0.2 scale K translate S }} }}
sphere {{ <-1.2, 1, 0>*K + S, K pigment {{ color rgb <0.8, 0.2, 0.1> }} finish {{ phong 0.8 }} }}
sphere {{ <1.2, 1, 0.5>*K + S, K pigment {{ color rgb 0.3 }} finish {{ reflection 0.7 }} }}
sphere {{ <0, 0.5, -1.5>*K + S, 0.5*K pigment {{ color rgbf <1, 1, 1, 0.9> }} interior {{ ior 1.5 }} }}
box {{ <1.8, 0, -1.8>*K + S, <2.6, 0.8, -1>*K + S pigment {{ color rgb <0.2, 0.5, 0.9> }} }}
torus {{ 0.5*K, 0.15*K rotate x*60 translate <-2.3, 0.6, -1.5>*K + S pigment {{ color rgb <0.9, 0.8, 0.1> }} }}
lathe {{ cubic_spline 6, <0, -0.2>, <0.2, 0>, <0.35, 0.3>, <0.15, 0.6>, <0.25, 0.9>, <0, 1>
  scale K translate <-0.6, 0, -2.4>*K + S pigment {{ color rgb <0.9, 0.5, 0.9> }} }}
superellipsoid {{ <0.3, 2> scale 0.3*K translate <-1.8, 0.3, -2.8>*K + S pigment {{ color rgb <0.4, 0.7, 0.9> }} }}
blob {{ threshold 0.5 sphere {{ <0, 0, 0>, 0.4, 1 }} sphere {{ <0.3, 0.2, 0>, 0.3, 1 }}
  cylinder {{ <-0.3, 0, 0>, <0, 0, 0.3>, 0.2, 2 }}
  scale K translate <1.9, 0.35, -2.6>*K + S pigment {{ color rgb <0.9, 0.6, 0.3> }} }}
julia_fractal {{ <-0.083, 0, -0.83, -0.025> max_iteration 8 precision 15
  scale 0.3*K translate <2.6, 0.5, 0.6>*K + S pigment {{ color rgb <0.9, 0.9, 0.6> }} }}
height_field {{ function 24, 24 {{ 0.5 + 0.4 * sin(x * 6) * cos(y * 5) }} smooth translate <-0.5, 0, -0.5>
  scale <0.8, 0.4, 0.8>*K translate <-2.6, 0, 0.8>*K + S pigment {{ color rgb <0.7, 0.8, 0.5> }} }}
sor {{ 6, <0.1, -0.1>, <0.25, 0>, <0.3, 0.3>, <0.12, 0.6>, <0.2, 0.8>, <0.3, 1>
  scale K translate <2.4, 0, -2.2>*K + S pigment {{ color rgb <0.6, 0.9, 0.7> }} }}
prism {{ cubic_spline 0, 0.6, 7, <0.5, 0>, <0, 0.5>, <-0.5, 0>, <0, -0.4>, <0.5, 0>, <0, 0.5>, <-0.5, 0>
  scale K translate <0.3, 0, -2.2>*K + S pigment {{ color rgb <0.3, 0.9, 0.4> }} }}
isosurface {{ function {{ x*x + y*y + z*z - 1 + 0.1*sin(9*x) }} contained_by {{ box {{ -1.2, 1.2 }} }}
  max_gradient 3.5 accuracy 0.0005*K scale 0.35*K translate <1, 0.4, -3.3>*K + S
  pigment {{ color rgb <0.9, 0.4, 0.2> }} }}
",
        shift.x, shift.y, shift.z
    )
}

#[test]
fn a_scene_renders_the_same_at_scale_1e_minus_4_1_and_1e5() {
    let base = render_text(&scene_at(1.0, DVec3::ZERO), 160, 120);
    // The scene is not blank: the comparison has something to compare.
    let mut colours: Vec<[u8; 3]> = base.pixels().map(|p| p.0).collect();
    colours.sort();
    colours.dedup();
    assert!(colours.len() > 200, "only {} colours", colours.len());
    for k in [1e-4, 1e-3, 1e5] {
        let img = render_text(&scene_at(k, DVec3::ZERO), 160, 120);
        let m = compare(&img, &base);
        println!("scale {k:e}: RMSE {:.5}, {:.3}% off", m.0, m.1 * 100.0);
        assert!(within_tolerance(m), "scale {k}: {m:?}");
    }
}

#[test]
fn a_scene_renders_the_same_a_million_units_from_the_origin() {
    let base = render_text(&scene_at(1.0, DVec3::ZERO), 160, 120);
    for shift in [
        DVec3::new(1e6, 0.0, 0.0),
        DVec3::new(-1e6, 1e6, 1e6),
        DVec3::new(0.0, 0.0, -3e6),
    ] {
        let img = render_text(&scene_at(1.0, shift), 160, 120);
        let m = compare(&img, &base);
        println!("shift {shift}: RMSE {:.5}, {:.3}% off", m.0, m.1 * 100.0);
        assert!(within_tolerance(m), "shift {shift}: {m:?}");
    }
}

// ---------------------------------------------------------------------------------------------
// Acne
// ---------------------------------------------------------------------------------------------

#[test]
fn a_light_at_the_eye_shadows_nothing_on_tiny_and_huge_spheres() {
    // Every point the camera sees, the light at the camera sees too: any shadow is acne. A
    // sphere of radius 1e-3 in front of one of radius 1e4.
    shadows_change_nothing(
        "camera { location <0, 0, -0.005> look_at 0 angle 40 }
         light_source { <0, 0, -0.005> color rgb 1 }
         sphere { 0, 1e-3 pigment { color rgb <1, 0.5, 0.2> } }
         sphere { <0, 0, 2e4>, 1e4 pigment { color rgb 0.6 } }",
    );
    shadows_change_nothing(
        "camera { location <0, 3e4, -3e4> look_at 0 angle 50 }
         light_source { <0, 3e4, -3e4> color rgb 1 }
         sphere { 0, 1e4 pigment { color rgb <1, 0.5, 0.2> } }
         sphere { <0, 1.2e4, -1.2e4>, 1e-3 pigment { color rgb 0.6 } }",
    );
}

#[test]
fn grazing_lights_do_not_speckle_a_lone_sphere_or_a_plane() {
    // A convex object alone never shadows its own lit side, at any light angle or distance.
    for light in [
        "<1e6, 0.001, 0>",
        "<3, 0.0001, 0>",
        "<0, 1e-9, -50>",
        "<2, 1, -1>",
        "<-1e5, 3, 1e5>",
    ] {
        shadows_change_nothing(&format!(
            "camera {{ location <0, 4, -6> look_at 0 }}
             light_source {{ {light} color rgb 1 }}
             plane {{ y, -1.5 pigment {{ color rgb 0.8 }} }}
             sphere {{ 0, 1 pigment {{ color rgb <1, 0.5, 0.2> }} no_shadow }}
             sphere {{ <0, 30, 0>, 1 pigment {{ color rgb <0.2, 0.5, 1> }} }}"
        ));
        shadows_change_nothing(&format!(
            "camera {{ location <0, 3, -4> look_at 0 }}
             light_source {{ {light} color rgb 1 }}
             sphere {{ 0, 1 pigment {{ color rgb <1, 0.5, 0.2> }} }}"
        ));
    }
}

#[test]
fn a_light_exactly_on_a_surface_is_finite_and_casts_no_acne() {
    let text = "camera { location <0, 2, -4> look_at 0 }
         light_source { <0, 0, 0> color rgb 1 }
         plane { y, 0 pigment { color rgb 0.8 } }
         sphere { <1, 1, 0>, 1 pigment { color rgb <1, 0.5, 0.2> } }";
    let (f, _) = film(text, 80, 60);
    assert!(all_finite(&f, 80, 60));
    // A light on a sphere's surface: every chord to it runs inside the sphere, so no point of
    // the sphere faces it; the image must be finite and the same without shadows.
    shadows_change_nothing(
        "camera { location <0, 2, -4> look_at 0 }
         light_source { <0, 1, -1> color rgb 1 }
         sphere { <0, 0, 0>, 1.4142135623730951 pigment { color rgb <1, 0.5, 0.2> } }",
    );
}

#[test]
fn touching_boxes_with_coplanar_faces_light_evenly() {
    // Four boxes touching along x and z, their tops in one plane, their shared faces inside.
    // The light is in the plane of the x = 1 faces and in front: no visible face can be
    // legitimately shadowed by a neighbour, so any shadow is acne at the seams.
    shadows_change_nothing(
        "camera { location <1, 5, -4> look_at <1, 1, 1> }
         light_source { <1, 10, -3> color rgb 1 }
         box { <0, 0, 0>, <1, 1, 1> pigment { color rgb <1, 0.5, 0.2> } }
         box { <1, 0, 0>, <2, 1, 1> pigment { color rgb <0.2, 0.5, 1> } }
         box { <0, 0, 1>, <1, 1, 2> pigment { color rgb 0.8 } }
         box { <1, 0, 1>, <2, 1, 2> pigment { color rgb <0.3, 0.8, 0.3> } }",
    );
}

#[test]
fn a_plane_seen_edge_on_renders_a_clean_horizon() {
    for height in [1e-9, 1e-3, 1.0] {
        // A light so far away that the floor is lit the same everywhere.
        let text = format!(
            "camera {{ location <0, {height}, 0> look_at <0, {height}, 1> }}
             light_source {{ <0, 1e9, -1e9> color rgb 1 }}
             background {{ color rgb <0.2, 0.3, 0.9> }}
             plane {{ y, 0 pigment {{ color rgb 0.8 }} }}"
        );
        let (f, _) = film(&text, 64, 48);
        assert!(all_finite(&f, 64, 48));
        // Above the horizon the sky, below it the floor: every row is one colour.
        for y in 0..48 {
            let first = f.get(0, y);
            for x in 1..64 {
                assert!(
                    (f.get(x, y) - first).abs().max_element() < 1e-5,
                    "row {y} is not uniform at camera height {height}"
                );
            }
        }
        assert!(f.get(0, 0).z > f.get(0, 0).x, "sky at the top");
        assert!(
            (f.get(0, 47).x - f.get(0, 47).z).abs() < 1e-6,
            "floor at the bottom"
        );
        shadows_change_nothing(&text);
    }
}

// ---------------------------------------------------------------------------------------------
// Meshes
// ---------------------------------------------------------------------------------------------

/// An octahedron as a closed mesh2: vertices on the axes, so edge midpoints and vertices are
/// exact in binary.
const OCTAHEDRON: &str = "mesh2 {
    vertex_vectors { 6, <1,0,0>, <-1,0,0>, <0,1,0>, <0,-1,0>, <0,0,1>, <0,0,-1> }
    face_indices { 8, <0,2,4>, <2,1,4>, <1,3,4>, <3,0,4>, <2,0,5>, <1,2,5>, <3,1,5>, <0,3,5> }
  }";

fn mesh_of(text: &str) -> std::sync::Arc<prism::geometry::mesh::Mesh> {
    let l = load_text(text, &root()).unwrap();
    match &l.scene.objects[0].geometry {
        prism::scene::Geometry::Shape(Shape::Mesh(m)) => m.clone(),
        _ => panic!("not a mesh"),
    }
}

#[test]
fn rays_through_every_vertex_and_edge_of_a_closed_mesh_hit_it() {
    let m = mesh_of(OCTAHEDRON);
    let v = [
        DVec3::X,
        -DVec3::X,
        DVec3::Y,
        -DVec3::Y,
        DVec3::Z,
        -DVec3::Z,
    ];
    let mut targets: Vec<DVec3> = v.to_vec();
    for (i, a) in v.iter().enumerate() {
        for b in &v[i + 1..] {
            if a.dot(*b) == 0.0 {
                targets.push((*a + *b) / 2.0); // edge midpoints
                targets.push(*a * 0.25 + *b * 0.75);
            }
        }
    }
    // From many directions, through each target exactly and on into the solid (a ray that
    // only touches a vertex from outside may miss it: that is no slip).
    let mut rays = 0;
    for t in &targets {
        for k in 0..64 {
            let th = k as f64 * 0.37;
            let inner = DVec3::new(th.cos(), (k as f64 * 0.21).sin(), th.sin()) * 0.3;
            let d = (inner - *t).normalize();
            let o = *t - d * 5.0;
            let ray = Ray::new(o, d);
            let (h, _) = m.nearest(&ray, 0.0, f64::INFINITY);
            assert!(h.is_some(), "ray from {o} at {t} slipped through");
            rays += 1;
        }
    }
    assert!(rays > 1000);
}

#[test]
fn degenerate_triangles_never_hit_and_never_make_nan() {
    let text = "mesh {
        triangle { <0,0,0>, <1,0,0>, <2,0,0> }
        triangle { <0,0,0>, <0,0,0>, <0,1,0> }
        triangle { <1,1,1>, <1,1,1>, <1,1,1> }
        triangle { <0,0,0>, <1,1e-300,0>, <2,2e-300,0> }
      }";
    // Degenerate triangles alone and in a mesh, beside a sphere.
    let scene = format!(
        "camera {{ location <0.5, 0.5, -3> look_at <0.5, 0.5, 0> }}
         light_source {{ <2, 3, -4> color rgb 1 }}
         triangle {{ <0,0,0>, <1,0,0>, <2,0,0> }}
         triangle {{ <0,0,0>, <0,0,0>, <0,1,0> pigment {{ color rgb 1 }} }}
         object {{ {text} pigment {{ color rgb 1 }} }}
         sphere {{ <0.5, 0.5, 1>, 0.3 pigment {{ color rgb <1, 0, 0> }} }}"
    );
    let (f, s) = film(&scene, 64, 48);
    assert!(all_finite(&f, 64, 48));
    // Only the sphere is there: the background (black) everywhere else.
    let lit = (0..48)
        .flat_map(|y| (0..64).map(move |x| (x, y)))
        .filter(|&(x, y)| f.get(x, y).max_element() > 0.0)
        .count();
    assert!(lit > 0 && lit < 64 * 48 / 4, "{lit} lit pixels");
    assert_eq!(s.camera_rays, 64 * 48);
}

// ---------------------------------------------------------------------------------------------
// Glass
// ---------------------------------------------------------------------------------------------

/// A far checker seen through parallel-faced glass inside parallel-faced water: a ray leaves
/// every slab in the direction it entered, so the far pattern is where it would be without
/// them, shifted by a few units that are below a pixel at that distance. A wrong ior on any
/// crossing (glass to air instead of glass to water) bends the ray and moves the pattern.
fn slabs(glass: &str) -> String {
    format!(
        "global_settings {{ max_trace_level 20 }}
         camera {{ location <0, 0, -30> look_at 0 angle 20 }}
         plane {{ z, 1e4 pigment {{ checker color rgb 1 color rgb 0 scale 700 }} finish {{ ambient 1 diffuse 0 }} }}
         {glass}"
    )
}

#[test]
fn nested_glass_keeps_the_right_ior_on_every_crossing() {
    let clear = "pigment { color rgbf <1, 1, 1, 1> } finish { ambient 0 diffuse 0 }";
    let base = render_text(&slabs(""), 160, 120);
    let water_and_glass = format!(
        "box {{ <-20, -20, -8>, <20, 20, 8> {clear} interior {{ ior 1.33 }} }}
         box {{ <-10, -10, -0.5>, <10, 10, 0.5> {clear} interior {{ ior 1.5 }} rotate y*20 }}"
    );
    // The rays do go through the glass.
    let (_, s) = film(&slabs(&water_and_glass), 40, 30);
    assert!(
        s.refracted_rays >= 4 * 40 * 30,
        "{} refracted rays",
        s.refracted_rays
    );
    let m = compare(&render_text(&slabs(&water_and_glass), 160, 120), &base);
    println!("water and glass: RMSE {:.5}, {:.3}% off", m.0, m.1 * 100.0);
    assert!(within_tolerance(m), "{m:?}");
    // Glass in water in glass: three nested slabs.
    let three = format!(
        "{water_and_glass}
         box {{ <-8, -8, -0.2>, <8, 8, 0.2> {clear} interior {{ ior 1.9 }} rotate z*30 rotate y*20 }}"
    );
    let m = compare(&render_text(&slabs(&three), 160, 120), &base);
    assert!(within_tolerance(m), "{m:?}");
    // The test can fail: a wedge of glass (faces not parallel) does move the pattern.
    let wedge = format!(
        "intersection {{ box {{ <-10, -10, -0.5>, <10, 10, 3> }} plane {{ z, 0 rotate y*15 }} {clear} interior {{ ior 1.5 }} }}"
    );
    let m = compare(&render_text(&slabs(&wedge), 160, 120), &base);
    assert!(!within_tolerance(m), "a wedge should bend the rays: {m:?}");
}

#[test]
fn total_internal_reflection_reflects_everything_and_fresnel_conserves() {
    let n = DVec3::Y;
    for k in 0..=90 {
        let a = (k as f64).to_radians();
        let d = DVec3::new(a.sin(), -a.cos(), 0.0);
        // Glass to air (eta = 1.5): beyond the critical angle nothing is transmitted.
        let critical = (1.0f64 / 1.5).asin();
        match refract(d, n, 1.5) {
            Some(t) => {
                assert!(a <= critical + 1e-12, "refracted at {k} degrees");
                assert!((t.length() - 1.0).abs() < 1e-12);
                // Snell: sin t = eta sin i.
                assert!((t.x - 1.5 * d.x).abs() < 1e-12);
            }
            None => {
                assert!(a >= critical - 1e-12, "total reflection at {k} degrees");
                assert_eq!(fresnel(a.cos(), 1.0 / 1.5), 1.0);
            }
        }
        // Air to glass: reflectance in 0..1, rising to 1 at grazing.
        let r = fresnel(a.cos(), 1.5);
        assert!((0.0..=1.0).contains(&r));
    }
    assert!((fresnel(1.0, 1.5) - 0.04).abs() < 1e-12);
    assert!(fresnel(1e-9, 1.5) > 0.999);
}

// ---------------------------------------------------------------------------------------------
// Recursion
// ---------------------------------------------------------------------------------------------

#[test]
fn the_tracer_never_recurses_past_its_limit() {
    for level in [1, 2, 5, 12] {
        let (f, s) = film(
            &format!(
                "global_settings {{ max_trace_level {level} adc_bailout 0 }}
                 camera {{ location <0, 0, -1> look_at <0, 0, 1> angle 30 }}
                 light_source {{ <0, 0.5, 0> color rgb 1 }}
                 plane {{ z, 2 pigment {{ color rgb 1 }} finish {{ reflection 1 }} }}
                 plane {{ z, -2 pigment {{ color rgb 1 }} finish {{ reflection 1 }} }}"
            ),
            16,
            12,
        );
        assert!(all_finite(&f, 16, 12));
        assert_eq!(s.deepest, level, "max_trace_level {level}");
        assert!(s.depth_cutoffs > 0);
    }
    // 2,000 ior-1 surfaces stacked: rays pass straight through without a level each, so they
    // are bounded separately; the render ends, finite.
    let (f, s) = film(
        "camera { location <0, 0, -5> look_at 0 }
         #declare I = 0;
         #while (I < 2000) plane { z, I*0.001 pigment { color rgbf <1, 1, 1, 1> } } #declare I = I + 1; #end",
        4,
        3,
    );
    assert!(all_finite(&f, 4, 3));
    assert!(s.transmitted_rays >= 12 * 512);
    assert!(s.depth_cutoffs >= 12);
}

// ---------------------------------------------------------------------------------------------
// Properties
// ---------------------------------------------------------------------------------------------

/// How far `p` is from the surface of `shape`, by the shape's own equation.
fn residual(shape: &Shape, p: DVec3) -> f64 {
    match shape {
        Shape::Sphere(s) => ((p - s.centre).length() - s.radius.abs()).abs(),
        Shape::Plane(pl) => (pl.normal.dot(p) - pl.distance).abs(),
        // The sum over its gradient: the distance to first order.
        Shape::Quadric(q) => q.value(p).abs() / q.gradient(p).length().max(f64::MIN_POSITIVE),
        Shape::Poly(q) => q.value(p).abs() / q.gradient(p).length().max(f64::MIN_POSITIVE),
        Shape::Box(b) => {
            // On one face and inside the others.
            let d = (p - b.min).abs().min((p - b.max).abs()).min_element();
            let outside = (b.min - p).max(p - b.max).max(DVec3::ZERO).max_element();
            d.max(outside)
        }
        Shape::Torus(t) => {
            let ring = (p.x * p.x + p.z * p.z).sqrt() - t.major;
            ((ring * ring + p.y * p.y).sqrt() - t.minor).abs()
        }
        Shape::Disc(d) => {
            let off = p - d.centre;
            let plane = d.normal.dot(off).abs();
            let r = (off - d.normal * d.normal.dot(off)).length();
            plane
                .max((r - d.radius).max(0.0))
                .max((d.hole - r).max(0.0))
        }
        Shape::Cone(c) => {
            let axis = (c.cap - c.base).normalize();
            let len = (c.cap - c.base).length();
            let h = (p - c.base).dot(axis);
            let r = (p - c.base - axis * h).length();
            let wall_r = c.base_radius + (c.cap_radius - c.base_radius) * (h / len);
            let wall = (r - wall_r)
                .abs()
                .max((-h).max(0.0))
                .max((h - len).max(0.0));
            let caps = h.abs().min((h - len).abs());
            let cap_r = if h.abs() < (h - len).abs() {
                c.base_radius
            } else {
                c.cap_radius
            };
            let cap = if c.open {
                f64::INFINITY
            } else {
                caps.max((r - cap_r).max(0.0))
            };
            wall.min(cap)
        }
        Shape::Prism(pr) => pr.residual(p),
        Shape::Lathe(l) => l.residual(p),
        Shape::Sor(s) => s.residual(p),
        // The least distance from the surface of any of its swept spheres: zero on the
        // outer surface, below zero (so off) at a buried point.
        Shape::SphereSweep(s) => s.residual(p),
        Shape::HeightField(f) => f.residual(p),
        Shape::Julia(j) => j.residual(p),
        Shape::Polygon(pg) => {
            let (n, d) = pg.plane();
            (n.dot(p) - d).abs()
        }
        Shape::Superellipsoid(e) => {
            e.value(p).abs() / e.gradient(p).length().max(f64::MIN_POSITIVE)
        }
        Shape::Blob(b) => {
            let (v, g) = b.field(p);
            (v - b.threshold()).abs() / g.length().max(f64::MIN_POSITIVE)
        }
        Shape::Triangle(_) | Shape::Mesh(_) | Shape::Bicubic(_) => 0.0,
        // Found to its accuracy only, as POV-Ray finds it: see the isosurface tests.
        Shape::Isosurface(_) => 0.0,
        Shape::Ovus(o) => {
            // The nearest of its three surfaces, each where it is the surface.
            let (lo, hi) = o.band();
            if p.y < lo {
                (p.length() - o.bottom).abs()
            } else if p.y > hi {
                ((p - DVec3::new(0.0, o.bottom, 0.0)).length() - o.top).abs()
            } else {
                o.band_distance(p)
            }
        }
        Shape::Text(t) => {
            // On a cap's plane, or on a wall: within the caps and on one of the (straight)
            // segments, seen along z.
            let (z0, z1) = t.caps();
            let cap = (p.z - z0).abs().min((p.z - z1).abs());
            let q = p.truncate();
            let wall = t
                .segments()
                .map(|s| match *s {
                    Segment::Line(a, b) => {
                        let ab = b - a;
                        let u = ((q - a).dot(ab) / ab.length_squared()).clamp(0.0, 1.0);
                        (a + ab * u - q).length()
                    }
                    Segment::Quad(..) => f64::INFINITY,
                })
                .fold(f64::INFINITY, f64::min)
                .max((z0 - p.z).max(p.z - z1).max(0.0));
            cap.min(wall)
        }
    }
}

/// A square ring glyph, `k` wide, extruded `0.4 k`: straight walls, a hole.
fn text_ring(k: f64) -> Shape {
    let v = |x, y| DVec2::new(x, y) * k;
    let polygon = |p: &[DVec2]| -> Vec<Segment> {
        (0..p.len())
            .map(|i| Segment::Line(p[i], p[(i + 1) % p.len()]))
            .collect()
    };
    let outer = polygon(&[v(-0.5, -0.5), v(-0.4, 0.6), v(0.5, 0.5), v(0.6, -0.4)]);
    let inner = polygon(&[v(-0.2, -0.2), v(0.2, -0.2), v(0.2, 0.2), v(-0.2, 0.2)]);
    let glyph = Glyph::new(&[outer, inner]).expect("the ring has area");
    let bounds = (v(-0.5, -0.5), v(0.6, 0.6));
    Shape::Text(std::sync::Arc::new(Text::new(vec![glyph], 0.4 * k, bounds)))
}

fn shapes(k: f64) -> Vec<Shape> {
    let v = |x, y, z| DVec3::new(x, y, z) * k;
    let mut shapes = vec![
        Shape::Sphere(Sphere::new(v(0.3, -0.2, 0.1), 0.9 * k)),
        Shape::Plane(Plane::new(DVec3::new(0.3, 1.0, -0.2), 0.4 * k).unwrap()),
        Shape::Box(BoxShape::new(v(-1.0, -0.5, -0.7), v(0.8, 1.1, 0.6))),
        Shape::Torus(Torus::new(1.0 * k, 0.3 * k)),
        // A spindle torus (its minor radius the larger), and both kinds of ovus.
        Shape::Torus(Torus::new(0.4 * k, 0.9 * k)),
        Shape::Ovus(prism::geometry::Ovus::new(1.0 * k, 0.5 * k)),
        Shape::Ovus(prism::geometry::Ovus::new(0.6 * k, 1.0 * k)),
        // An ellipsoid with a mixed term, centred off the origin: (x - 0.2k)^2/k^2 + ...
        Shape::Quadric(Quadric {
            square: DVec3::new(1.0, 1.5, 0.8) / (k * k),
            mixed: DVec3::new(0.3, 0.0, 0.0) / (k * k),
            linear: DVec3::new(-0.4, 0.0, 0.0) / k,
            constant: 0.04 - 1.0,
        }),
        Shape::Disc(
            Disc::new(
                v(0.1, 0.2, 0.0),
                DVec3::new(0.2, 1.0, 0.3),
                1.1 * k,
                0.3 * k,
            )
            .unwrap(),
        ),
        Shape::Cone(
            Cone::new(v(0.0, -1.0, 0.0), 0.8 * k, v(0.2, 1.0, 0.1), 0.3 * k, false).unwrap(),
        ),
        Shape::Cone(Cone::cylinder(v(-0.5, -0.8, 0.2), v(0.6, 0.9, -0.3), 0.5 * k, true).unwrap()),
        Shape::Triangle(Box::new(
            Triangle::new(
                v(-1.0, -1.0, 0.2),
                v(1.0, -0.8, 0.0),
                v(0.1, 1.2, -0.3),
                None,
            )
            .unwrap(),
        )),
        text_ring(k),
        quartic_torus(k),
        prism_of(Spline::Cubic, Sweep::Linear, k),
        prism_of(Spline::Bezier, Sweep::Conic, k),
        prism_of(Spline::Quadratic, Sweep::Linear, k),
        lathe_of(Spline::Cubic, k),
        lathe_of(Spline::Bezier, k),
        lathe_of(Spline::Linear, k),
        sor_of(k),
        blob_of(k),
        polygon_of(k),
        // Unit-sized in their own space at every k: seen small or huge.
        Shape::Superellipsoid(Superellipsoid::new(0.3, 2.5).expect("positive")),
        Shape::Superellipsoid(Superellipsoid::new(2.5, 0.4).expect("positive")),
        height_field_of(),
    ];
    // Below a hundredth the sweep's polynomial has every coefficient under POV-Ray's absolute
    // 1e-10, which drops them as POV-Ray does (and so loses the envelope, as POV-Ray does).
    if k >= 1e-2 {
        shapes.extend(
            [
                SweepSpline::Linear,
                SweepSpline::BSpline,
                SweepSpline::Cubic,
            ]
            .map(|s| sweep_of(s, k)),
        );
    }
    shapes
}

/// A sphere sweep about `k` across, steered by six spheres of changing radius (a cubic_spline
/// one passes through the middle four, a b_spline one through none).
fn sweep_of(spline: SweepSpline, k: f64) -> Shape {
    let v = |x, y, z| DVec3::new(x, y, z) * k;
    let spheres = [
        (v(-0.9, -0.5, 0.2), 0.15 * k),
        (v(-0.6, 0.4, -0.1), 0.3 * k),
        (v(-0.1, -0.2, 0.3), 0.2 * k),
        (v(0.3, 0.5, 0.0), 0.35 * k),
        (v(0.7, -0.3, -0.3), 0.1 * k),
        (v(0.5, -0.6, 0.4), 0.25 * k),
    ];
    Shape::SphereSweep(std::sync::Arc::new(
        SphereSweep::new(spline, &spheres, 1e-6).expect("enough spheres"),
    ))
}

/// A prism `k` across: a closed curve of the spline's kind with a hole in it (a smaller copy,
/// turned), swept from -0.6k to 0.8k (a conic sweep from 0.2k, the curve `1/k` the size so
/// that the shape is `k` across at the top).
fn prism_of(spline: Spline, sweep: Sweep, k: f64) -> Shape {
    let ring = |r: f64, turn: f64| -> Vec<DVec2> {
        (0..6)
            .map(|i| {
                let a = turn + f64::from(i) * std::f64::consts::TAU / 6.0;
                DVec2::new(a.cos(), a.sin()) * r * (1.0 + 0.2 * f64::from(i % 2))
            })
            .collect()
    };
    let curve = |r: f64, turn: f64| -> Vec<DVec2> {
        let p = ring(r, turn);
        match spline {
            // Control point, the closed ring, (for cubic) the closing control point.
            Spline::Quadratic => [&p[5..], &p[..], &p[..1]].concat(),
            Spline::Cubic => [&p[5..], &p[..], &p[..2]].concat(),
            Spline::Linear => [&p[..], &p[..1]].concat(),
            Spline::Bezier => (0..6)
                .flat_map(|i| {
                    let (a, b) = (p[i], p[(i + 1) % 6]);
                    let bulge = DVec2::new(-(b - a).y, (b - a).x) * 0.3;
                    [
                        a,
                        a + (b - a) / 3.0 + bulge,
                        a + (b - a) * 2.0 / 3.0 + bulge,
                        b,
                    ]
                })
                .collect(),
        }
    };
    let size = match sweep {
        Sweep::Linear => k,
        Sweep::Conic => 1.0 / 0.8,
    };
    let mut points = curve(0.5 * size, 0.0);
    points.extend(curve(0.2 * size, 0.4));
    let (h0, h1) = match sweep {
        Sweep::Linear => (-0.6 * k, 0.8 * k),
        Sweep::Conic => (0.2 * k, 0.8 * k),
    };
    Shape::Prism(std::sync::Arc::new(
        Prism::new(spline, sweep, h0, h1, &points).expect("a closed curve"),
    ))
}

/// A tilted polygon `k` across with a hole.
fn polygon_of(k: f64) -> Shape {
    let t = |x: f64, y: f64| DVec3::new(x, y, 0.3 * x - 0.2 * y) * k;
    let points = [
        t(-1.0, -1.0),
        t(1.0, -0.8),
        t(0.9, 1.0),
        t(-0.8, 0.9),
        t(-1.0, -1.0),
        t(-0.3, -0.3),
        t(0.3, -0.3),
        t(0.0, 0.4),
        t(-0.3, -0.3),
    ];
    Shape::Polygon(std::sync::Arc::new(Polygon::new(&points).expect("flat")))
}

/// Three spheres, a cylinder and a negative sphere, one of them stretched and turned, `k` across.
fn blob_of(k: f64) -> Shape {
    let v = |x, y, z| DVec3::new(x, y, z) * k;
    let mut stretched = Component::sphere(v(0.3, 0.0, 0.0), 0.4 * k, 1.0);
    stretched.transform(&Transform::scale(DVec3::new(1.5, 0.7, 1.0)));
    stretched.transform(&Transform::rotate(DVec3::new(0.0, 0.0, 30.0)));
    let components = vec![
        Component::sphere(v(-0.4, 0.1, 0.0), 0.5 * k, 1.0),
        stretched,
        Component::sphere(v(0.0, 0.4, 0.2), 0.35 * k, 1.5),
        Component::cylinder(v(-0.5, -0.5, 0.0), v(0.5, -0.4, 0.3), 0.3 * k, 2.0).expect("a length"),
        Component::sphere(v(0.0, 0.0, 0.0), 0.25 * k, -1.0),
    ];
    Shape::Blob(std::sync::Arc::new(
        Blob::new(components, 0.4).expect("components"),
    ))
}

/// A vase-like lathe `k` high: a profile of the spline's kind from the axis out and back.
fn lathe_of(spline: Spline, k: f64) -> Shape {
    let v = |r: f64, y: f64| DVec2::new(r, y) * k;
    let points = match spline {
        Spline::Bezier => vec![
            v(0.0, -0.5),
            v(0.6, -0.5),
            v(0.7, 0.0),
            v(0.3, 0.2),
            v(0.3, 0.2),
            v(0.1, 0.3),
            v(0.5, 0.5),
            v(0.0, 0.5),
        ],
        _ => vec![
            v(0.0, -0.7),
            v(0.05, -0.5),
            v(0.6, -0.4),
            v(0.3, 0.0),
            v(0.45, 0.4),
            v(0.02, 0.5),
            v(0.0, 0.7),
        ],
    };
    Shape::Lathe(std::sync::Arc::new(
        Lathe::new(spline, &points).expect("a curve"),
    ))
}

/// A 40 × 30 field of two waves, smooth: unit-sized in its own space.
fn height_field_of() -> Shape {
    let (w, h) = (40, 30);
    let heights = (0..w * h)
        .map(|k| {
            let (x, z) = ((k % w) as f64 / 39.0, (k / w) as f64 / 29.0);
            (32768.0 + 30000.0 * (x * 7.0).sin() * (z * 5.0).cos()) as u16
        })
        .collect();
    Shape::HeightField(std::sync::Arc::new(
        HeightField::new(w, h, heights, 0.0, true).expect("a grid"),
    ))
}

/// A vase-like sor `k` high, narrow at the base (its cap a small disc) and pinched at the neck.
fn sor_of(k: f64) -> Shape {
    let v = |r: f64, y: f64| DVec2::new(r, y) * k;
    let points = [
        v(0.0, -0.7),
        v(0.1, -0.5),
        v(0.6, -0.3),
        v(0.25, 0.1),
        v(0.4, 0.4),
        v(0.5, 0.5),
        v(0.3, 0.7),
    ];
    Shape::Sor(std::sync::Arc::new(
        Sor::new(&points).expect("rising heights"),
    ))
}

/// The torus (x² + y² + z² + (R² - r²))² - 4R²(x² + z²) as a quartic, R = 0.9k, r = 0.3k, in
/// POV-Ray's order of terms (x⁴, x³y, ..., 1).
fn quartic_torus(k: f64) -> Shape {
    let (r2, s2) = ((0.9 * k).powi(2), (0.3 * k).powi(2));
    let a = r2 - s2;
    let mut c = [0.0; 35];
    c[0] = 1.0; // x⁴
    c[4] = 2.0; // x²y²
    c[7] = 2.0; // x²z²
    c[9] = 2.0 * a - 4.0 * r2; // x²
    c[20] = 1.0; // y⁴
    c[23] = 2.0; // y²z²
    c[25] = 2.0 * a; // y²
    c[30] = 1.0; // z⁴
    c[32] = 2.0 * a - 4.0 * r2; // z²
    c[34] = a * a;
    Shape::Poly(std::sync::Arc::new(
        Poly::new(4, &c).expect("35 coefficients"),
    ))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn random_rays_hit_every_shape_on_its_surface_with_unit_normals(
        exp in -3i32..=5,
        ox in -1.0f64..1.0, oy in -1.0f64..1.0, oz in -1.0f64..1.0,
        tx in -1.0f64..1.0, ty in -1.0f64..1.0, tz in -1.0f64..1.0,
        dist in 1.5f64..20.0,
    ) {
        let k = 10f64.powi(exp);
        let o = DVec3::new(ox, oy, oz).normalize_or(DVec3::X) * dist * k;
        let target = DVec3::new(tx, ty, tz) * k;
        let dir = (target - o).normalize();
        let ray = Ray::new(o, dir);
        for shape in shapes(k) {
            if let Some(h) = shape.intersect(&ray, 0.0, f64::INFINITY) {
                prop_assert!(h.t.is_finite() && h.t > 0.0);
                prop_assert!(h.point.is_finite() && h.normal.is_finite() && h.shading.is_finite());
                prop_assert!((h.normal.length() - 1.0).abs() < 1e-12, "normal {}", h.normal);
                prop_assert!((h.shading.length() - 1.0).abs() < 1e-12);
                let scale = k.max(h.point.abs().max_element());
                let r = residual(&shape, h.point);
                prop_assert!(r <= 1e-9 * scale, "{shape:?}: residual {r:e} at {} (scale {scale:e})", h.point);
                // The point is where the ray says.
                let along = (ray.at(h.t) - h.point).length();
                prop_assert!(along <= 1e-9 * scale, "{along:e} off the ray");
            }
        }
    }
}

/// A random little scene: a few shapes of random kinds, sizes and finishes.
fn random_scene(seed: u64) -> String {
    let mut s = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut out = String::from(
        "global_settings { max_trace_level 8 }\ncamera { location <0, 2, -6> look_at 0 }\nlight_source { <3, 5, -4> color rgb 1 }\nlight_source { <-4, 2, -1> color rgb 0.5 area_light <1, 0, 0>, <0, 1, 0>, 3, 3 }\n",
    );
    for _ in 0..6 {
        let (x, y, z) = (next() * 4.0 - 2.0, next() * 3.0 - 1.0, next() * 4.0 - 1.0);
        let size = 10f64.powf(next() * 4.0 - 3.0);
        let shape = match (next() * 6.0) as u32 {
            0 => format!("sphere {{ <{x}, {y}, {z}>, {size} }}"),
            1 => format!(
                "box {{ <{x}, {y}, {z}>, <{}, {}, {}> }}",
                x + size,
                y + size,
                z + size * 0.5
            ),
            2 => format!(
                "torus {{ {size}, {} rotate x*{} translate <{x}, {y}, {z}> }}",
                size * 0.3,
                next() * 90.0
            ),
            3 => format!(
                "cylinder {{ <{x}, {y}, {z}>, <{}, {}, {z}>, {} }}",
                x + size,
                y + size * 2.0,
                size * 0.4
            ),
            4 => format!(
                "cone {{ <{x}, {y}, {z}>, {size}, <{x}, {}, {z}>, 0 }}",
                y + size
            ),
            _ => format!(
                "plane {{ <{}, 1, {}>, {} }}",
                next() - 0.5,
                next() - 0.5,
                y - 1.0
            ),
        };
        let finish = match (next() * 4.0) as u32 {
            0 => "finish { reflection 0.8 }".to_string(),
            1 => "finish { phong 1 phong_size 200 specular 0.5 roughness 0.001 }".to_string(),
            _ => String::new(),
        };
        let pigment = if next() < 0.4 {
            format!(
                "pigment {{ color rgbf <1, 1, 1, {}> }} interior {{ ior {} }}",
                next(),
                1.0 + next()
            )
        } else {
            format!(
                "pigment {{ color rgb <{}, {}, {}> }}",
                next(),
                next(),
                next()
            )
        };
        out.push_str(&format!("object {{ {shape} {pigment} {finish} }}\n"));
    }
    out
}

#[test]
fn random_scenes_render_without_nan_or_infinity() {
    for seed in 0..40 {
        let text = random_scene(seed);
        let (f, s) = film(&text, 24, 18);
        assert!(all_finite(&f, 24, 18), "seed {seed}:\n{text}");
        assert!(s.deepest <= 8, "seed {seed}: level {}", s.deepest);
    }
}

/// A julia fractal met from every side: hits are on the inside side within 1e-6 of the
/// surface, with unit normals, and a ray starting at a hit passes out through it (no crossing
/// nearer than 1e-4, as POV-Ray has it), for both algebras.
#[test]
fn rays_at_a_julia_fractal_stop_at_its_surface() {
    use prism::geometry::Primitive;
    use prism::geometry::julia::{Algebra, JuliaFn};
    let fractals = [
        (
            Algebra::Quaternion,
            JuliaFn::Sqr,
            [-0.083, 0.0, -0.83, -0.025],
        ),
        (Algebra::Quaternion, JuliaFn::Cube, [-0.03, 0.5, -0.2, -0.5]),
        (
            Algebra::Hypercomplex,
            JuliaFn::Sqr,
            [-0.745, 0.0, 0.113, 0.05],
        ),
    ];
    let mut hits = 0;
    for (algebra, func, c) in fractals {
        let j = prism::geometry::Julia::new(c, algebra, func, 8, 20.0, [0.0, 0.0, 0.0, 1.0], 0.0)
            .expect("a legal function");
        for k in 0..200 {
            let a = k as f64 * 2.399963;
            let z = 1.0 - 2.0 * (k as f64 + 0.5) / 200.0;
            let r = (1.0 - z * z).sqrt();
            let dir = -DVec3::new(r * a.cos(), z, r * a.sin());
            let ray = Ray::new(-dir * 5.0, dir);
            let Some(h) = j.intersect(&ray, 0.0, f64::INFINITY) else {
                continue;
            };
            hits += 1;
            assert!(h.point.is_finite() && (h.normal.length() - 1.0).abs() < 1e-12);
            assert!(j.inside(h.point), "{algebra:?} {func:?}: the hit is inside");
            assert!(
                j.residual(h.point) <= 1e-6,
                "{algebra:?} {func:?}: {}",
                j.residual(h.point)
            );
            let out = Ray::new(h.point, -dir);
            assert!(j.intersect(&out, 0.0, f64::INFINITY).is_none());
        }
    }
    assert!(hits > 300, "{hits} of 600 rays hit");
}

/// An isosurface whose `max_gradient` is too low renders without NaN, and the render says so
/// with the steepest slope its rays met (POV-Ray found 4.033 on this sphere rendered at 96×72;
/// a slope along rays, so at least the sphere's 2 at its surface and at most its 6.93 in the
/// container's corners); one whose `max_gradient` is about right says nothing.
#[test]
fn a_too_low_max_gradient_is_reported_with_the_slope_found() {
    let scene = |g: f64| {
        format!(
            "camera {{ location <0, 1.5, -4> look_at 0 angle 40 }}
             light_source {{ <5, 10, -10> rgb 1 }}
             isosurface {{ function {{ x*x + y*y + z*z - 1 }} contained_by {{ box {{ -2, 2 }} }}
               max_gradient {g} pigment {{ rgb <1, 0.6, 0.3> }} }}"
        )
    };
    for (g, warned) in [(2.5, true), (5.5, false)] {
        let loaded = load_text(&scene(g), &root()).expect("loads");
        let prepared = prism::prepare(&loaded.scene, &Antialias::off()).expect("prepares");
        let opts = RenderOptions {
            width: 96,
            height: 72,
            aa: Antialias::off(),
        };
        let (film, _) = prism::render(&prepared, &opts, None, None).expect("not cancelled");
        assert!(
            film.pixels.iter().all(|p| p.is_finite()),
            "NaN at max_gradient {g}"
        );
        let notes = prism::render::notes::after_render(&loaded.scene);
        assert_eq!(!notes.is_empty(), warned, "max_gradient {g}: {notes:?}");
        if warned {
            let m = &notes[0].message;
            let found: f64 = m["the steepest gradient found was ".len()..]
                .split(',')
                .next()
                .and_then(|v| v.parse().ok())
                .unwrap_or_else(|| panic!("no value in {m}"));
            assert!((2.0..6.93).contains(&found), "{m}");
        }
    }
}
