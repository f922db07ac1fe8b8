//! A declared name that is also a built-in: the argument count decides which is called.

use readylog_lang::check::{builtin_takes, check_source};

fn errors(src: &str) -> Vec<String> {
    let (_, diags) = check_source("t.rlg", src.to_string());
    diags.into_iter().map(|d| d.message).collect()
}

#[test]
fn the_constructor_beside_a_fluent_named_pose() {
    let src = "sensed fluent pose: pose = pose(0, 0, 0)\n\
               fn ahead(d: real): pose = pose(pose.x + d, pose.y, pose.theta)\n";
    assert_eq!(errors(src), Vec::<String>::new());
}

#[test]
fn the_declaration_wins_when_its_arity_fits() {
    // `toward` declared with three parameters of its own types: the declaration is called,
    // so a text argument is a type error against it, not against the built-in.
    let src = "fn toward(a: text, b: text, c: text): text = a\nfn f(): text = toward(\"a\", \"b\", \"c\")\n";
    assert_eq!(errors(src), Vec::<String>::new());
}

#[test]
fn an_arity_that_fits_neither_is_an_error_about_the_declaration() {
    let src = "sensed fluent pose: pose = pose(0, 0, 0)\nfn f(): pose = pose(1, 2)\n";
    let errs = errors(src);
    assert_eq!(errs.len(), 1, "{errs:?}");
    assert!(
        errs[0].contains("fluent `pose` takes 0 arguments"),
        "{errs:?}"
    );
}

#[test]
fn builtin_arities() {
    assert!(builtin_takes("pose", 3) && !builtin_takes("pose", 2));
    assert!(builtin_takes("angle", 1) && builtin_takes("angle", 2));
    assert!(builtin_takes("now", 0) && !builtin_takes("path_cost", 2));
}
