//! Strongly connected components of a directed graph: Tarjan's algorithm (R. Tarjan, "Depth-
//! first search and linear graph algorithms", 1972), with an explicit stack, so a chain of
//! fifty thousand declarations is as safe as a short one. Time and memory are linear in the
//! nodes and edges.

use std::collections::{HashMap, VecDeque};

/// The strongly connected components of the graph whose node `v` has the successors
/// `succ[v]` (out-of-range successors are ignored). Each component lists its nodes in the
/// order they were first reached; a component comes before every component that reaches it.
pub(crate) fn components(succ: &[Vec<usize>]) -> Vec<Vec<usize>> {
    let n = succ.len();
    let mut t = Tarjan {
        index: vec![usize::MAX; n],
        low: vec![0; n],
        on_stack: vec![false; n],
        stack: Vec::new(),
        next: 0,
        out: Vec::new(),
    };
    for root in 0..n {
        if t.index[root] == usize::MAX {
            t.visit(succ, root);
        }
    }
    t.out
}

struct Tarjan {
    /// The order in which each node was reached (`usize::MAX`: not yet).
    index: Vec<usize>,
    /// The smallest index reachable from the node's subtree through one back edge.
    low: Vec<usize>,
    on_stack: Vec<bool>,
    /// The nodes of components not yet complete.
    stack: Vec<usize>,
    next: usize,
    out: Vec<Vec<usize>>,
}

impl Tarjan {
    /// The depth-first search from `root`; `calls` holds, for each node on the search path,
    /// the position of the next successor to look at.
    fn visit(&mut self, succ: &[Vec<usize>], root: usize) {
        let mut calls = vec![(root, 0usize)];
        self.reach(root);
        while let Some(&mut (v, ref mut pos)) = calls.last_mut() {
            let next = succ[v].get(*pos).copied();
            *pos += 1;
            match next {
                Some(w) if w >= succ.len() => {}
                Some(w) if self.index[w] == usize::MAX => {
                    self.reach(w);
                    calls.push((w, 0));
                }
                Some(w) if self.on_stack[w] => self.low[v] = self.low[v].min(self.index[w]),
                Some(_) => {}
                None => {
                    calls.pop();
                    if let Some(&(parent, _)) = calls.last() {
                        self.low[parent] = self.low[parent].min(self.low[v]);
                    }
                    if self.low[v] == self.index[v] {
                        self.close(v);
                    }
                }
            }
        }
    }

    fn reach(&mut self, v: usize) {
        self.index[v] = self.next;
        self.low[v] = self.next;
        self.next += 1;
        self.stack.push(v);
        self.on_stack[v] = true;
    }

    /// Pops the component whose first node is `v`.
    fn close(&mut self, v: usize) {
        let at = self.stack.iter().rposition(|&w| w == v).unwrap_or(0);
        let comp = self.stack.split_off(at);
        for &w in &comp {
            self.on_stack[w] = false;
        }
        self.out.push(comp);
    }
}

/// A shortest cycle through `start` that stays among the nodes with `in_comp[v]` true, as
/// the list of its nodes from `start` (not repeated at the end); `None` when there is none.
/// `self_loop` says whether the edge `start -> start` counts as a cycle. Breadth-first, so
/// linear in the edges it looks at; the memory is that of the nodes it reaches.
pub(crate) fn cycle_through(
    succ: &[Vec<usize>],
    in_comp: &[bool],
    start: usize,
    self_loop: bool,
) -> Option<Vec<usize>> {
    let mut parent: HashMap<usize, usize> = HashMap::from([(start, start)]);
    let mut queue = VecDeque::from([start]);
    while let Some(v) = queue.pop_front() {
        for &w in &succ[v] {
            if w == start && (v != start || self_loop) {
                return Some(path_to(&parent, start, v));
            }
            let inside = in_comp.get(w).copied().unwrap_or(false);
            if inside && !parent.contains_key(&w) {
                parent.insert(w, v);
                queue.push_back(w);
            }
        }
    }
    None
}

/// The path from `start` to `end` along `parent` links.
fn path_to(parent: &HashMap<usize, usize>, start: usize, end: usize) -> Vec<usize> {
    let mut path = vec![end];
    let mut v = end;
    while v != start {
        v = parent[&v];
        path.push(v);
    }
    path.reverse();
    path
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sorted(mut comps: Vec<Vec<usize>>) -> Vec<Vec<usize>> {
        for c in &mut comps {
            c.sort_unstable();
        }
        comps.sort();
        comps
    }

    #[test]
    fn finds_cycles_self_loops_and_singletons() {
        // 0 -> 1 -> 2 -> 0, 2 -> 3, 3 -> 3, 4 alone.
        let succ = vec![vec![1], vec![2], vec![0, 3], vec![3], vec![]];
        assert_eq!(
            sorted(components(&succ)),
            vec![vec![0, 1, 2], vec![3], vec![4]]
        );
        let comps = components(&succ);
        let pos = |v: usize| comps.iter().position(|c| c.contains(&v)).unwrap();
        assert!(
            pos(3) < pos(0),
            "a component comes before those that reach it"
        );
    }

    #[test]
    fn a_long_chain_and_a_long_cycle_do_not_recurse() {
        let n = 200_000;
        let chain: Vec<Vec<usize>> = (0..n)
            .map(|i| if i + 1 < n { vec![i + 1] } else { vec![] })
            .collect();
        assert_eq!(components(&chain).len(), n);
        let ring: Vec<Vec<usize>> = (0..n).map(|i| vec![(i + 1) % n]).collect();
        let comps = components(&ring);
        assert_eq!(comps.len(), 1);
        let in_comp = vec![true; n];
        assert_eq!(
            cycle_through(&ring, &in_comp, 0, true).map(|c| c.len()),
            Some(n)
        );
    }

    #[test]
    fn the_cycle_found_is_a_shortest_one() {
        // 0 -> 1 -> 2 -> 0 and 0 -> 2.
        let succ = vec![vec![1, 2], vec![2], vec![0]];
        let in_comp = vec![true; 3];
        assert_eq!(cycle_through(&succ, &in_comp, 0, true), Some(vec![0, 2]));
        assert_eq!(cycle_through(&[vec![]], &[true], 0, true), None);
        assert_eq!(cycle_through(&[vec![0]], &[true], 0, true), Some(vec![0]));
        assert_eq!(cycle_through(&[vec![0]], &[true], 0, false), None);
        let with_self = vec![vec![0, 1], vec![0]];
        assert_eq!(
            cycle_through(&with_self, &[true, true], 0, false),
            Some(vec![0, 1])
        );
    }
}
