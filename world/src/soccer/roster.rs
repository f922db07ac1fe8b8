//! The players of a match behind generational handles (`crate::arena`): the roster keeps
//! them in an [`Arena`] and their order (ours first, then theirs), so that player `i` of the
//! world's interface is the `i`-th handle. A match never removes a player, so every handle
//! stays live; indexing by position is what the physics, skills and tactics use.

use super::player::Player;
use crate::arena::{Arena, Handle};
use std::ops::{Index, IndexMut};

/// The players, in order, each behind a handle.
#[derive(Clone, Debug, Default)]
pub(crate) struct Roster {
    arena: Arena<Player>,
    order: Vec<Handle>,
}

impl Roster {
    /// A roster of `players` in this order.
    pub(crate) fn new(players: Vec<Player>) -> Self {
        let mut arena = Arena::new();
        let order = players.into_iter().map(|p| arena.insert(p)).collect();
        Roster { arena, order }
    }

    /// The number of players.
    pub(crate) fn len(&self) -> usize {
        self.order.len()
    }

    /// The handle of player `i`.
    #[cfg(test)]
    pub(crate) fn handle(&self, i: usize) -> Handle {
        self.order[i]
    }

    /// Player `i`, if there is one.
    pub(crate) fn get(&self, i: usize) -> Option<&Player> {
        self.order.get(i).and_then(|&h| self.arena.get(h))
    }

    /// Player `i`, mutably, if there is one.
    pub(crate) fn get_mut(&mut self, i: usize) -> Option<&mut Player> {
        let h = *self.order.get(i)?;
        self.arena.get_mut(h)
    }

    /// The players in order.
    pub(crate) fn iter(&self) -> impl Iterator<Item = &Player> {
        self.order.iter().filter_map(|&h| self.arena.get(h))
    }

    /// The players in order, mutably (the arena's slot order is the roster's: players are
    /// inserted in order and never removed).
    pub(crate) fn iter_mut(&mut self) -> impl Iterator<Item = &mut Player> {
        self.arena.iter_mut().map(|(_, p)| p)
    }
}

impl Index<usize> for Roster {
    type Output = Player;

    fn index(&self, i: usize) -> &Player {
        self.get(i).expect("a player of the roster")
    }
}

impl IndexMut<usize> for Roster {
    fn index_mut(&mut self, i: usize) -> &mut Player {
        self.get_mut(i).expect("a player of the roster")
    }
}

impl<'a> IntoIterator for &'a mut Roster {
    type Item = &'a mut Player;
    type IntoIter = Box<dyn Iterator<Item = &'a mut Player> + 'a>;

    fn into_iter(self) -> Self::IntoIter {
        Box::new(self.iter_mut())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Vector2;
    use crate::soccer::player::Side;

    #[test]
    fn players_keep_their_order_and_handles() {
        let home = (Vector2::zeros(), 0.0);
        let mut r = Roster::new(vec![
            Player::new("a", Side::Ours, home, false),
            Player::new("b", Side::Theirs, home, true),
        ]);
        assert_eq!(r.len(), 2);
        assert_eq!(r[1].name, "b");
        assert_eq!(r.handle(1).index(), 1);
        r[0].goalie = true;
        let names: Vec<&str> = r.iter().map(|p| p.name.as_str()).collect();
        assert_eq!(names, ["a", "b"]);
        assert!(r.iter_mut().next().is_some_and(|p| p.goalie));
        assert!(r.get(2).is_none());
    }
}
