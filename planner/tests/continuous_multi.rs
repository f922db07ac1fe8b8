//! Multi-robot planning: prioritized plans have no vertex or edge conflicts on random
//! instances (checked here independently), failures are reported with the failing robot,
//! and the Hungarian assignment matches brute force.

use rand::seq::SliceRandom;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use readylog_planner::PlanError;
use readylog_planner::continuous::multi::assignment::assign_goals;
use readylog_planner::continuous::multi::prioritized::{PrioritizedParams, plan_prioritized};
use readylog_planner::continuous::multi::{Graph, first_conflict};

fn random_grid(rng: &mut ChaCha8Rng, w: usize, h: usize, blocked: f64) -> Vec<String> {
    (0..h)
        .map(|_| {
            (0..w)
                .map(|_| {
                    if rng.random::<f64>() < blocked {
                        '#'
                    } else {
                        '.'
                    }
                })
                .collect()
        })
        .collect()
}

/// Distinct random vertices of the largest component.
fn pick(g: &Graph, rng: &mut ChaCha8Rng, k: usize) -> Vec<usize> {
    let mut best: Vec<usize> = Vec::new();
    let mut seen = vec![false; g.len()];
    for v in 0..g.len() {
        if seen[v] || g.adj[v].is_empty() {
            continue;
        }
        let d = g.distances(v);
        let comp: Vec<usize> = (0..g.len()).filter(|&u| d[u] != u32::MAX).collect();
        for &u in &comp {
            seen[u] = true;
        }
        if comp.len() > best.len() {
            best = comp;
        }
    }
    best.shuffle(rng);
    best.truncate(k);
    best
}

/// Independent conflict check: per time step, positions distinct and no swaps; moves are
/// along edges or waits.
fn assert_conflict_free(g: &Graph, paths: &[Vec<usize>]) {
    let horizon = paths.iter().map(Vec::len).max().unwrap();
    let at = |p: &Vec<usize>, t: usize| p[t.min(p.len() - 1)];
    for t in 0..horizon {
        let mut now: Vec<usize> = paths.iter().map(|p| at(p, t)).collect();
        now.sort_unstable();
        assert!(
            now.windows(2).all(|w| w[0] != w[1]),
            "vertex conflict at t={t}"
        );
        for (a, pa) in paths.iter().enumerate() {
            let (u, v) = (at(pa, t), at(pa, t + 1));
            assert!(u == v || g.adj[u].contains(&v), "robot {a} jumps {u}->{v}");
            for pb in &paths[a + 1..] {
                assert!(
                    !(at(pb, t) == v && at(pb, t + 1) == u && u != v),
                    "edge conflict at t={t}"
                );
            }
        }
    }
}

#[test]
fn prioritized_plans_are_conflict_free_on_random_instances() {
    let mut rng = ChaCha8Rng::seed_from_u64(17);
    let (mut solved, mut failed) = (0, 0);
    for _ in 0..40 {
        let rows = random_grid(&mut rng, 12, 12, 0.2);
        let refs: Vec<&str> = rows.iter().map(String::as_str).collect();
        let g = Graph::from_grid(&refs);
        let v = pick(&g, &mut rng, 16);
        let (starts, goals) = v.split_at(8);
        match plan_prioritized(&g, starts, goals, None, &PrioritizedParams::default()) {
            Ok(paths) => {
                solved += 1;
                for (i, p) in paths.iter().enumerate() {
                    assert_eq!((p[0], *p.last().unwrap()), (starts[i], goals[i]));
                }
                assert_conflict_free(&g, &paths);
                assert_eq!(first_conflict(&paths), None);
            }
            Err(f) => {
                failed += 1;
                // The robots before the failing one are planned and conflict-free.
                let done: Vec<Vec<usize>> =
                    f.planned.into_iter().filter(|p| !p.is_empty()).collect();
                assert!(done.len() <= f.robot);
                if done.len() > 1 {
                    assert_conflict_free(&g, &done);
                }
            }
        }
    }
    assert!(
        solved >= 30,
        "prioritized solved only {solved} of 40 ({failed} failures)"
    );
}

#[test]
fn a_robot_parked_in_the_only_corridor_is_a_reported_failure() {
    // Robot 0's goal is the middle of the corridor robot 1 must cross.
    let g = Graph::from_grid(&["......."]);
    let err =
        plan_prioritized(&g, &[1, 0], &[3, 6], None, &PrioritizedParams::default()).unwrap_err();
    assert_eq!(err.robot, 1);
    assert_eq!(err.error, PlanError::NoPath);
    assert_eq!(err.planned[0], vec![1, 2, 3]);
    // In the other order robot 1 crosses first and robot 0 follows it.
    let ok = plan_prioritized(
        &g,
        &[1, 0],
        &[3, 6],
        Some(&[1, 0]),
        &PrioritizedParams::default(),
    );
    assert!(ok.is_err() || first_conflict(&ok.unwrap()).is_none());
}

#[test]
fn a_swap_on_a_line_is_a_reported_failure() {
    let line = Graph::from_grid(&["......"]);
    let err =
        plan_prioritized(&line, &[0, 5], &[5, 0], None, &PrioritizedParams::default()).unwrap_err();
    assert_eq!(
        err.robot, 1,
        "nobody can swap on a line; the failure names the second robot"
    );
    assert_eq!(err.planned[0], vec![0, 1, 2, 3, 4, 5]);
}

