//! Meshes: the BVH and the octree agree with brute force, smooth normals face out, declared
//! meshes are shared, and the benchmark scenes load unmodified.

mod common;

use std::sync::Arc;

use common::*;
use glam::DVec3;
use prism::geometry::Shape;
use prism::geometry::mesh::Mesh;
use prism::geometry::triangle::{Shear, intersect};
use prism::math::Ray;
use prism::scene::Geometry;
use rayon::prelude::*;

fn asset(name: &str) -> Mesh {
    prism::obj::load(&root().join("assets").join(name), false).expect("asset loads")
}

/// The nearest hit by testing every triangle.
fn brute_force(mesh: &Mesh, ray: &Ray) -> Option<f64> {
    let shear = Shear::new(ray.dir);
    let mut best = f64::INFINITY;
    for [a, b, c] in mesh.all_corners() {
        if let Some((t, _)) = intersect(ray.origin, &shear, a, b, c, 0.0, best) {
            best = t;
        }
    }
    best.is_finite().then_some(best)
}

/// Every triangle, in runs of 16 neighbours (the mesh's own leaf order keeps a run close
/// together); a run whose box, padded by a millionth of the mesh's size, the ray misses cannot
/// hold the nearest hit, so it is skipped. This is brute force made affordable for 100,000 rays
/// against 235,000 triangles; `exhaustive_search_equals_brute_force` checks it against the plain
/// loop. It shares nothing with the BVH or the octree but the triangle test.
struct Exhaustive {
    tris: Vec<[DVec3; 3]>,
    runs: Vec<(DVec3, DVec3, std::ops::Range<usize>)>,
}

impl Exhaustive {
    fn new(mesh: &Mesh) -> Exhaustive {
        let extent = (mesh.bounds.max - mesh.bounds.min).max_element();
        let pad = DVec3::splat(extent * 1e-6);
        let tris = mesh.all_corners();
        let runs = (0..tris.len())
            .step_by(16)
            .map(|start| {
                let range = start..(start + 16).min(tris.len());
                let (mut lo, mut hi) = (DVec3::INFINITY, DVec3::NEG_INFINITY);
                for tri in &tris[range.clone()] {
                    for &v in tri {
                        lo = lo.min(v);
                        hi = hi.max(v);
                    }
                }
                (lo - pad, hi + pad, range)
            })
            .collect();
        Exhaustive { tris, runs }
    }

    fn crosses(ray: &Ray, lo: DVec3, hi: DVec3, tmax: f64) -> bool {
        let (mut t0, mut t1) = (0.0f64, tmax);
        for k in 0..3 {
            let (o, d) = (ray.origin[k], ray.dir[k]);
            if d == 0.0 {
                if o < lo[k] || o > hi[k] {
                    return false;
                }
                continue;
            }
            let (a, b) = ((lo[k] - o) / d, (hi[k] - o) / d);
            t0 = t0.max(a.min(b));
            t1 = t1.min(a.max(b));
        }
        t0 <= t1
    }

    fn nearest(&self, ray: &Ray) -> Option<f64> {
        let shear = Shear::new(ray.dir);
        let mut best = f64::INFINITY;
        for (lo, hi, range) in &self.runs {
            if !Self::crosses(ray, *lo, *hi, best) {
                continue;
            }
            for [a, b, c] in &self.tris[range.clone()] {
                if let Some((t, _)) = intersect(ray.origin, &shear, *a, *b, *c, 0.0, best) {
                    best = t;
                }
            }
        }
        best.is_finite().then_some(best)
    }
}

