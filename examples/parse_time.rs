fn main() {
    let path = std::env::args().nth(1).unwrap();
    let text = std::fs::read_to_string(&path).unwrap();
    let t = std::time::Instant::now();
    let body = prism::lang::parser::parse_file(&text, 0).unwrap();
    let parsed = t.elapsed();
    drop(body);
    println!(
        "pest + AST: {:.3} s for {} MB (drop {:.3} s)",
        parsed.as_secs_f64(),
        text.len() >> 20,
        (t.elapsed() - parsed).as_secs_f64()
    );
}
