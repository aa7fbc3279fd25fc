//! Cross-check against POV-Ray: every scene in tests/povray/ rendered by Prism, unmodified, must
//! match the image POV-Ray 3.7 rendered from it within the stated tolerance (RMSE ≤ 0.02 and at
//! most 1% of pixels more than 8/255 off). The measured figures are printed for every scene.

mod common;

use common::*;
use prism::{AaMethod, Antialias};

/// How POV-Ray antialiased a reference: off, `+AM1 +A0.0 +Rn` (every pixel, `--aa n`), or
/// `+AM<method> +A<threshold> +R<depth> -J`.
#[derive(Clone, Copy)]
enum Aa {
    Off,
    Grid(u32),
    Adaptive(u32, f64, u32),
}

impl Aa {
    fn options(self) -> Antialias {
        match self {
            Aa::Off => Antialias::off(),
            Aa::Grid(n) => Antialias::grid(n),
            Aa::Adaptive(method, threshold, depth) => Antialias {
                method: if method == 1 {
                    AaMethod::NonAdaptive
                } else {
                    AaMethod::Adaptive
                },
                threshold,
                depth,
                ..Antialias::off()
            },
        }
    }

    fn label(self) -> String {
        match self {
            Aa::Off => "-".into(),
            Aa::Grid(n) => format!("R{n}"),
            Aa::Adaptive(m, t, r) => format!("M{m} {t} R{r}"),
        }
    }
}

/// (scene, reference, width, height, antialiasing)
const SCENES: &[(&str, &str, u32, u32, Aa)] = &[
    ("01_spheres_phong", "01_spheres_phong", 320, 240, Aa::Off),
    ("02_lights_shadows", "02_lights_shadows", 320, 240, Aa::Off),
    ("03_mirrors", "03_mirrors", 320, 240, Aa::Off),
    ("04_glass", "04_glass", 320, 240, Aa::Off),
    ("05_camera", "05_camera", 240, 240, Aa::Off),
    ("06_transforms", "06_transforms", 320, 240, Aa::Off),
    ("07_defaults", "07_defaults", 320, 240, Aa::Off),
    ("08_antialias", "08_antialias", 320, 240, Aa::Off),
    ("08_antialias", "08_antialias_aa", 320, 240, Aa::Grid(3)),
    ("09_language", "09_language", 320, 240, Aa::Off),
    ("10_csg", "10_csg", 320, 240, Aa::Off),
    ("11_teapot", "11_teapot", 320, 240, Aa::Off),
    ("12_image_map", "12_image_map", 320, 240, Aa::Off),
    (
        "20_shapes_transformed",
        "20_shapes_transformed",
        320,
        240,
        Aa::Off,
    ),
    ("21_csg_glass", "21_csg_glass", 320, 240, Aa::Off),
    (
        "22_nested_difference",
        "22_nested_difference",
        320,
        240,
        Aa::Off,
    ),
    ("23_torus_edge_on", "23_torus_edge_on", 320, 240, Aa::Off),
    ("24_bunny_smooth", "24_bunny_smooth", 320, 240, Aa::Off),
    ("25_image_maps", "25_image_maps", 320, 240, Aa::Off),
    ("26_patterns", "26_patterns", 320, 240, Aa::Off),
    ("27_uv_mapping", "27_uv_mapping", 320, 240, Aa::Off),
    ("28_bunny_uv", "28_bunny_uv", 320, 240, Aa::Off),
    ("29_area_lights", "29_area_lights", 320, 240, Aa::Off),
    ("30_adc_bailout", "30_adc_bailout", 320, 240, Aa::Off),
    (
        "31_texture_declared_union",
        "31_texture_declared_union",
        320,
        240,
        Aa::Off,
    ),
    (
        "32_texture_difference",
        "32_texture_difference",
        320,
        240,
        Aa::Off,
    ),
    (
        "33_texture_partly_textured",
        "33_texture_partly_textured",
        320,
        240,
        Aa::Off,
    ),
    (
        "34_texture_transform_order",
        "34_texture_transform_order",
        320,
        240,
        Aa::Off,
    ),
    (
        "35_default_texture",
        "35_default_texture",
        320,
        240,
        Aa::Off,
    ),
    ("36_inverse_parts", "36_inverse_parts", 320, 240, Aa::Off),
    ("37_shadow_fade", "37_shadow_fade", 320, 240, Aa::Off),
    ("38_rand_scatter", "38_rand_scatter", 320, 240, Aa::Off),
    ("39_noise_patterns", "39_noise_patterns", 320, 240, Aa::Off),
    (
        "40_layered_textures",
        "40_layered_textures",
        320,
        240,
        Aa::Off,
    ),
    ("41_normals", "41_normals", 320, 240, Aa::Off),
    (
        "42_fractals_average",
        "42_fractals_average",
        320,
        240,
        Aa::Off,
    ),
    ("43_normal_maps", "43_normal_maps", 320, 240, Aa::Off),
    ("44_texture_maps", "44_texture_maps", 320, 240, Aa::Off),
    ("45_iridescence", "45_iridescence", 320, 240, Aa::Off),
    (
        "46_images_and_insides",
        "46_images_and_insides",
        320,
        240,
        Aa::Off,
    ),
    ("47_sky_sphere", "47_sky_sphere", 320, 240, Aa::Off),
    ("48_fog_caustics", "48_fog_caustics", 320, 240, Aa::Off),
    ("49_clipped_by", "49_clipped_by", 320, 240, Aa::Off),
    ("50_quadrics", "50_quadrics", 320, 240, Aa::Off),
    ("52_polynomials", "52_polynomials", 320, 240, Aa::Off),
    ("53_fisheye", "53_fisheye", 320, 240, Aa::Off),
    (
        "54_ultra_wide_angle",
        "54_ultra_wide_angle",
        320,
        240,
        Aa::Off,
    ),
    ("55_omnimax", "55_omnimax", 320, 240, Aa::Off),
    ("56_panoramic", "56_panoramic", 320, 240, Aa::Off),
    ("57_cylinder1", "57_cylinder1", 320, 240, Aa::Off),
    ("58_cylinder2", "58_cylinder2", 320, 240, Aa::Off),
    ("59_cylinder3", "59_cylinder3", 320, 240, Aa::Off),
    ("60_cylinder4", "60_cylinder4", 320, 240, Aa::Off),
    ("61_spherical", "61_spherical", 320, 240, Aa::Off),
    ("62_looks_like", "62_looks_like", 320, 240, Aa::Off),
    ("63_prism", "63_prism", 320, 240, Aa::Off),
    ("64_prism_splines", "64_prism_splines", 320, 240, Aa::Off),
    ("65_lathe", "65_lathe", 320, 240, Aa::Off),
    ("66_blob", "66_blob", 320, 240, Aa::Off),
    ("67_superellipsoid", "67_superellipsoid", 320, 240, Aa::Off),
    ("68_polygon", "68_polygon", 320, 240, Aa::Off),
    ("69_sor", "69_sor", 320, 240, Aa::Off),
    ("70_height_field", "70_height_field", 320, 240, Aa::Off),
    ("71_julia_fractal", "71_julia_fractal", 320, 240, Aa::Off),
    ("72_negative_light", "72_negative_light", 320, 240, Aa::Off),
    ("73_pigment_over", "73_pigment_over", 320, 240, Aa::Off),
    ("74_bicubic_patch", "74_bicubic_patch", 320, 240, Aa::Off),
    ("75_clip_bounds", "75_clip_bounds", 320, 240, Aa::Off),
    ("76_isosurface", "76_isosurface", 320, 240, Aa::Off),
    (
        "77_function_pattern",
        "77_function_pattern",
        320,
        240,
        Aa::Off,
    ),
    ("78_sphere_sweep", "78_sphere_sweep", 320, 240, Aa::Off),
    ("79_ovus", "79_ovus", 320, 240, Aa::Off),
    ("../../scenes/showcase.scn", "showcase", 320, 240, Aa::Off),
    (
        "../../scenes/showcase.scn",
        "showcase_am2",
        320,
        240,
        Aa::Adaptive(2, 0.1, 4),
    ),
    (
        "../bench/spheres",
        "spheres_am1",
        320,
        240,
        Aa::Adaptive(1, 0.3, 3),
    ),
    (
        "../bench/spheres",
        "spheres_am2",
        320,
        240,
        Aa::Adaptive(2, 0.3, 3),
    ),
];

