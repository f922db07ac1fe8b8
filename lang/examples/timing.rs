//! Times parse and check separately on a file (a development aid).
fn main() {
    let path = std::env::args().nth(1).expect("usage: timing FILE");
    let text = std::fs::read_to_string(&path).expect("readable file");
    let t = std::time::Instant::now();
    let f = readylog_lang::parse(0, &text).expect("parses");
    let parse = t.elapsed();
    let t = std::time::Instant::now();
    let (program, diags) =
        readylog_lang::check::load(&path, text.clone(), &mut |_| Err("none".into()));
    let load = t.elapsed();
    let t = std::time::Instant::now();
    let (_, more) = readylog_lang::check::check(&program);
    let check = t.elapsed();
    println!(
        "decls {} parse {parse:?} load {load:?} check {check:?} diags {}",
        f.decls.len(),
        diags.len() + more.len()
    );
}