/// The BVH (8-wide and binary traversals) and the octree find exactly the exhaustive search's
/// nearest hit on 100,000 random rays.
fn agree(name: &str) {
    let mesh = asset(name);
    let octree = mesh.with_octree();
    let binary = mesh.traversed_by(prism::geometry::mesh::AccelKind::Bvh2);
    let reference = Exhaustive::new(&mesh);
    let rays = 100_000;
    let set = prism::bench::incoherent(&mesh, rays, 7);
    let results: Vec<(Option<f64>, Option<String>)> = set
        .rays
        .par_iter()
        .enumerate()
        .map(|(i, r)| {
            let want = reference.nearest(r);
            let bvh = mesh.nearest(r, 0.0, f64::INFINITY).0.map(|h| h.t);
            let oct = octree.nearest(r, 0.0, f64::INFINITY).0.map(|h| h.t);
            let bin = binary.nearest(r, 0.0, f64::INFINITY).0.map(|h| h.t);
            let bad = (bvh != want || oct != want || bin != want).then(|| {
                format!("ray {i}: exhaustive {want:?}, bvh {bvh:?}, binary {bin:?}, octree {oct:?}")
            });
            (want, bad)
        })
        .collect();
    let hits = results.iter().filter(|(w, _)| w.is_some()).count();
    let mismatches: Vec<&String> = results.iter().filter_map(|(_, b)| b.as_ref()).collect();
    assert!(
        hits > rays / 4,
        "{name}: only {hits} hits; the rays do not test much"
    );
    assert!(
        mismatches.is_empty(),
        "{name}: {} of {rays} rays differ, first: {}",
        mismatches.len(),
        mismatches[0]
    );
}

#[test]
fn exhaustive_search_equals_brute_force() {
    for (name, n) in [("bunny.obj", 20_000), ("bunny_x64.obj", 1_000)] {
        let mesh = asset(name);
        let reference = Exhaustive::new(&mesh);
        let set = prism::bench::incoherent(&mesh, n, 11);
        let differ = set
            .rays
            .par_iter()
            .filter(|r| reference.nearest(r) != brute_force(&mesh, r))
            .count();
        assert_eq!(differ, 0, "{name}");
    }
}

#[test]
fn bvh_and_octree_find_the_brute_force_nearest_hit_on_the_teapot() {
    agree("teapot.obj");
}

#[test]
fn bvh_and_octree_find_the_brute_force_nearest_hit_on_the_bunny() {
    agree("bunny.obj");
}

#[test]
fn bvh_and_octree_find_the_brute_force_nearest_hit_on_bunny_x4() {
    agree("bunny_x4.obj");
}

#[test]
fn bvh_and_octree_find_the_brute_force_nearest_hit_on_bunny_x16() {
    agree("bunny_x16.obj");
}

#[test]
fn bvh_and_octree_find_the_brute_force_nearest_hit_on_bunny_x64() {
    agree("bunny_x64.obj");
}

#[test]
fn smooth_normals_of_a_closed_mesh_face_out() {
    let mesh = prism::obj::load(&root().join("assets/bunny.obj"), true).unwrap();
    let centre = (mesh.bounds.min + mesh.bounds.max) * 0.5;
    let mut outward = 0;
    for i in 0..mesh.len() {
        let [a, b, c] = mesh.corners(i);
        // OBJ's winding: counter-clockwise faces face out.
        let geo = (b - a).cross(c - a).normalize();
        let attr = mesh.attrs[i];
        let n = (mesh.normals[attr.normals[0] as usize]
            + mesh.normals[attr.normals[1] as usize]
            + mesh.normals[attr.normals[2] as usize])
            .normalize();
        // Interpolated normals lean the same way as the faces.
        assert!(
            n.dot(geo) > 0.0,
            "triangle {i}: normal {n} against face {geo}"
        );
        if n.dot((a + b + c) / 3.0 - centre) > 0.0 {
            outward += 1;
        }
    }
    // And they point out of the bunny (most of them away from its centre).
    assert!(outward * 10 > mesh.len() * 7, "{outward} of {}", mesh.len());
}

