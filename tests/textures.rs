//! Textures through the language: images are read once, colour maps can be declared, noise
//! warns once, and pigments read the surface's uv under uv_mapping.

mod common;

use std::sync::Arc;

use common::*;
use prism::scene::PigmentKind;
use prism::scene::texture::PigmentMap;

fn pigment_kind(l: &prism::Loaded, i: usize) -> PigmentKind {
    l.scene.objects[i]
        .texture
        .as_ref()
        .expect("a texture")
        .pigment
        .kind
        .clone()
}

#[test]
fn an_image_used_by_many_objects_is_read_once() {
    let l = load_text(
        "#declare I = pigment { image_map { png \"tests/povray/uvgrid.png\" } }
         #declare K = 0;
         #while (K < 3) sphere { <K, 0, 0>, 0.4 pigment { I } } #declare K = K + 1; #end
         plane { z, 1 pigment { image_map { png \"tests/povray/uvgrid.png\" interpolate 2 } } }
         plane { z, 2 pigment { image_map { png \"tests/povray/uvgrid.png\" gamma 1.8 } } }",
        &root(),
    )
    .unwrap();
    let image = |i| match pigment_kind(&l, i) {
        PigmentKind::Image(m) => m.image,
        other => panic!("not an image map: {other:?}"),
    };
    let first = image(0);
    assert_eq!((first.width, first.height), (64, 48));
    for i in 1..4 {
        assert!(
            Arc::ptr_eq(&first, &image(i)),
            "object {i} has its own copy"
        );
    }
    // Decoded differently, so read again.
    assert!(!Arc::ptr_eq(&first, &image(4)));
}

#[test]
fn colour_maps_can_be_declared_and_reused() {
    let l = load_text(
        "#declare M = color_map { [0 rgb <1, 0, 0>] [1 rgb <0, 0, 1>] }
         plane { y, 0 pigment { gradient x color_map { M } } }
         plane { y, 1 pigment { radial color_map { M } frequency 4 } }",
        &root(),
    )
    .unwrap();
    for i in 0..2 {
        match pigment_kind(&l, i) {
            PigmentKind::Pattern {
                map: PigmentMap::Colours(m),
                ..
            } => assert_eq!(m.entries.len(), 2),
            other => panic!("not a mapped pattern: {other:?}"),
        }
    }
}

#[test]
fn a_pattern_reads_the_noise_generator_in_force() {
    use prism::scene::pattern::Generator;
    let generators = |text: &str| -> Vec<Generator> {
        let l = load_text(text, &root()).unwrap();
        (0..l.scene.objects.len())
            .map(|i| match pigment_kind(&l, i) {
                PigmentKind::Pattern { pattern, .. } => pattern.generator,
                other => panic!("not a pattern: {other:?}"),
            })
            .collect()
    };
    // POV-Ray's default is 2; a pattern may name its own; 0 is the default.
    assert_eq!(
        generators(
            "sphere { 0, 1 pigment { bozo } }
             sphere { 0, 1 pigment { bozo noise_generator 3 } }
             sphere { 0, 1 pigment { bozo noise_generator 0 } }"
        ),
        [
            Generator::RangeCorrected,
            Generator::Perlin,
            Generator::RangeCorrected
        ]
    );
    // The scene's setting, and a scene older than 3.5 without one: the original noise.
    assert_eq!(
        generators(
            "global_settings { noise_generator 3 }
             sphere { 0, 1 pigment { granite } }"
        ),
        [Generator::Perlin]
    );
    assert_eq!(
        generators("#version 3.1;\nsphere { 0, 1 pigment { bozo } }"),
        [Generator::Original]
    );
}

#[test]
fn object_transforms_do_not_reach_a_uv_pattern() {
    // A unit sphere scaled by 2 and a sphere of radius 2 have the same uv everywhere: with
    // uv_mapping they look the same. Without it, the scale stretches the checker too.
    let scene = |obj: &str| {
        format!(
            "camera {{ location <0, 0, -8> look_at 0 }}
             light_source {{ <-3, 4, -5> color rgb 1 }}
             {obj}"
        )
    };
    let uv = "texture { uv_mapping pigment { checker color rgb 1 color rgb 0 scale 0.1 } }";
    let plain = "texture { pigment { checker color rgb 1 color rgb 0 scale 0.3 } }";
    let img = |obj: String| render_text(&scene(&obj), 80, 60);
    let scaled = img(format!("sphere {{ 0, 1 {uv} scale 2 }}"));
    let big = img(format!("sphere {{ 0, 2 {uv} }}"));
    assert!(within_tolerance(compare(&scaled, &big)));
    let scaled = img(format!("sphere {{ 0, 1 {plain} scale 2 }}"));
    let big = img(format!("sphere {{ 0, 2 {plain} }}"));
    assert!(!within_tolerance(compare(&scaled, &big)));
}
