//! The soccer world: an 18 x 12 m field, omnidirectional players, a ball and a referee.