#[test]
fn degenerate_triangles_in_a_mesh_are_dropped_and_never_hit() {
    let l = load_text(
        "mesh { triangle { <0,0,0>, <1,0,0>, <2,0,0> } triangle { <0,0,0>, <1,0,0>, <0,1,0> } }",
        &root(),
    )
    .unwrap();
    let Geometry::Shape(Shape::Mesh(m)) = &l.scene.objects[0].geometry else {
        panic!("not a mesh");
    };
    assert_eq!(m.len(), 1);
    let along = Ray::new(DVec3::new(-1.0, 0.0, 0.0), DVec3::X);
    let (h, _) = m.nearest(&along, 0.0, f64::INFINITY);
    assert!(h.is_none());
}

#[test]
fn a_declared_mesh_is_shared_by_its_objects() {
    let l = load_text(
        "#declare M = mesh { triangle { <0,0,0>, <1,0,0>, <0,1,0> } }
         object { M translate x }
         object { M rotate y*90 }",
        &root(),
    )
    .unwrap();
    let mesh_of = |i: usize| match &l.scene.objects[i].geometry {
        Geometry::Shape(Shape::Mesh(m)) => m.clone(),
        _ => panic!("not a mesh"),
    };
    assert!(Arc::ptr_eq(&mesh_of(0), &mesh_of(1)));
}

#[test]
fn obj_meshes_load_through_the_language() {
    let l = load_text(
        "#declare B = mesh { obj \"assets/bunny.obj\" smooth }\nobject { B }",
        &root(),
    )
    .unwrap();
    let Geometry::Shape(Shape::Mesh(m)) = &l.scene.objects[0].geometry else {
        panic!("not a mesh");
    };
    assert_eq!(m.len(), 3674);
    assert_eq!(m.normals.len(), 1839);
}

#[test]
fn a_bad_obj_is_reported_at_the_obj_naming_file_and_line() {
    let d = tempfile::tempdir().unwrap();
    std::fs::write(
        d.path().join("bad.obj"),
        "v 0 0 0\nv 1 0 0\nv 0 x 0\nf 1 2 3\n",
    )
    .unwrap();
    let f = prism::load(
        prism::Input::Text {
            name: "t.scn",
            text: "mesh { obj \"bad.obj\" }",
            dir: d.path(),
        },
        &prism::LoadOptions::default(),
    )
    .unwrap_err();
    let e = &f.diagnostics[0];
    assert_eq!(e.code, "prism::io::obj");
    assert!(e.message.contains("`bad.obj` line 3"), "{}", e.message);
    assert_eq!(e.span.map(|s| s.start), Some(11));
}

#[test]
fn the_benchmark_scenes_load_unmodified() {
    let dir = root().join("tests/bench");
    for scene in [
        "bunny_flat",
        "bunny_smooth",
        "teapot",
        "teapot_mesh2",
        "spheres",
    ] {
        let img = render_file(&dir.join(format!("{scene}.pov")), 64, 48, 1, &[]);
        // Something is drawn besides the background.
        let distinct: std::collections::HashSet<[u8; 3]> = img.pixels().map(|p| p.0).collect();
        assert!(distinct.len() > 10, "{scene}");
    }
}

#[test]
fn the_big_mesh2_include_loads() {
    // The 14 MB include of bunny_x64.pov, written here from the OBJ (as make_incs.sh does).
    let mesh = asset("bunny_x64.obj");
    let smooth = prism::obj::load(&root().join("assets/bunny_x64.obj"), true).unwrap();
    let d = tempfile::tempdir().unwrap();
    let mut text = String::from("#declare Bunny = mesh2 {\n  vertex_vectors { ");
    // Vertices in file order: the mesh stores triangles, so write one per corner.
    text.push_str(&format!("{},\n", mesh.len() * 3));
    for t in mesh.all_corners() {
        for v in t {
            text.push_str(&format!("    <{:.6},{:.6},{:.6}>,\n", v.x, v.y, v.z));
        }
    }
    text.push_str("  }\n  face_indices { ");
    text.push_str(&format!("{},\n", mesh.len()));
    for i in 0..mesh.len() {
        text.push_str(&format!("    <{},{},{}>,\n", 3 * i, 3 * i + 1, 3 * i + 2));
    }
    text.push_str("  }\n}\n");
    std::fs::write(d.path().join("bunny_x64_smooth.inc"), &text).unwrap();
    let img = render_file(
        &root().join("tests/bench/bunny_x64.pov"),
        64,
        48,
        1,
        &[d.path().to_path_buf()],
    );
    let distinct: std::collections::HashSet<[u8; 3]> = img.pixels().map(|p| p.0).collect();
    assert!(distinct.len() > 10);
    assert_eq!(smooth.len(), mesh.len());
}

