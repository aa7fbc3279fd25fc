//! Helpers shared by the integration tests: render a scene file or text with the library, and
//! compare images the way the parity tolerance is stated.

#![allow(dead_code)]

pub mod corpus;

use std::path::{Path, PathBuf};

use image::RgbImage;
use prism::{Input, LoadOptions, RenderOptions};

pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Renders a scene file at `w` x `h` with `aa` and returns the 8-bit image Prism would write.
pub fn render_file(path: &Path, w: u32, h: u32, aa: u32, include: &[PathBuf]) -> RgbImage {
    render_file_aa(path, w, h, &prism::Antialias::grid(aa), include)
}

pub fn render_file_aa(
    path: &Path,
    w: u32,
    h: u32,
    aa: &prism::Antialias,
    include: &[PathBuf],
) -> RgbImage {
    let opts = LoadOptions {
        include_paths: include.to_vec(),
        image_size: (w, h),
        ..LoadOptions::default()
    };
    let loaded = prism::load(Input::File(path), &opts).unwrap_or_else(|f| {
        let msgs: Vec<String> = f.diagnostics.iter().map(|d| d.plain(&f.sources)).collect();
        panic!("{} did not load:\n{}", path.display(), msgs.join("\n"))
    });
    render_scene_aa(&loaded.scene, w, h, aa)
}

pub fn render_scene(scene: &prism::Scene, w: u32, h: u32, aa: u32) -> RgbImage {
    render_scene_aa(scene, w, h, &prism::Antialias::grid(aa))
}

pub fn render_scene_aa(scene: &prism::Scene, w: u32, h: u32, aa: &prism::Antialias) -> RgbImage {
    let prepared = prism::prepare(scene, aa).expect("scene prepares");
    let (film, _) = prism::render(
        &prepared,
        &RenderOptions {
            width: w,
            height: h,
            aa: *aa,
        },
        None,
        None,
    )
    .expect("not cancelled");
    prism::output::to_rgb8(&film, scene.settings.output_gamma())
}

/// Loads scene text (relative paths resolve against `dir`).
pub fn load_text(text: &str, dir: &Path) -> Result<prism::Loaded, prism::LoadFailure> {
    prism::load(
        Input::Text {
            name: "test.scn",
            text,
            dir,
        },
        &LoadOptions::default(),
    )
}

pub fn render_text(text: &str, w: u32, h: u32) -> RgbImage {
    let loaded = load_text(text, &root()).unwrap_or_else(|f| {
        let msgs: Vec<String> = f.diagnostics.iter().map(|d| d.plain(&f.sources)).collect();
        panic!("scene did not load:\n{}", msgs.join("\n"))
    });
    render_scene(&loaded.scene, w, h, 1)
}

/// Root-mean-square difference over all channels (0..1), and the fraction of pixels with any
/// channel more than 8/255 off (`prism::parity`).
pub fn compare(a: &RgbImage, b: &RgbImage) -> (f64, f64) {
    let d = prism::parity::compare(a, b).expect("image sizes differ");
    (d.rmse, d.bad)
}

pub fn within_tolerance((rmse, bad): (f64, f64)) -> bool {
    prism::parity::Difference { rmse, bad }.within_tolerance()
}
