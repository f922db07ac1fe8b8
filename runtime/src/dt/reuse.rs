//! Without memo, the policy nodes of alternatives that lose are dropped as soon as they
//! lose: their branch vectors and the dense vectors of the states they expected are kept,
//! for the next policy nodes and successor states to be written into.

use super::{Branch, Policies, PolicyNode};
use crate::value::Value;
use std::sync::Arc;

/// The most spare dense vectors kept (more are freed).
const MAX_SPARE: usize = 4096;

/// Branch vectors of dropped policy nodes, emptied, to reuse.
#[derive(Debug, Default)]
pub(super) struct BranchPool(Vec<Vec<Branch>>);

impl BranchPool {
    /// An empty branch vector.
    pub(super) fn take(&mut self) -> Vec<Branch> {
        self.0.pop().unwrap_or_default()
    }
}

impl Policies {
    /// Removes the nodes in `start..end`, keeping their branch vectors in `pool` and the
    /// dense vectors of their expected states that nothing else holds in `spare`.
    pub(super) fn remove(
        &mut self,
        (start, end): (usize, usize),
        spare: &mut Vec<Arc<[Value]>>,
        pool: &mut BranchPool,
    ) {
        let marks = end.min(self.marks.len());
        self.marks.drain(start.min(marks)..marks);
        for p in self.nodes.drain(start..end) {
            if let PolicyNode::Act { mut branches, .. } = p {
                for b in branches.drain(..) {
                    if let Some(d) = b.after.into_spare().filter(|_| spare.len() < MAX_SPARE) {
                        spare.push(d);
                    }
                }
                pool.0.push(branches);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::state::State;

    #[test]
    fn removed_nodes_give_back_their_vectors_and_unshared_states() {
        let prog = crate::test_program("fluent n: int = 0");
        let s = State::empty(&prog);
        let shared = s.copy_for_write();
        let branch = |after: State| Branch {
            outcome: None,
            prob: 1.0,
            after,
            node: 0,
            next: 0,
        };
        let mut p = Policies::default();
        p.add(PolicyNode::Stop);
        let branches = vec![branch(s.copy_for_write()), branch(shared.clone())];
        let args: Arc<[Value]> = Arc::from(Vec::new());
        p.add(PolicyNode::Act {
            action: 0,
            args,
            branches,
        });
        p.add_marked(PolicyNode::Marker(0), Some((1, 2)));
        let (mut spare, mut pool) = (Vec::new(), BranchPool::default());
        p.remove((1, 3), &mut spare, &mut pool);
        assert_eq!(p.nodes, vec![PolicyNode::Stop]);
        assert_eq!(p.mark(0), None);
        // The unshared state's vector is kept; the shared one stays with `shared`.
        assert_eq!(spare.len(), 1);
        assert!(pool.take().is_empty() && pool.0.is_empty());
    }
}
