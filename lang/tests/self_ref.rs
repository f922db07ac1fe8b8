//! Where `self` may stand: the robot's own domain, and any `extern domain` a world binds.

use readylog_lang::check::check_source;

fn errors(src: &str) -> Vec<String> {
    let (_, diags) = check_source("t.rlg", src.to_string());
    diags.into_iter().map(|d| d.message).collect()
}

#[test]
fn self_fits_an_extern_domain_without_members() {
    let src = "extern domain Player\nfluent owner: Player? = none\naction take() { effect { owner := self; } }\n";
    assert_eq!(errors(src), Vec::<String>::new());
}

#[test]
fn self_fits_an_extern_domain_that_lists_members() {
    let src = "extern domain Player = { keeper, striker }\nfluent owner: Player? = none\n\
               action take() { effect { owner := self; } }\n";
    assert_eq!(errors(src), Vec::<String>::new());
}

#[test]
fn self_does_not_fit_a_program_domain() {
    let src = "domain Room = { hall, lab }\nfluent at: Room = hall\naction move() { effect { at := self; } }\n";
    let errs = errors(src);
    assert_eq!(errs.len(), 1, "{errs:?}");
    assert!(errs[0].contains("Room"), "{errs:?}");
}
