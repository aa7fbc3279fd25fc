//! Properties of whole renders: the image does not depend on the thread count, and the plan
//! turns off what a scene does not ask for (tests/stability.rs has the scale tests).

mod common;

use common::*;
use prism::{Input, LoadOptions, RenderOptions};

fn prepared(path: &str) -> prism::Prepared {
    let loaded = prism::load(Input::File(&root().join(path)), &LoadOptions::default()).unwrap();
    prism::prepare(&loaded.scene, &prism::Antialias::off()).unwrap()
}

#[test]
fn the_image_is_identical_for_any_thread_count() {
    let p = prepared("scenes/showcase.scn");
    let opts = RenderOptions {
        width: 160,
        height: 120,
        aa: prism::Antialias::grid(2),
    };
    let run = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| prism::render(&p, &opts, None, None).unwrap())
    };
    let (one, s1) = run(1);
    let (three, s3) = run(3);
    assert_eq!(one, three);
    assert_eq!(s1, s3);
}

fn stats_of(text: &str) -> prism::Stats {
    let loaded = load_text(text, &root()).unwrap();
    let p = prism::prepare(&loaded.scene, &prism::Antialias::off()).unwrap();
    let opts = RenderOptions {
        width: 40,
        height: 30,
        aa: prism::Antialias::off(),
    };
    prism::render(&p, &opts, None, None).unwrap().1
}

const BASE: &str =
    "camera { location <0, 2, -5> look_at <0, 0.5, 0> }\nplane { y, 0 pigment { color rgb 1 } }\n";

#[test]
fn a_scene_without_reflective_materials_traces_no_reflected_rays() {
    let s = stats_of(&format!(
        "{BASE}light_source {{ <2, 5, -3> color rgb 1 }}\nsphere {{ <0, 1, 0>, 1 pigment {{ color rgb <1, 0, 0> }} finish {{ phong 1 }} }}"
    ));
    assert_eq!(s.reflected_rays, 0);
    assert!(s.shadow_rays > 0);
    // One mirror is enough to turn reflection on.
    let s = stats_of(&format!(
        "{BASE}light_source {{ <2, 5, -3> color rgb 1 }}\nsphere {{ <0, 1, 0>, 1 pigment {{ color rgb <1, 0, 0> }} finish {{ reflection 0.5 }} }}"
    ));
    assert!(s.reflected_rays > 0);
}

#[test]
fn a_scene_with_only_shadowless_lights_traces_no_shadow_rays() {
    let s = stats_of(&format!(
        "{BASE}light_source {{ <2, 5, -3> color rgb 1 shadowless }}\nsphere {{ <0, 1, 0>, 1 pigment {{ color rgb <1, 0, 0> }} }}"
    ));
    assert_eq!(s.shadow_rays, 0);
    assert_eq!(s.refracted_rays + s.transmitted_rays, 0);
    assert_eq!(s.camera_rays, 40 * 30);
}

#[test]
fn without_supersampling_there_is_one_camera_ray_per_pixel() {
    let s = stats_of(&format!("{BASE}light_source {{ <2, 5, -3> color rgb 1 }}"));
    assert_eq!(s.camera_rays, 1200);
    assert_eq!(s.supersamples, 0);
}

#[test]
fn adaptive_antialiasing_supersamples_only_where_colours_change() {
    let flat = "camera { location <0, 2, -5> look_at <0, 0.5, 0> }
        plane { y, 0 pigment { color rgb 1 } finish { ambient 1 diffuse 0 } }";
    let loaded = load_text(flat, &root()).unwrap();
    let p = prism::prepare(&loaded.scene, &prism::Antialias::off()).unwrap();
    let run = |method: prism::AaMethod| {
        let aa = prism::Antialias {
            method,
            threshold: 0.1,
            depth: 3,
            ..prism::Antialias::off()
        };
        let opts = RenderOptions {
            width: 40,
            height: 30,
            aa,
        };
        prism::render(&p, &opts, None, None).unwrap().1
    };
    // A flat white floor under a black sky: the only change of colour is the horizon.
    for method in [prism::AaMethod::NonAdaptive, prism::AaMethod::Adaptive] {
        let s = run(method);
        assert!(
            s.supersamples > 0,
            "{method:?}: the horizon is supersampled"
        );
        // Method 1: at most two rows of pixels at the horizon get 9 samples each; method 2:
        // one row of pixels splits (5 samples, then 5 in each of its parts that still differ).
        let limit = match method {
            prism::AaMethod::NonAdaptive => 2 * 40 * 9,
            _ => 40 * 25,
        };
        assert!(
            s.supersamples <= limit,
            "{method:?}: {} supersamples",
            s.supersamples
        );
    }
    // Nothing but the floor: no supersamples at all.
    let loaded = load_text(
        "camera { location <0, 2, 0> look_at <0, 0, 0.001> }\nplane { y, 0 pigment { color rgb 1 } }\nlight_source { <2, 5, -3> color rgb 1 shadowless }",
        &root(),
    )
    .unwrap();
    let p = prism::prepare(&loaded.scene, &prism::Antialias::off()).unwrap();
    for method in [prism::AaMethod::NonAdaptive, prism::AaMethod::Adaptive] {
        let opts = RenderOptions {
            width: 40,
            height: 30,
            aa: prism::Antialias {
                method,
                threshold: 0.1,
                ..prism::Antialias::off()
            },
        };
        assert_eq!(
            prism::render(&p, &opts, None, None).unwrap().1.supersamples,
            0
        );
    }
}

