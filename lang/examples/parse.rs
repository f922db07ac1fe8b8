//! Parses a file and prints its AST or its syntax errors.
fn main() {
    let path = std::env::args().nth(1).expect("usage: parse FILE");
    let text = std::fs::read_to_string(&path).expect("readable file");
    let mut map = readylog_lang::SourceMap::new();
    let id = map.add(readylog_lang::SourceFile::new(path, text.clone()));
    match readylog_lang::parse(id, &text) {
        Ok(f) => println!("{f:#?}"),
        Err(ds) => ds.iter().for_each(|d| print!("{}", d.render(&map, false))),
    }
}
