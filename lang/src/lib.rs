//! readylog-lang: the readylog language front end.