#[test]
fn duplicate_starts_and_goals_are_bad_input() {
    let g = Graph::from_grid(&["....", "...."]);
    let e =
        plan_prioritized(&g, &[0, 0], &[3, 4], None, &PrioritizedParams::default()).unwrap_err();
    assert_eq!(
        (e.robot, e.error),
        (1, PlanError::InCollision(readylog_planner::Endpoint::Start))
    );
    let e =
        plan_prioritized(&g, &[0, 1], &[3, 3], None, &PrioritizedParams::default()).unwrap_err();
    assert_eq!(
        (e.robot, e.error),
        (1, PlanError::InCollision(readylog_planner::Endpoint::Goal))
    );
    let e =
        plan_prioritized(&g, &[0, 99], &[3, 4], None, &PrioritizedParams::default()).unwrap_err();
    assert_eq!(
        e.error,
        PlanError::OutsideBounds(readylog_planner::Endpoint::Start)
    );
}

fn permutations(n: usize) -> Vec<Vec<usize>> {
    if n == 0 {
        return vec![Vec::new()];
    }
    let mut out = Vec::new();
    for p in permutations(n - 1) {
        for i in 0..=p.len() {
            let mut q = p.clone();
            q.insert(i, n - 1);
            out.push(q);
        }
    }
    out
}

#[test]
fn hungarian_assignment_matches_brute_force() {
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    for _ in 0..25 {
        let rows = random_grid(&mut rng, 9, 9, 0.15);
        let refs: Vec<&str> = rows.iter().map(String::as_str).collect();
        let g = Graph::from_grid(&refs);
        let k = rng.random_range(1..=6);
        let v = pick(&g, &mut rng, 2 * k);
        let (starts, goals) = v.split_at(k);
        let a = assign_goals(&g, starts, goals).unwrap();
        let dist: Vec<Vec<u32>> = starts.iter().map(|&s| g.distances(s)).collect();
        let cost = |perm: &[usize]| -> u64 {
            perm.iter()
                .enumerate()
                .map(|(i, &j)| u64::from(dist[i][goals[j]]))
                .sum()
        };
        let best = permutations(k).iter().map(|p| cost(p)).min().unwrap();
        assert_eq!(a.total, best);
        assert_eq!(cost(&a.goal_of), best);
        let mut seen = a.goal_of.clone();
        seen.sort_unstable();
        assert_eq!(seen, (0..k).collect::<Vec<_>>());
    }
}

#[test]
fn unreachable_goals_cannot_be_assigned() {
    let g = Graph::from_grid(&["..#..", "..#.."]);
    assert_eq!(assign_goals(&g, &[0, 1], &[3, 4]), Err(PlanError::NoPath));
    let a = assign_goals(&g, &[0, 3], &[4, 1]).unwrap();
    assert_eq!(a.goal_of, vec![1, 0]);
}

use readylog_planner::continuous::multi::push_and_swap::{plan_push_and_swap, timed_paths};

#[test]
fn push_and_swap_solves_a_corridor_swap_that_prioritized_planning_cannot() {
    // A corridor of seven cells with a one-cell pocket above the middle; the two robots at
    // its ends must exchange places.
    let g = Graph::from_grid(&["###.###", "......."]);
    let (starts, goals) = ([7, 13], [13, 7]);
    for order in [[0, 1], [1, 0]] {
        let r = plan_prioritized(
            &g,
            &starts,
            &goals,
            Some(&order),
            &PrioritizedParams::default(),
        );
        assert!(
            r.is_err(),
            "prioritized planning solved the swap in order {order:?}"
        );
    }
    let moves = plan_push_and_swap(&g, &starts, &goals, 10_000).unwrap();
    let paths = timed_paths(&starts, &moves);
    assert_conflict_free(&g, &paths);
    assert_eq!(first_conflict(&paths), None);
    assert_eq!(
        (*paths[0].last().unwrap(), *paths[1].last().unwrap()),
        (13, 7)
    );
}

#[test]
fn push_and_swap_is_conflict_free_on_random_instances() {
    let mut rng = ChaCha8Rng::seed_from_u64(23);
    let mut solved = 0;
    for _ in 0..40 {
        let rows = random_grid(&mut rng, 10, 10, 0.15);
        let refs: Vec<&str> = rows.iter().map(String::as_str).collect();
        let g = Graph::from_grid(&refs);
        let v = pick(&g, &mut rng, 20);
        let (starts, goals) = v.split_at(10);
        match plan_push_and_swap(&g, starts, goals, 200_000) {
            Ok(moves) => {
                solved += 1;
                let paths = timed_paths(starts, &moves);
                assert_conflict_free(&g, &paths);
                for (i, p) in paths.iter().enumerate() {
                    assert_eq!(*p.last().unwrap(), goals[i], "robot {i} did not arrive");
                }
            }
            Err(e) => assert!(
                matches!(e, PlanError::NoPath | PlanError::BudgetExhausted { .. }),
                "{e}"
            ),
        }
    }
    assert!(solved >= 36, "push and swap solved only {solved} of 40");
}

#[test]
fn push_and_swap_cannot_swap_on_a_line() {
    let g = Graph::from_grid(&["......"]);
    assert_eq!(
        plan_push_and_swap(&g, &[0, 5], &[5, 0], 10_000),
        Err(PlanError::NoPath)
    );
    let e = plan_push_and_swap(&g, &[0, 0], &[5, 4], 10_000).unwrap_err();
    assert_eq!(e, PlanError::InCollision(readylog_planner::Endpoint::Start));
}