/// The same mesh2 written three ways: plain lists (read by the fast path), lists with a comment
/// in them (read by the grammar), and lists with expressions (the fast path hands them back to
/// the grammar). All three make the same triangles, normals and uvs.
#[test]
fn mesh2_lists_read_the_same_by_every_path() {
    let mesh2 = |a: &str, b: &str| {
        format!(
            "#declare Two = 2;
             mesh2 {{
               vertex_vectors {{ 4, <0,0,0>, <1,0,0>,{a} <1,1,0>, <0,1,-1.5e0> }}
               normal_vectors {{ 2, <0,0,-1>, <0, .6, -.8> }}
               uv_vectors {{ 4 <0,0> <1,0>, <1,1>, <0,1> }}
               face_indices {{ 2, <0,1,2>, <0,{b},3> }}
               normal_indices {{ 2, <0,0,1>, <1,1,0> }}
             }}"
        )
    };
    let tris = |text: &str| {
        let l = load_text(text, &root()).unwrap_or_else(|f| {
            let msgs: Vec<String> = f.diagnostics.iter().map(|d| d.plain(&f.sources)).collect();
            panic!("{text}\n{}", msgs.join("\n"))
        });
        let Geometry::Shape(Shape::Mesh(m)) = &l.scene.objects[0].geometry else {
            panic!("not a mesh");
        };
        let mut t: Vec<String> = m.all_corners().iter().map(|c| format!("{c:?}")).collect();
        t.sort();
        (t, m.normals.clone(), m.uvs.clone())
    };
    let fast = tris(&mesh2("", "2"));
    assert_eq!(fast.0.len(), 2);
    assert_eq!(fast.2.len(), 4);
    assert_eq!(tris(&mesh2(" /* a comment */", "2")), fast);
    assert_eq!(tris(&mesh2("", "Two")), fast);
    assert_eq!(tris(&mesh2("", "1+1")), fast);
    // A vector followed by an operator is an expression, not a list entry.
    let shifted = tris(&mesh2("", "2").replace("<0,1,-1.5e0>", "<0,1,-1.5e0> + <0,0,0>"));
    assert_eq!(shifted, fast);
}

/// An error in a list's text points at the exact token, on the fast path's re-parse too.
#[test]
fn an_error_in_a_mesh2_list_points_at_its_token() {
    let text = "mesh2 {\n  vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,Nope> }\n  face_indices { 1, <0,1,2> }\n}";
    let Err(f) = load_text(text, &root()) else {
        panic!("an undeclared name loaded")
    };
    let d = &f.diagnostics[0];
    let span = d.span.expect("a span");
    assert_eq!(&text[span.start as usize..span.end as usize], "Nope");
    // Two commas in a row (POV-Ray: "Expected '>', ',' found instead"); `<0,1,>` is allowed.
    let text = "mesh2 {\n  vertex_vectors { 3, <0,0,0>, <1,0,0>, <0,1,,2> }\n  face_indices { 1, <0,1,2> }\n}";
    let Err(f) = load_text(text, &root()) else {
        panic!("a syntax error loaded")
    };
    let span = f.diagnostics[0].span.expect("a span");
    assert_eq!(span.start as usize, text.find(",,").unwrap() + 1);
}
