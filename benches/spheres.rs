//! The scene-level BVH pays: 100, 1,000 and 10,000 spheres at 320×240 with shadows. With a BVH
//! the time grows with the log of the count, not the count. `cargo bench --bench spheres`.

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use prism::{Input, LoadOptions, RenderOptions};

/// `n` spheres on a jittered grid filling the same volume, smaller as there are more.
fn scene(n: usize) -> String {
    format!(
        "#declare N = {n};
#declare Side = ceil(pow(N, 1/3));
#declare R = 1.6 / Side;
camera {{ location <0, 2, -9> look_at <0, 0.5, 0> angle 50 }}
light_source {{ <-5, 8, -6> color rgb 1 }}
plane {{ y, -2.5 pigment {{ color rgb 0.8 }} }}
#declare I = 0;
#while (I < N)
  #declare P = <mod(I, Side), mod(div(I, Side), Side), div(I, Side * Side)> / Side * 5 - 2.5;
  sphere {{ P + 0.3 * R * <sin(I * 1.3), cos(I * 2.1), sin(I * 0.7)>, R
    pigment {{ color rgb <0.5 + 0.5 * sin(I), 0.5 + 0.5 * cos(I), 0.6> }} finish {{ phong 0.4 }} }}
  #declare I = I + 1;
#end
"
    )
}

fn spheres(c: &mut Criterion) {
    let mut group = c.benchmark_group("spheres 320x240");
    group.sample_size(10);
    for n in [100usize, 1_000, 10_000] {
        let text = scene(n);
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
        let loaded = prism::load(
            Input::Text {
                name: "spheres.scn",
                text: &text,
                dir,
            },
            &LoadOptions::default(),
        )
        .expect("scene loads");
        assert_eq!(loaded.scene.objects.len(), n + 1);
        let prepared = prism::prepare(&loaded.scene, &prism::Antialias::off()).expect("prepares");
        let opts = RenderOptions {
            width: 320,
            height: 240,
            aa: prism::Antialias::off(),
        };
        group.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, _| {
            b.iter(|| prism::render(&prepared, &opts, None, None).expect("not cancelled"))
        });
    }
    group.finish();
}

criterion_group!(benches, spheres);
criterion_main!(benches);
