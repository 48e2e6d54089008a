//! Pareto machinery for minimization: dominance, Deb's constraint
//! domination, the fast non-dominated sort and crowding distance of NSGA-II
//! (Deb, Pratap, Agarwal, Meyarivan 2002), an archive of non-dominated
//! designs and the two-objective hypervolume.

use super::problem::Evaluation;

/// `a` Pareto-dominates `b`: no worse in every objective, better in one.
pub fn dominates(a: &[f64], b: &[f64]) -> bool {
    let mut better = false;
    for (x, y) in a.iter().zip(b) {
        if x > y {
            return false;
        }
        if x < y {
            better = true;
        }
    }
    better
}

/// Deb (2000) constraint domination: a feasible design dominates an
/// infeasible one; of two infeasible designs the smaller violation
/// dominates; two feasible designs compare by Pareto dominance.
pub fn constrained_dominates(a: &Evaluation, b: &Evaluation) -> bool {
    match (a, b) {
        (Evaluation::Feasible(fa), Evaluation::Feasible(fb)) => dominates(fa, fb),
        (Evaluation::Feasible(_), Evaluation::Infeasible { .. }) => true,
        (Evaluation::Infeasible { .. }, Evaluation::Feasible(_)) => false,
        (
            Evaluation::Infeasible { violation: va, .. },
            Evaluation::Infeasible { violation: vb, .. },
        ) => va < vb,
    }
}

/// The fast non-dominated sort (Deb et al. 2002, section III-A) under
/// constraint domination: the fronts, each a list of indices into `evals`
/// in increasing index order, best front first.
pub fn non_dominated_fronts(evals: &[&Evaluation]) -> Vec<Vec<usize>> {
    let n = evals.len();
    let mut dominated_by_me: Vec<Vec<usize>> = vec![Vec::new(); n];
    let mut domination_count = vec![0usize; n];
    for p in 0..n {
        for q in (p + 1)..n {
            if constrained_dominates(evals[p], evals[q]) {
                dominated_by_me[p].push(q);
                domination_count[q] += 1;
            } else if constrained_dominates(evals[q], evals[p]) {
                dominated_by_me[q].push(p);
                domination_count[p] += 1;
            }
        }
    }
    let mut fronts = Vec::new();
    let mut current: Vec<usize> = (0..n).filter(|&i| domination_count[i] == 0).collect();
    while !current.is_empty() {
        let mut next = Vec::new();
        for &p in &current {
            for &q in &dominated_by_me[p] {
                domination_count[q] -= 1;
                if domination_count[q] == 0 {
                    next.push(q);
                }
            }
        }
        next.sort_unstable();
        fronts.push(std::mem::take(&mut current));
        current = next;
    }
    fronts
}

/// Crowding distance (Deb et al. 2002, section III-B) of each member of one
/// front, given by its objective vectors: per objective, the boundary
/// members get infinity and the others the normalized gap between their
/// neighbours, summed over objectives. Infeasible members (no objectives)
/// get 0.
pub fn crowding_distances(objectives: &[Option<&[f64]>]) -> Vec<f64> {
    let n = objectives.len();
    let mut distance = vec![0.0; n];
    let feasible: Vec<usize> = (0..n).filter(|&i| objectives[i].is_some()).collect();
    if feasible.is_empty() {
        return distance;
    }
    let m = objectives[feasible[0]].map_or(0, |f| f.len());
    let value = |i: usize, k: usize| objectives[i].map_or(f64::NAN, |f| f[k]);
    for k in 0..m {
        let mut order = feasible.clone();
        // Stable: equal values keep index order, so the result is deterministic.
        order.sort_by(|&a, &b| value(a, k).total_cmp(&value(b, k)));
        let lo = value(order[0], k);
        let hi = value(order[order.len() - 1], k);
        distance[order[0]] = f64::INFINITY;
        distance[order[order.len() - 1]] = f64::INFINITY;
        if hi > lo {
            for w in 1..order.len().saturating_sub(1) {
                let gap = value(order[w + 1], k) - value(order[w - 1], k);
                distance[order[w]] += gap / (hi - lo);
            }
        }
    }
    distance
}

/// An archive of mutually non-dominated feasible designs: a candidate enters
/// unless an archived design weakly dominates it (is no worse in every
/// objective), and evicts the designs it dominates. Entries keep their order
/// of arrival.
#[derive(Debug, Clone)]
pub struct ParetoArchive<T> {
    entries: Vec<(Vec<f64>, T)>,
}

impl<T> Default for ParetoArchive<T> {
    fn default() -> Self {
        ParetoArchive {
            entries: Vec::new(),
        }
    }
}

impl<T> ParetoArchive<T> {
    pub fn new() -> Self {
        Self::default()
    }

