//! Generational handles into sets of entities: a handle to a removed entity never reaches
//! the entity that later takes its slot.

/// A handle to an entity of an [`Arena`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub(crate) struct Handle {
    index: u32,
    generation: u32,
}

impl Handle {
    /// The slot index (stable while the entity lives).
    #[cfg(test)]
    #[must_use]
    pub(crate) fn index(self) -> usize {
        self.index as usize
    }
}

/// A set of entities addressed by [`Handle`]s, iterated in slot order (deterministic).
#[derive(Clone, Debug)]
pub(crate) struct Arena<T> {
    slots: Vec<(u32, Option<T>)>,
    free: Vec<u32>,
}

impl<T> Default for Arena<T> {
    fn default() -> Self {
        Arena {
            slots: Vec::new(),
            free: Vec::new(),
        }
    }
}

impl<T> Arena<T> {
    /// An empty arena.
    #[must_use]
    pub(crate) fn new() -> Self {
        Self::default()
    }

    /// Adds an entity and returns its handle.
    pub(crate) fn insert(&mut self, value: T) -> Handle {
        if let Some(i) = self.free.pop() {
            let slot = &mut self.slots[i as usize];
            slot.0 += 1;
            slot.1 = Some(value);
            return Handle {
                index: i,
                generation: slot.0,
            };
        }
        self.slots.push((0, Some(value)));
        Handle {
            index: (self.slots.len() - 1) as u32,
            generation: 0,
        }
    }

    /// Removes an entity; `None` when the handle is stale.
    pub(crate) fn remove(&mut self, h: Handle) -> Option<T> {
        let slot = self.slots.get_mut(h.index as usize)?;
        if slot.0 != h.generation {
            return None;
        }
        let v = slot.1.take()?;
        self.free.push(h.index);
        Some(v)
    }

    /// The entity, when the handle is live.
    #[must_use]
    pub(crate) fn get(&self, h: Handle) -> Option<&T> {
        match self.slots.get(h.index as usize) {
            Some((g, Some(v))) if *g == h.generation => Some(v),
            _ => None,
        }
    }

    /// The entity, mutably, when the handle is live.
    pub(crate) fn get_mut(&mut self, h: Handle) -> Option<&mut T> {
        match self.slots.get_mut(h.index as usize) {
            Some((g, Some(v))) if *g == h.generation => Some(v),
            _ => None,
        }
    }

    /// Live entities with their handles, in slot order.
    pub(crate) fn iter(&self) -> impl Iterator<Item = (Handle, &T)> {
        self.slots.iter().enumerate().filter_map(|(i, (g, v))| {
            v.as_ref().map(|v| {
                (
                    Handle {
                        index: i as u32,
                        generation: *g,
                    },
                    v,
                )
            })
        })
    }

    /// Live entities, mutably, in slot order.
    pub(crate) fn iter_mut(&mut self) -> impl Iterator<Item = (Handle, &mut T)> {
        self.slots.iter_mut().enumerate().filter_map(|(i, (g, v))| {
            let g = *g;
            v.as_mut().map(|v| {
                (
                    Handle {
                        index: i as u32,
                        generation: g,
                    },
                    v,
                )
            })
        })
    }

    /// The number of live entities.
    #[must_use]
    pub(crate) fn len(&self) -> usize {
        self.slots.len() - self.free.len()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stale_handle_misses_the_new_tenant() {
        let mut a = Arena::new();
        let h1 = a.insert("a");
        assert_eq!(a.remove(h1), Some("a"));
        let h2 = a.insert("b");
        assert_eq!(h1.index(), h2.index());
        assert_eq!(a.get(h1), None);
        assert_eq!(a.get(h2), Some(&"b"));
        assert_eq!(a.len(), 1);
        assert_eq!(a.iter().count(), 1);
    }
}
