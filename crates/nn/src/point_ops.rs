//! The sampling and grouping steps of PointNet++ (Qi et al. 2017) for the 6-DoF GraspNet
//! baseline: farthest point sampling and ball query, on plain point arrays (they choose
//! indices; the network layers gather features by them). Deterministic: FPS starts from a
//! given index and breaks distance ties by the lower index.

/// Squared distance.
fn d2(a: &[f32; 3], b: &[f32; 3]) -> f32 {
    (a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)
}

/// `n` indices of `points` by farthest point sampling from `start`: each next point is the
/// one farthest from those already chosen (ties: the lowest index). With fewer than `n`
/// points the choice cycles through the sampled ones again, so the output always has `n`
/// entries (what a fixed-size layer needs). Empty input gives an empty output.
pub fn farthest_point_sample(points: &[[f32; 3]], n: usize, start: usize) -> Vec<usize> {
    if points.is_empty() || n == 0 {
        return Vec::new();
    }
    let mut out = Vec::with_capacity(n);
    let mut dist = vec![f32::INFINITY; points.len()];
    let mut next = start % points.len();
    for _ in 0..n.min(points.len()) {
        out.push(next);
        let c = points[next];
        let (mut best, mut best_d) = (0, -1.0f32);
        for (i, p) in points.iter().enumerate() {
            let d = dist[i].min(d2(p, &c));
            dist[i] = d;
            if d > best_d {
                (best, best_d) = (i, d);
            }
        }
        next = best;
    }
    let m = out.len();
    for k in m..n {
        out.push(out[k % m]);
    }
    out
}

/// For each centre, `k` indices of points within `radius` of it: the first ones in index
/// order, padded by repeating the first found (PointNet++'s convention). A centre with no
/// point in range (impossible when the centres are points of the cloud) gets its nearest
/// point `k` times.
pub fn ball_query(points: &[[f32; 3]], centres: &[[f32; 3]], radius: f32, k: usize) -> Vec<Vec<usize>> {
    let mut groups = ball_query_distinct(points, centres, radius, k);
    for g in &mut groups {
        if let Some(&first) = g.first() {
            g.resize(k, first);
        }
    }
    groups
}

/// [`ball_query`] without the padding: each group's distinct members (at most `k`, at least
/// one). A padded copy repeats the first member, so it changes no channel-wise maximum: the
/// network runs its shared MLP on these alone (on a one-view cloud most of a level-2 group
/// is padding).
pub fn ball_query_distinct(points: &[[f32; 3]], centres: &[[f32; 3]], radius: f32, k: usize) -> Vec<Vec<usize>> {
    let r2 = radius * radius;
    centres
        .iter()
        .map(|c| {
            let mut found: Vec<usize> = Vec::with_capacity(k);
            for (i, p) in points.iter().enumerate() {
                if d2(p, c) <= r2 {
                    found.push(i);
                    if found.len() == k {
                        break;
                    }
                }
            }
            if found.is_empty() && k > 0 {
                let nearest = (0..points.len()).min_by(|&a, &b| d2(&points[a], c).total_cmp(&d2(&points[b], c)));
                found.extend(nearest);
            }
            found
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    fn cloud(n: usize, seed: u64) -> Vec<[f32; 3]> {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        (0..n).map(|_| [rng.gen_range(-0.05..0.05), rng.gen_range(-0.05..0.05), rng.gen_range(0.0..0.08)]).collect()
    }

    /// FPS by its definition: recompute every point's distance to the chosen set each step.
    fn naive_fps(p: &[[f32; 3]], n: usize, start: usize) -> Vec<usize> {
        let mut out = vec![start];
        while out.len() < n {
            let far = (0..p.len()).map(|i| (i, out.iter().map(|&j| d2(&p[i], &p[j])).fold(f32::INFINITY, f32::min))).fold((0, -1.0f32), |best, (i, d)| if d > best.1 { (i, d) } else { best });
            out.push(far.0);
        }
        out
    }

    #[test]
    fn fps_equals_the_definition_and_spreads_the_points() {
        let p = cloud(300, 1);
        let got = farthest_point_sample(&p, 40, 7);
        assert_eq!(got, naive_fps(&p, 40, 7));
        let mut uniq = got.clone();
        uniq.sort_unstable();
        uniq.dedup();
        assert_eq!(uniq.len(), 40, "no point twice while there are enough");
        // Spread: the chosen points are farther apart than as many random ones.
        let min_gap = |ix: &[usize]| ix.iter().enumerate().flat_map(|(a, &i)| ix[a + 1..].iter().map(move |&j| (i, j))).map(|(i, j)| d2(&p[i], &p[j])).fold(f32::INFINITY, f32::min);
        assert!(min_gap(&got) > 4.0 * min_gap(&(0..40).collect::<Vec<_>>()));
        assert_eq!(farthest_point_sample(&p[..3], 5, 0).len(), 5, "too few points: cycles");
        assert!(farthest_point_sample(&[], 5, 0).is_empty());
    }

    #[test]
    fn ball_query_equals_brute_force() {
        let p = cloud(500, 2);
        let centres: Vec<[f32; 3]> = farthest_point_sample(&p, 16, 0).into_iter().map(|i| p[i]).collect();
        let got = ball_query(&p, &centres, 0.02, 32);
        for (c, g) in centres.iter().zip(&got) {
            let within: Vec<usize> = (0..p.len()).filter(|&i| d2(&p[i], c) <= 0.02 * 0.02).collect();
            let mut want: Vec<usize> = within.iter().copied().take(32).collect();
            want.resize(32, within[0]);
            assert_eq!(g, &want);
        }
        let far = ball_query(&p, &[[1.0, 1.0, 1.0]], 0.01, 4);
        assert_eq!(far[0].len(), 4);
        assert!(far[0].iter().all(|&i| i == far[0][0]), "no point in range: the nearest, repeated");
        // The distinct groups are the padded ones up to their first repeat.
        for (d, g) in ball_query_distinct(&p, &centres, 0.02, 32).iter().zip(&got) {
            assert_eq!(&g[..d.len()], &d[..]);
            assert!(g[d.len()..].iter().all(|&i| i == d[0]));
        }
        assert_eq!(ball_query_distinct(&p, &[[1.0, 1.0, 1.0]], 0.01, 4)[0].len(), 1);
    }
}
