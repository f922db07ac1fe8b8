//! A* (Hart, Nilsson and Raphael, 1968) over any graph given by closures: successors with
//! their costs, a heuristic and a goal test. Slower than the grid planners, which know the
//! grid's layout, but usable for any node type (the world's navigation graphs, lattices).

use super::cost::{Cost, Open};
use super::search::budget_error;
use crate::error::PlanError;
use std::collections::{BinaryHeap, HashMap};
use std::hash::Hash;

/// What [`astar_by`] found: the nodes from start to goal, the path's cost, expansions.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Found<N> {
    /// The nodes from the start to the goal.
    pub nodes: Vec<N>,
    /// The sum of the move costs.
    pub cost: Cost,
    /// Nodes expanded.
    pub expansions: u64,
}

struct Entry<N> {
    node: N,
    g: Cost,
    parent: usize,
    closed: bool,
}

/// The cheapest path from `start` to a node satisfying `is_goal`. `successors(n)` lists
/// `(neighbour, move cost)`; `heuristic` must be admissible (never above the true
/// remaining cost) and consistent, since closed nodes are not reopened. Ties go to the
/// deeper node, as in the grid planners ([`super::cost`]).
///
/// # Errors
/// [`PlanError::NoPath`] when no goal is reachable, [`PlanError::BudgetExhausted`] after
/// `budget` expansions.
pub fn astar_by<N, I>(
    start: N,
    mut successors: impl FnMut(&N) -> I,
    mut heuristic: impl FnMut(&N) -> Cost,
    mut is_goal: impl FnMut(&N) -> bool,
    budget: Option<u64>,
) -> Result<Found<N>, PlanError>
where
    N: Clone + Eq + Hash,
    I: IntoIterator<Item = (N, Cost)>,
{
    let mut index: HashMap<N, usize> = HashMap::new();
    let mut entries = vec![Entry {
        node: start.clone(),
        g: 0,
        parent: 0,
        closed: false,
    }];
    index.insert(start.clone(), 0);
    let mut open = BinaryHeap::new();
    open.push(Open {
        f: heuristic(&start),
        g: 0,
        node: 0,
    });
    let limit = budget.unwrap_or(u64::MAX);
    let mut expansions = 0u64;
    while let Some(Open { g, node, .. }) = open.pop() {
        let u = node as usize;
        if entries[u].closed || g > entries[u].g {
            continue;
        }
        entries[u].closed = true;
        expansions += 1;
        if is_goal(&entries[u].node) {
            let mut nodes = vec![entries[u].node.clone()];
            let mut at = u;
            while at != 0 {
                at = entries[at].parent;
                nodes.push(entries[at].node.clone());
            }
            nodes.reverse();
            return Ok(Found {
                nodes,
                cost: g,
                expansions,
            });
        }
        if expansions >= limit {
            return Err(budget_error(limit));
        }
        let here = entries[u].node.clone();
        for (v, c) in successors(&here) {
            let ng = g + c;
            let i = match index.get(&v) {
                Some(&i) if entries[i].closed || ng >= entries[i].g => continue,
                Some(&i) => {
                    entries[i].g = ng;
                    entries[i].parent = u;
                    i
                }
                None => {
                    entries.push(Entry {
                        node: v.clone(),
                        g: ng,
                        parent: u,
                        closed: false,
                    });
                    index.insert(v.clone(), entries.len() - 1);
                    entries.len() - 1
                }
            };
            let Ok(id) = u32::try_from(i) else {
                return Err(budget_error(u64::from(u32::MAX)));
            };
            open.push(Open {
                f: ng + heuristic(&v),
                g: ng,
                node: id,
            });
        }
    }
    Err(PlanError::NoPath)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::grid::cost::{DIAGONAL, STRAIGHT, octile};
    use crate::grid::map::{DIRS, Grid};
    use crate::grid::{SearchSpace, astar, len_of_cost};

    #[test]
    fn closures_over_a_grid_give_the_grid_planners_answer() {
        let g = Grid::from_fn(30, 20, |x, y| {
            let post = x % 4 == 2 && y % 3 == 1;
            let wall = x == 12 && y < 17;
            !(post || wall)
        });
        let (s, t) = ((0u32, 1u32), (28u32, 2u32));
        let free = |x: i64, y: i64| g.is_free_i(x, y);
        let moves = |&(x, y): &(u32, u32)| {
            let (x, y) = (i64::from(x), i64::from(y));
            DIRS.iter()
                .map(|&(dx, dy)| (i64::from(dx), i64::from(dy)))
                .filter(|&(dx, dy)| {
                    free(x + dx, y + dy)
                        && (dx == 0 || dy == 0 || (free(x + dx, y) && free(x, y + dy)))
                })
                .map(|(dx, dy)| {
                    let c = if dx != 0 && dy != 0 {
                        DIAGONAL
                    } else {
                        STRAIGHT
                    };
                    (((x + dx) as u32, (y + dy) as u32), c)
                })
                .collect::<Vec<_>>()
        };
        let h = |&(x, y): &(u32, u32)| octile(x.abs_diff(t.0), y.abs_diff(t.1));
        let found = astar_by(s, moves, h, |&c| c == t, None).unwrap();
        let grid_path = astar(&g, &mut SearchSpace::new(), s, t, None).unwrap();
        assert!((len_of_cost(found.cost) - grid_path.length).abs() < 1e-5);
        assert_eq!(found.nodes.first(), Some(&s));
        assert_eq!(found.nodes.last(), Some(&t));
        assert_eq!(
            astar_by(s, moves, h, |&c| c == (12, 0), None),
            Err(PlanError::NoPath)
        );
        assert!(matches!(
            astar_by(s, moves, h, |&c| c == t, Some(3)),
            Err(PlanError::BudgetExhausted { .. })
        ));
    }
}