    /// Offers a design with objective vector `f`; returns whether it entered.
    pub fn offer(&mut self, f: &[f64], item: T) -> bool {
        if self
            .entries
            .iter()
            .any(|(g, _)| g.iter().zip(f).all(|(a, b)| a <= b))
        {
            return false;
        }
        self.entries.retain(|(g, _)| !dominates(f, g));
        self.entries.push((f.to_vec(), item));
        true
    }

    pub fn len(&self) -> usize {
        self.entries.len()
    }

    pub fn is_empty(&self) -> bool {
        self.entries.is_empty()
    }

    /// The entries in order of arrival.
    pub fn entries(&self) -> &[(Vec<f64>, T)] {
        &self.entries
    }

    pub fn into_entries(self) -> Vec<(Vec<f64>, T)> {
        self.entries
    }
}

/// The hypervolume (area) dominated by a two-objective point set and bounded
/// by the reference point `reference` (minimization); points not strictly
/// better than the reference in both objectives add nothing.
pub fn hypervolume_2d(points: &[[f64; 2]], reference: [f64; 2]) -> f64 {
    let mut pts: Vec<[f64; 2]> = points
        .iter()
        .copied()
        .filter(|p| p[0] < reference[0] && p[1] < reference[1])
        .collect();
    pts.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    let mut area = 0.0;
    let mut y_ceiling = reference[1];
    for p in pts {
        if p[1] < y_ceiling {
            area += (reference[0] - p[0]) * (y_ceiling - p[1]);
            y_ceiling = p[1];
        }
    }
    area
}

#[cfg(test)]
mod tests {
    use super::*;

    fn feas(f: &[f64]) -> Evaluation {
        Evaluation::Feasible(f.to_vec())
    }

    #[test]
    fn dominance_needs_one_strict_improvement() {
        assert!(dominates(&[1.0, 2.0], &[1.0, 3.0]));
        assert!(!dominates(&[1.0, 2.0], &[1.0, 2.0]));
        assert!(!dominates(&[0.0, 3.0], &[1.0, 2.0]));
    }

    #[test]
    fn feasible_beats_infeasible_and_smaller_violation_wins() {
        let f = feas(&[100.0]);
        let small = Evaluation::Infeasible {
            violation: 0.1,
            reason: String::new(),
        };
        let big = Evaluation::Infeasible {
            violation: 0.5,
            reason: String::new(),
        };
        assert!(constrained_dominates(&f, &small));
        assert!(!constrained_dominates(&small, &f));
        assert!(constrained_dominates(&small, &big));
    }

    #[test]
    fn fronts_of_a_small_set() {
        // (1,4) (2,2) (4,1) are mutually non-dominated; (3,3) is dominated by
        // (2,2) only; (5,5) by all; the infeasible one comes last.
        let e = [
            feas(&[3.0, 3.0]),
            feas(&[1.0, 4.0]),
            feas(&[5.0, 5.0]),
            feas(&[2.0, 2.0]),
            Evaluation::Infeasible {
                violation: 1.0,
                reason: String::new(),
            },
            feas(&[4.0, 1.0]),
        ];
        let refs: Vec<&Evaluation> = e.iter().collect();
        let fronts = non_dominated_fronts(&refs);
        assert_eq!(fronts, vec![vec![1, 3, 5], vec![0], vec![2], vec![4]]);
    }

    #[test]
    fn crowding_gives_boundaries_infinity_and_interior_normalized_gaps() {
        let pts = [[0.0, 1.0], [0.25, 0.5], [1.0, 0.0]];
        let refs: Vec<Option<&[f64]>> = pts.iter().map(|p| Some(&p[..])).collect();
        let d = crowding_distances(&refs);
        assert!(d[0].is_infinite() && d[2].is_infinite());
        // gap/range per objective: (1 - 0)/1 + (1 - 0)/1 = 2.
        assert!((d[1] - 2.0).abs() < 1e-12);
    }

    #[test]
    fn archive_keeps_only_non_dominated() {
        let mut a = ParetoArchive::new();
        assert!(a.offer(&[2.0, 2.0], 'a'));
        assert!(a.offer(&[1.0, 3.0], 'b'));
        assert!(
            !a.offer(&[2.0, 2.0], 'c'),
            "a duplicate is weakly dominated"
        );
        assert!(!a.offer(&[3.0, 3.0], 'd'));
        assert!(a.offer(&[1.0, 1.0], 'e'), "dominates both");
        let items: Vec<char> = a.entries().iter().map(|e| e.1).collect();
        assert_eq!(items, vec!['e']);
    }

    #[test]
    fn hypervolume_of_a_staircase() {
        // Points (0,1),(0.5,0.5),(1,0) with reference (2,2):
        // 2*1 + 1.5*0.5 + 1*0.5 = 3.25.
        let hv = hypervolume_2d(&[[1.0, 0.0], [0.0, 1.0], [0.5, 0.5]], [2.0, 2.0]);
        assert!((hv - 3.25).abs() < 1e-12, "{hv}");
        assert_eq!(hypervolume_2d(&[[3.0, 0.0]], [2.0, 2.0]), 0.0);
    }
}
