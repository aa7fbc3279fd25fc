//! Rendering speed: the showcase scene at 640×480 (no antialiasing), the whole path from a
//! prepared scene to a film, on all cores. `cargo bench --bench render`.

use criterion::{Criterion, criterion_group, criterion_main};
use prism::{Input, LoadOptions, RenderOptions};

fn showcase(c: &mut Criterion) {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenes/showcase.scn");
    let loaded = prism::load(Input::File(&path), &LoadOptions::default()).expect("showcase loads");
    let prepared =
        prism::prepare(&loaded.scene, &prism::Antialias::off()).expect("showcase prepares");
    let opts = RenderOptions {
        width: 640,
        height: 480,
        aa: prism::Antialias::off(),
    };
    let mut group = c.benchmark_group("showcase");
    group.sample_size(20);
    group.bench_function("render 640x480", |b| {
        b.iter(|| prism::render(&prepared, &opts, None, None).expect("not cancelled"))
    });
    group.bench_function("load + prepare", |b| {
        b.iter(|| {
            let l = prism::load(Input::File(&path), &LoadOptions::default()).expect("loads");
            prism::prepare(&l.scene, &prism::Antialias::off()).expect("prepares")
        })
    });
    group.finish();
}

criterion_group!(benches, showcase);
criterion_main!(benches);
