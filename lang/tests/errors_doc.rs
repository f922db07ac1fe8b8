//! Every diagnostic code is explained in `docs/errors.md`, in order.

use readylog_lang::Code;

#[test]
fn every_code_has_a_section_in_the_errors_doc() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/errors.md");
    let doc = std::fs::read_to_string(path).expect("docs/errors.md exists");
    let mut last = 0;
    for code in Code::ALL {
        let heading = format!("## {}:", code.as_str());
        let at = doc
            .find(&heading)
            .unwrap_or_else(|| panic!("{code} is not documented"));
        assert!(at >= last, "{code} is out of order in docs/errors.md");
        last = at;
    }
    let sections = doc.matches("\n## E").count();
    assert_eq!(
        sections,
        Code::ALL.len(),
        "docs/errors.md documents a code that does not exist"
    );
}
