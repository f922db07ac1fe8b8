//! What the grid searches share: reusable per-node storage, endpoint checks and results.

use super::cost::{Cost, INFINITE, Open};
use super::map::{Cell, Grid};
use crate::error::{Endpoint, PlanError};
use std::collections::BinaryHeap;

/// A path found on a grid.
#[derive(Clone, Debug, PartialEq)]
pub struct GridPath {
    /// The cells from start to goal. For the 8-connected planners every step is a legal
    /// move; for the any-angle planners consecutive cells are waypoints in line of sight.
    pub cells: Vec<Cell>,
    /// The Euclidean length of the path in cells (through the cell centres).
    pub length: f64,
    /// Nodes the planner expanded (popped from its open list and processed).
    pub expansions: u64,
}

#[derive(Clone, Copy, Debug)]
pub(crate) struct Node {
    pub(crate) g: Cost,
    pub(crate) parent: u32,
    /// `== gen`: seen (g and parent valid); `== gen + 1`: closed.
    pub(crate) mark: u32,
}

/// Per-node storage reused across queries on grids of one size: g-values, parents and a
/// generation counter, so a query never clears the arrays.
#[derive(Debug, Default)]
pub struct SearchSpace {
    pub(crate) nodes: Vec<Node>,
    pub(crate) heap: BinaryHeap<Open>,
    /// The open list of A* and Dijkstra.
    pub(crate) open: super::bucket::BucketQueue<u32>,
    /// Closed flags as a bitset, for planners that visit far-apart nodes (JPS).
    pub(crate) shut: Vec<u64>,
    /// JPS's open list: entries carry their parent.
    pub(crate) jump_open: super::bucket::BucketQueue<super::jps::Entry>,
    /// JPS's expanded jump points in order, each with its parent's position here.
    pub(crate) jump_log: Vec<(u32, u32)>,
    /// True when the last search was JPS, whose closed set is `shut` (it leaves `nodes`
    /// alone).
    pub(crate) jumped: bool,
    pub(crate) generation: u32,
}

impl SearchSpace {
    /// An empty space; it grows to the grid at the first query.
    #[must_use]
    pub fn new() -> Self {
        Self::default()
    }

    /// Starts a new search over `len` nodes: a fresh generation, an empty open list.
    pub(crate) fn begin(&mut self, len: usize) {
        if self.nodes.len() != len || self.generation >= u32::MAX - 4 {
            self.nodes.clear();
            let blank = Node {
                g: INFINITE,
                parent: u32::MAX,
                mark: 0,
            };
            self.nodes.resize(len, blank);
            self.generation = 0;
        }
        self.generation += 2;
        self.heap.clear();
        self.jumped = false;
    }

    /// The g-value of `node` in the current search, [`INFINITE`] if unseen.
    #[inline]
    pub(crate) fn g(&self, node: u32) -> Cost {
        let n = &self.nodes[node as usize];
        if n.mark >= self.generation {
            n.g
        } else {
            INFINITE
        }
    }

    /// True when `node` was expanded in the last search.
    #[must_use]
    pub(crate) fn is_expanded(&self, node: u32) -> bool {
        if self.jumped {
            let word = self.shut.get(node as usize / 64).copied().unwrap_or(0);
            return word & (1 << (node % 64)) != 0;
        }
        self.nodes
            .get(node as usize)
            .is_some_and(|n| n.mark == self.generation + 1)
    }

    /// The cells the last search expanded (closed), in index order.
    #[must_use]
    pub(crate) fn expanded_cells(&self, grid: &Grid) -> Vec<Cell> {
        (0..grid.padded_len() as u32)
            .filter(|&i| self.is_expanded(i) && grid.free_at(i))
            .map(|i| grid.cell(i))
            .collect()
    }

    /// Follows parents from `goal` back to the start (whose parent is itself).
    pub(crate) fn trace(&self, grid: &Grid, goal: u32) -> Vec<Cell> {
        let mut cells = vec![grid.cell(goal)];
        let mut at = goal;
        while self.nodes[at as usize].parent != at {
            at = self.nodes[at as usize].parent;
            cells.push(grid.cell(at));
        }
        cells.reverse();
        cells
    }
}

/// Checks that `start` and `goal` are inside the map and free (the adapter every planner
/// runs first).
///
/// # Errors
/// [`PlanError::OutsideBounds`] or [`PlanError::InCollision`] for the first bad endpoint.
pub fn check_endpoints(grid: &Grid, start: Cell, goal: Cell) -> Result<(), PlanError> {
    for (cell, end) in [(start, Endpoint::Start), (goal, Endpoint::Goal)] {
        if cell.0 >= grid.width() || cell.1 >= grid.height() {
            return Err(PlanError::OutsideBounds(end));
        }
    }
    for (cell, end) in [(start, Endpoint::Start), (goal, Endpoint::Goal)] {
        if !grid.is_free(cell) {
            return Err(PlanError::InCollision(end));
        }
    }
    Ok(())
}

/// The error for a search that used its whole expansion budget.
pub(crate) fn budget_error(budget: u64) -> PlanError {
    PlanError::BudgetExhausted {
        budget: format!("{budget} expansions"),
    }
}
