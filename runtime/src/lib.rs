//! readylog-runtime: IR, state, transition semantics, search, decision-theoretic planning and the Environment trait (not yet implemented; see issue 3).