#[test]
fn area_lights_trace_only_the_samples_the_penumbra_test_asks_for() {
    // A floor seen from above, nothing to cast a shadow: every pixel is shaded once.
    let scene = |light: &str| {
        format!(
            "camera {{ location <0, 5, 0> look_at <0, 0, 0.001> }}
             plane {{ y, 0 pigment {{ color rgb 1 }} }}
             light_source {{ <0, 4, 0> color rgb 1 {light} }}"
        )
    };
    let pixels = 40 * 30;
    // Subdivided everywhere (no `adaptive`): all 25 samples.
    let s = stats_of(&scene("area_light <2, 0, 0>, <0, 0, 2>, 5, 5"));
    assert_eq!(s.shadow_rays, 25 * pixels);
    // adaptive 0: the four corners agree, so nothing more.
    let s = stats_of(&scene("area_light <2, 0, 0>, <0, 0, 2>, 5, 5 adaptive 0"));
    assert_eq!(s.shadow_rays, 4 * pixels);
    // adaptive 1: the 3 x 3 grid of the first split.
    let s = stats_of(&scene("area_light <2, 0, 0>, <0, 0, 2>, 5, 5 adaptive 1"));
    assert_eq!(s.shadow_rays, 9 * pixels);
    // A sphere in the way makes some points split further.
    let s = stats_of(&format!(
        "{}\nsphere {{ <0, 1, 0>, 0.5 }}",
        scene("area_light <2, 0, 0>, <0, 0, 2>, 5, 5 adaptive 0")
    ));
    assert!(s.shadow_rays > 4 * pixels);
}

#[test]
fn a_one_sample_area_light_is_a_point_light() {
    let scene = |light: &str| {
        format!(
            "{BASE}light_source {{ <2, 5, -3> color rgb 1 {light} }}\nsphere {{ <0, 1, 0>, 1 pigment {{ color rgb <1, 0, 0> }} finish {{ phong 1 }} }}"
        )
    };
    let point = render_text(&scene(""), 80, 60);
    let area = render_text(&scene("area_light <3, 0, 0>, <0, 0, 3>, 1, 1"), 80, 60);
    assert_eq!(point, area);
    let soft = render_text(&scene("area_light <3, 0, 0>, <0, 0, 3>, 5, 5"), 80, 60);
    assert_ne!(point, soft);
}

/// The plan runs a kernel with every effect beyond direct light compiled out when the scene
/// asks for no more; it must draw exactly what the general kernel draws.
#[test]
fn the_direct_only_kernel_draws_what_the_general_one_does() {
    let diffuse = "camera { location <0, 2, -6> look_at 0 }
        light_source { <-5, 8, -4> color rgb 1 }
        light_source { <4, 3, -6> color rgb 0.3 spotlight point_at 0 radius 10 falloff 20 }
        plane { y, -1 pigment { checker color rgb 1 color rgb 0.2 } }
        sphere { 0, 1 pigment { color rgb <1, 0.5, 0.2> } finish { brilliance 2 } }
        box { <1, -1, -1>, <2, 0.5, 0> pigment { rgb 0.7 } finish { ambient 0.3 } }";
    let with_phong = diffuse.replace("brilliance 2", "brilliance 2 phong 1");
    // The direct-only kernel compiles the area-shadow code out, so an area light must not
    // leave the scene direct-only.
    let with_area = diffuse.replace(
        "<-5, 8, -4> color rgb 1",
        "<-5, 8, -4> color rgb 1 area_light <2, 0, 0>, <0, 0, 2>, 3, 3",
    );
    for (text, direct_only) in [
        (diffuse, true),
        (with_phong.as_str(), false),
        (with_area.as_str(), false),
    ] {
        let loaded = load_text(text, &root()).unwrap();
        let p = prism::prepare(&loaded.scene, &prism::Antialias::off()).unwrap();
        assert_eq!(p.plan.direct_only(), direct_only, "{text}");
        let opts = RenderOptions {
            width: 64,
            height: 48,
            aa: prism::Antialias::off(),
        };
        let (planned, s1) = prism::render(&p, &opts, None, None).unwrap();
        let (general, s2) = prism::render::render_general(&p, &opts);
        assert_eq!(planned, general);
        assert_eq!(s1, s2);
        assert!(s1.shadow_rays > 0);
    }
}

/// Every gallery scene loads without an error and renders to finite colours.
#[test]
fn every_gallery_scene_renders() {
    let dir = root().join("scenes");
    let mut n = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "scn") {
            continue;
        }
        let loaded = prism::load(Input::File(&path), &LoadOptions::default())
            .unwrap_or_else(|e| panic!("{}: {e:?}", path.display()));
        let p = prism::prepare(&loaded.scene, &prism::Antialias::off()).unwrap();
        let opts = RenderOptions {
            width: 40,
            height: 30,
            aa: prism::Antialias::off(),
        };
        let (film, stats) = prism::render(&p, &opts, None, None).unwrap();
        assert_eq!(stats.camera_rays, 40 * 30);
        for y in 0..30 {
            for x in 0..40 {
                assert!(film.get(x, y).is_finite(), "{}", path.display());
            }
        }
        n += 1;
    }
    assert!(n >= 10, "only {n} scenes in scenes/");
}