fn check(scene: &str, reference: &str, w: u32, h: u32, aa: Aa) -> (f64, f64) {
    let dir = root().join("tests/povray");
    let file = if scene.ends_with(".scn") {
        dir.join(scene)
    } else {
        dir.join(format!("{scene}.pov"))
    };
    let img = render_file_aa(&file, w, h, &aa.options(), &[]);
    let reference_img = image::open(dir.join("refs").join(format!("{reference}.png")))
        .unwrap_or_else(|e| panic!("reference {reference}: {e}"))
        .to_rgb8();
    compare(&img, &reference_img)
}

#[test]
fn every_reference_scene_matches_pov_ray() {
    let mut failures = Vec::new();
    println!(
        "{:<22} {:>11} {:>8} {:>10}",
        "scene", "aa", "RMSE", ">8/255"
    );
    for &(scene, reference, w, h, aa) in SCENES {
        let m = check(scene, reference, w, h, aa);
        println!(
            "{reference:<22} {:>11} {:>8.5} {:>9.3}%",
            aa.label(),
            m.0,
            m.1 * 100.0
        );
        if !within_tolerance(m) {
            failures.push(format!(
                "{reference}: RMSE {:.5}, {:.3}% of pixels off",
                m.0,
                m.1 * 100.0
            ));
        }
    }
    assert!(
        failures.is_empty(),
        "outside tolerance:\n{}",
        failures.join("\n")
    );
}

#[test]
fn the_comparison_detects_a_wrong_image() {
    // The tolerance is not vacuous: scene 03 without supersampling is not scene 08's reference,
    // and a black image is not scene 01.
    let dir = root().join("tests/povray");
    let r01 = image::open(dir.join("refs/01_spheres_phong.png"))
        .unwrap()
        .to_rgb8();
    let black = image::RgbImage::new(r01.width(), r01.height());
    assert!(!within_tolerance(compare(&black, &r01)));
    let m = check("08_antialias", "08_antialias_aa", 320, 240, Aa::Off);
    assert!(
        !within_tolerance(m),
        "unantialiased render passed as antialiased: {m:?}"
    );
}
