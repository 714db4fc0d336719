//! Statistics for success tables: binomial confidence intervals for one (method, scenario)
//! cell and the exact McNemar test for two methods run on the same seeded trials (and the
//! median the studies summarise with).
//!
//! Everything here is written from the formulas, without a statistics crate:
//! - the normal quantile is Acklam's rational approximation followed by one Halley step
//!   against an erfc computed to near machine precision;
//! - binomial probabilities are summed in log space, so counts in the millions neither
//!   overflow nor underflow.
use super::ReportError;

/// The median of `v` (the mean of the two middle values when their number is even), or None
/// when it is empty.
pub fn median(mut v: Vec<f64>) -> Option<f64> {
    if v.is_empty() {
        return None;
    }
    v.sort_by(f64::total_cmp);
    let n = v.len();
    Some(if n % 2 == 1 { v[n / 2] } else { 0.5 * (v[n / 2 - 1] + v[n / 2]) })
}

/// Quantile of the standard normal distribution (inverse CDF): the `x` with `Phi(x) = p`.
///
/// Returns `-inf` for `p == 0`, `+inf` for `p == 1` and NaN outside `[0, 1]`. Accurate to a
/// few ulps over the whole range: Acklam's approximation (relative error 1.15e-9) is
/// refined by one Halley step, which roughly triples the number of correct digits.
pub fn normal_quantile(p: f64) -> f64 {
    if p.is_nan() || !(0.0..=1.0).contains(&p) {
        return f64::NAN;
    }
    if p == 0.0 {
        return f64::NEG_INFINITY;
    }
    if p == 1.0 {
        return f64::INFINITY;
    }
    let x = acklam(p);
    // Halley step on Phi(x) - p. In the upper tail the residual is formed from the
    // complement so it keeps its relative precision.
    let e = if x <= 0.0 { normal_cdf(x) - p } else { (1.0 - p) - normal_cdf(-x) };
    let u = e * (2.0 * std::f64::consts::PI).sqrt() * (0.5 * x * x).exp();
    x - u / (1.0 + 0.5 * x * u)
}

/// Acklam's rational approximation of the normal quantile (P. J. Acklam, "An algorithm for
/// computing the inverse normal cumulative distribution function", 2003). The coefficients
/// are the published ones.
fn acklam(p: f64) -> f64 {
    const A: [f64; 6] = [-3.969_683_028_665_376e1, 2.209_460_984_245_205e2, -2.759_285_104_469_687e2, 1.383_577_518_672_69e2, -3.066_479_806_614_716e1, 2.506_628_277_459_239];
    const B: [f64; 5] = [-5.447_609_879_822_406e1, 1.615_858_368_580_409e2, -1.556_989_798_598_866e2, 6.680_131_188_771_972e1, -1.328_068_155_288_572e1];
    const C: [f64; 6] = [-7.784_894_002_430_293e-3, -3.223_964_580_411_365e-1, -2.400_758_277_161_838, -2.549_732_539_343_734, 4.374_664_141_464_968, 2.938_163_982_698_783];
    const D: [f64; 4] = [7.784_695_709_041_462e-3, 3.224_671_290_700_398e-1, 2.445_134_137_142_996, 3.754_408_661_907_416];
    const P_LOW: f64 = 0.024_25;
    let tail = |q: f64| {
        let q = (-2.0 * q.ln()).sqrt();
        (((((C[0] * q + C[1]) * q + C[2]) * q + C[3]) * q + C[4]) * q + C[5]) / ((((D[0] * q + D[1]) * q + D[2]) * q + D[3]) * q + 1.0)
    };
    if p < P_LOW {
        tail(p)
    } else if p <= 1.0 - P_LOW {
        let q = p - 0.5;
        let r = q * q;
        (((((A[0] * r + A[1]) * r + A[2]) * r + A[3]) * r + A[4]) * r + A[5]) * q / (((((B[0] * r + B[1]) * r + B[2]) * r + B[3]) * r + B[4]) * r + 1.0)
    } else {
        -tail(1.0 - p)
    }
}

/// Standard normal CDF, `Phi(x) = erfc(-x / sqrt(2)) / 2`.
fn normal_cdf(x: f64) -> f64 {
    0.5 * erfc(-x / std::f64::consts::SQRT_2)
}

/// Complementary error function, to near machine precision in relative terms for `x >= 0`
/// (where it is small) and in absolute terms for `x < 0`.
fn erfc(x: f64) -> f64 {
    if x < 0.0 {
        return 2.0 - erfc(-x);
    }
    let frac_2_sqrt_pi = std::f64::consts::FRAC_2_SQRT_PI;
    if x < 2.0 {
        // erf(x) = 2/sqrt(pi) * exp(-x^2) * sum_n 2^n x^(2n+1) / (1*3*...*(2n+1)):
        // all terms positive, so no cancellation inside the sum.
        let mut term = x;
        let mut sum = x;
        let mut n = 0.0;
        while term > sum * 1e-17 {
            n += 1.0;
            term *= 2.0 * x * x / (2.0 * n + 1.0);
            sum += term;
        }
        1.0 - frac_2_sqrt_pi * (-x * x).exp() * sum
    } else {
        // Continued fraction erfc(x) = exp(-x^2)/sqrt(pi) * 1/(x + (1/2)/(x + 1/(x + (3/2)/(x + ...)))),
        // evaluated backwards from a depth that converges for x >= 2.
        let mut f = x;
        for k in (1..=120).rev() {
            f = x + (k as f64 / 2.0) / f;
        }
        frac_2_sqrt_pi / 2.0 * (-x * x).exp() / f
    }
}

/// Two-sided critical value `z` for a confidence level, e.g. 1.959964 for 0.95.
fn two_sided_z(confidence: f64) -> f64 {
    normal_quantile(0.5 + confidence / 2.0)
}

/// Wilson score interval (without continuity correction) for `successes` out of `trials`,
/// as fractions in `[0, 1]`, at the given two-sided `confidence` (e.g. 0.95).
///
/// Preferred over the Wald interval for benchmark tables because it stays inside `[0, 1]`
/// and keeps its coverage at 0 or 101 successes out of 101. `trials == 0` gives `(0, 1)`:
/// nothing is known. `successes` above `trials` is clamped to `trials`. `confidence` must lie
/// in `(0, 1)`; outside it the bounds are NaN.
pub fn wilson_interval(successes: u64, trials: u64, confidence: f64) -> (f64, f64) {
    if !(confidence > 0.0 && confidence < 1.0) {
        return (f64::NAN, f64::NAN);
    }
    if trials == 0 {
        return (0.0, 1.0);
    }
    let n = trials as f64;
    let x = successes.min(trials) as f64;
    let p = x / n;
    let z = two_sided_z(confidence);
    let z2 = z * z;
    let centre = p + z2 / (2.0 * n);
    let half = z * (p * (1.0 - p) / n + z2 / (4.0 * n * n)).sqrt();
    let denom = 1.0 + z2 / n;
    // At x = 0 or x = n one bound is exactly 0 or 1 in exact arithmetic; say so exactly.
    let low = if x == 0.0 { 0.0 } else { (centre - half) / denom };
    let high = if x == n { 1.0 } else { (centre + half) / denom };
    (low.max(0.0), high.min(1.0))
}

/// Clopper-Pearson ("exact") interval for `successes` out of `trials`, as fractions in
/// `[0, 1]`, at the given two-sided `confidence`.
///
/// Conservative: its coverage is at least `confidence` for every true rate, which the
/// Wilson interval only achieves on average. The bounds solve `P(X >= x; n, lo) = a/2` and
/// `P(X <= x; n, hi) = a/2` with `a = 1 - confidence`, found by bisection on the exact
/// binomial tails. `trials == 0` gives `(0, 1)`; `successes` above `trials` is clamped.
/// `confidence` must lie in `(0, 1]`.
pub fn clopper_pearson_interval(successes: u64, trials: u64, confidence: f64) -> (f64, f64) {
    if trials == 0 {
        return (0.0, 1.0);
    }
    let n = trials;
    let x = successes.min(trials);
    let half_alpha = (1.0 - confidence) / 2.0;
    let low = if x == 0 {
        0.0
    } else if x == n {
        half_alpha.powf(1.0 / n as f64)
    } else {
        // P(X >= x; p) grows with p.
        bisect(|p| 1.0 - binomial_cdf(x - 1, n, p) - half_alpha)
    };
    let high = if x == n {
        1.0
    } else if x == 0 {
        1.0 - half_alpha.powf(1.0 / n as f64)
    } else {
        // P(X <= x; p) falls with p; negate to get a rising function.
        bisect(|p| half_alpha - binomial_cdf(x, n, p))
    };
    (low, high)
}

/// Root of a rising function on `(0, 1)` by bisection to double precision.
fn bisect(f: impl Fn(f64) -> f64) -> f64 {
    let (mut lo, mut hi) = (0.0_f64, 1.0_f64);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        if f(mid) < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// `ln(n!)`: exact sums of logarithms for small `n`, Stirling's series beyond.
fn ln_factorial(n: u64) -> f64 {
    if n < 256 {
        (2..=n).map(|k| (k as f64).ln()).sum()
    } else {
        let x = n as f64;
        let inv = 1.0 / x;
        let inv2 = inv * inv;
        x * x.ln() - x + 0.5 * (2.0 * std::f64::consts::PI * x).ln() + inv * (1.0 / 12.0 - inv2 * (1.0 / 360.0 - inv2 * (1.0 / 1260.0 - inv2 / 1680.0)))
    }
}

/// `ln C(n, k)`.
fn ln_choose(n: u64, k: u64) -> f64 {
    ln_factorial(n) - ln_factorial(k) - ln_factorial(n - k)
}

/// `ln P(X <= k)` for `X ~ Bin(n, p)`, `0 < p < 1`, `k <= n`: the largest term times a sum
/// of ratios to it, so nothing overflows and the leading terms keep their precision.
fn ln_binomial_cdf(k: u64, n: u64, p: f64) -> f64 {
    let (lp, lq) = (p.ln(), (-p).ln_1p());
    let ln_pmf = |i: u64| ln_choose(n, i) + i as f64 * lp + (n - i) as f64 * lq;
    // The pmf rises up to its mode and falls after, so the largest term of the sum is at
    // min(k, mode).
    let mode = (((n + 1) as f64 * p).floor() as u64).min(n);
    let top = k.min(mode);
    let ln_top = ln_pmf(top);
    let odds = p / (1.0 - p);
    let mut sum = 1.0;
    // Below the top term: pmf(i-1)/pmf(i) = i / ((n-i+1) * odds).
    let mut ratio = 1.0;
    let mut i = top;
    while i > 0 {
        ratio *= i as f64 / ((n - i + 1) as f64 * odds);
        sum += ratio;
        if ratio < sum * 1e-18 {
            break;
        }
        i -= 1;
    }
    // Above the top term, up to k: pmf(i+1)/pmf(i) = (n-i) * odds / (i+1).
    let mut ratio = 1.0;
    for i in top..k {
        ratio *= (n - i) as f64 * odds / (i + 1) as f64;
        sum += ratio;
        if ratio < sum * 1e-18 {
            break;
        }
    }
    ln_top + sum.ln()
}

/// `P(X <= k)` for `X ~ Bin(n, p)`.
fn binomial_cdf(k: u64, n: u64, p: f64) -> f64 {
    if k >= n || p <= 0.0 {
        return 1.0;
    }
    if p >= 1.0 {
        return 0.0;
    }
    ln_binomial_cdf(k, n, p).exp().min(1.0)
}

/// Two-sided exact McNemar test from the discordant counts of a paired comparison:
/// `b` trials where only method A succeeded, `c` where only method B did.
///
/// Conditional on `b + c`, under the null hypothesis (both methods equally good) `b` is
/// `Bin(b + c, 1/2)`, so the p-value is `min(1, 2 * P(X <= min(b, c)))`. This is the test to
/// use for two planners run on the same seeded scenes: the per-scene pairing removes the
/// scene difficulty from the comparison. `b == c` (including `0, 0`) gives 1.
pub fn mcnemar_exact(b: u64, c: u64) -> f64 {
    let n = b + c;
    let k = b.min(c);
    if 2 * k >= n {
        return 1.0;
    }
    (std::f64::consts::LN_2 + ln_binomial_cdf(k, n, 0.5)).exp().min(1.0)
}

/// Holm's step-down adjustment of a family of p-values (Holm 1979), in the input's order:
/// sorted ascending, the i-th smallest (from 0) becomes `max over j <= i of min(1, (m - j) *
/// p_(j))`, so the adjusted values keep the raw order and control the family-wise error rate
/// at any level without assuming independence. A family of one is unchanged. NaN stays NaN.
pub fn holm(p: &[f64]) -> Vec<f64> {
    let m = p.len();
    let mut order: Vec<usize> = (0..m).collect();
    order.sort_by(|&a, &b| p[a].total_cmp(&p[b]));
    let mut out = vec![f64::NAN; m];
    let mut running: f64 = 0.0;
    for (j, &i) in order.iter().enumerate() {
        if p[i].is_nan() {
            continue;
        }
        running = running.max(((m - j) as f64 * p[i]).min(1.0));
        out[i] = running;
    }
    out
}

/// Counts of a paired comparison of two per-trial outcome lists, in McNemar table order:
/// `(both succeeded, only a, only b, neither)`. Trial `i` of `a` and of `b` must be the same
/// scene (same seed).
///
/// # Errors
/// [`ReportError::UnequalLengths`] when the lists differ in length: they cannot be paired.
pub fn paired_counts(a: &[bool], b: &[bool]) -> Result<(u64, u64, u64, u64), ReportError> {
    if a.len() != b.len() {
        return Err(ReportError::UnequalLengths { a: a.len(), b: b.len() });
    }
    let mut counts = (0, 0, 0, 0);
    for (&x, &y) in a.iter().zip(b) {
        match (x, y) {
            (true, true) => counts.0 += 1,
            (true, false) => counts.1 += 1,
            (false, true) => counts.2 += 1,
            (false, false) => counts.3 += 1,
        }
    }
    Ok(counts)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn median_of_odd_even_and_empty() {
        assert_eq!(median(vec![3.0, 1.0, 2.0]), Some(2.0));
        assert_eq!(median(vec![4.0, 1.0, 2.0, 3.0]), Some(2.5));
        assert_eq!(median(vec![]), None);
    }

    fn close(actual: f64, expected: f64, tol: f64) -> bool {
        (actual - expected).abs() <= tol
    }

    fn assert_interval(actual: (f64, f64), expected: (f64, f64), tol: f64) {
        assert!(close(actual.0, expected.0, tol) && close(actual.1, expected.1, tol), "got {actual:?}, expected {expected:?} within {tol}");
    }

    #[test]
    fn normal_quantile_matches_scipy() {
        // Values printed by scipy 1.17.1, scipy.stats.norm.ppf(p).
        let cases = [(0.975, 1.959963984540054), (0.995, 2.5758293035489004), (0.95, 1.6448536269514722), (1e-10, -6.361340902404056), (0.8413447460685429, 1.0), (1.0 - 1e-12, 7.0344869100478356)];
        for (p, x) in cases {
            let got = normal_quantile(p);
            assert!(close(got, x, 1e-12 * x.abs().max(1.0)), "ppf({p}) = {got}, want {x}");
        }
        assert_eq!(normal_quantile(0.5), 0.0);
        assert_eq!(normal_quantile(0.0), f64::NEG_INFINITY);
        assert_eq!(normal_quantile(1.0), f64::INFINITY);
        assert!(normal_quantile(1.5).is_nan());
        assert!(normal_quantile(f64::NAN).is_nan());
    }

    #[test]
    fn normal_quantile_is_antisymmetric() {
        for p in [1e-300, 1e-20, 1e-5, 0.01, 0.02425, 0.1, 0.3, 0.49] {
            let (lo, hi) = (normal_quantile(p), normal_quantile(1.0 - p));
            // 1 - p is rounded, so compare where it is exact enough.
            if p >= 1e-5 {
                assert!(close(lo, -hi, 1e-9), "p = {p}: {lo} vs {hi}");
            }
            assert!(lo < 0.0 && lo.is_finite());
        }
    }

    #[test]
    fn wilson_matches_newcombe_1998() {
        // R. G. Newcombe, "Two-sided confidence intervals for the single proportion:
        // comparison of seven methods", Statistics in Medicine 17 (1998) 857-872, Table II,
        // method 3 (Wilson score, no continuity correction), 95%, published to 4 decimals.
        assert_interval(wilson_interval(81, 263, 0.95), (0.2553, 0.3662), 5e-5);
        assert_interval(wilson_interval(15, 148, 0.95), (0.0624, 0.1605), 5e-5);
        assert_interval(wilson_interval(0, 20, 0.95), (0.0, 0.1611), 5e-5);
        assert_interval(wilson_interval(1, 29, 0.95), (0.0061, 0.1718), 5e-5);
    }

    #[test]
    fn wilson_matches_statsmodels() {
        // Printed by statsmodels 0.15.0, proportion_confint(x, n, alpha, method="wilson").
        let cases = [
            (81, 263, 0.95, (0.2552885198782742, 0.36620957698280004)),
            (0, 10, 0.95, (0.0, 0.27753279986288926)),
            (10, 10, 0.95, (0.7224672001371106, 1.0)),
            (50, 101, 0.95, (0.3995266805102293, 0.5909351080679871)),
            (90, 101, 0.95, (0.8154299832554899, 0.938088719065415)),
            (101, 101, 0.95, (0.9633593536001439, 1.0)),
            (81, 263, 0.99, (0.24013690268760773, 0.38528250231822986)),
            (81, 263, 0.90, (0.2633136171884814, 0.35656634960848815)),
        ];
        for (x, n, conf, expected) in cases {
            assert_interval(wilson_interval(x, n, conf), expected, 1e-12);
        }
    }

    #[test]
    fn wilson_edge_cases() {
        assert_eq!(wilson_interval(0, 0, 0.95), (0.0, 1.0));
        assert_eq!(wilson_interval(0, 7, 0.95).0, 0.0);
        assert_eq!(wilson_interval(7, 7, 0.95).1, 1.0);
        // More successes than trials is a caller bug; it is clamped, never out of [0, 1].
        assert_eq!(wilson_interval(9, 7, 0.95), wilson_interval(7, 7, 0.95));
        for bad in [1.5, 1.0, 0.0, f64::NAN] {
            let (lo, hi) = wilson_interval(3, 7, bad);
            assert!(lo.is_nan() && hi.is_nan(), "confidence {bad}");
        }
        // Higher confidence, wider interval.
        let (l90, h90) = wilson_interval(40, 101, 0.90);
        let (l99, h99) = wilson_interval(40, 101, 0.99);
        assert!(l99 < l90 && h99 > h90);
    }

    #[test]
    fn clopper_pearson_matches_newcombe_1998() {
        // Newcombe (1998), Table II, method 5 (exact, Clopper-Pearson), 95%.
        assert_interval(clopper_pearson_interval(81, 263, 0.95), (0.2527, 0.3676), 5e-5);
        assert_interval(clopper_pearson_interval(15, 148, 0.95), (0.0578, 0.1617), 5e-5);
        assert_interval(clopper_pearson_interval(0, 20, 0.95), (0.0, 0.1684), 5e-5);
        assert_interval(clopper_pearson_interval(1, 29, 0.95), (0.0009, 0.1776), 5e-5);
    }

    #[test]
    fn clopper_pearson_matches_statsmodels() {
        // Printed by statsmodels 0.15.0, proportion_confint(x, n, 0.05, method="beta").
        let cases = [
            (81, 263, (0.25273674558527126, 0.3676219226013514)),
            (1, 29, (0.000872646883579922, 0.17764429548872293)),
            (0, 10, (0.0, 0.30849710781876083)),
            (10, 10, (0.6915028921812392, 1.0)),
            (50, 101, (0.3940399605228716, 0.5963569324904932)),
            (90, 101, (0.8134799047890736, 0.944362776164697)),
            (101, 101, (0.9641353796099963, 1.0)),
        ];
        for (x, n, expected) in cases {
            assert_interval(clopper_pearson_interval(x, n, 0.95), expected, 1e-10);
        }
        assert_eq!(clopper_pearson_interval(0, 0, 0.95), (0.0, 1.0));
    }

    #[test]
    fn clopper_pearson_contains_wilson_for_101_trials() {
        // The exact interval is the conservative one: wider than Wilson at every count of
        // the benchmark's 101-trial cells except where both hit a bound.
        for x in 1..101 {
            let (wl, wh) = wilson_interval(x, 101, 0.95);
            let (cl, ch) = clopper_pearson_interval(x, 101, 0.95);
            assert!(ch - cl > wh - wl, "x = {x}");
        }
    }

    #[test]
    fn mcnemar_exact_reference_values() {
        // Fagerland, Lydersen, Laake, "The McNemar test for binary matched-pairs data:
        // mid-p and asymptotic are better than exact conditional", BMC Medical Research
        // Methodology 13:91 (2013), worked example with discordant counts 1 and 7: exact
        // conditional p = 0.070 (= 2 * 9/256 = 0.0703125).
        assert!(close(mcnemar_exact(1, 7), 0.0703125, 1e-15));
        // Exact rationals, also printed by scipy 1.17.1 binomtest(min, b + c, 0.5).pvalue:
        // b=2, c=8: 2 * (1 + 10 + 45) / 1024 = 0.109375; b=0, c=5: 2 / 32 = 0.0625.
        assert!(close(mcnemar_exact(2, 8), 0.109375, 1e-15));
        assert!(close(mcnemar_exact(8, 2), 0.109375, 1e-15));
        assert!(close(mcnemar_exact(0, 5), 0.0625, 1e-15));
        assert!(close(mcnemar_exact(3, 10), 0.09228515625, 1e-15));
        // Printed by scipy 1.17.1, binomtest(min(b, c), b + c, 0.5).pvalue.
        let cases = [(7, 13, 0.26317596435546875), (10, 40, 2.3861331676755526e-05), (59, 121, 4.4344492637551645e-06), (1000, 1100, 0.03072070786424249)];
        for (b, c, p) in cases {
            let got = mcnemar_exact(b, c);
            assert!(close(got, p, 1e-10 * p), "mcnemar({b}, {c}) = {got}, want {p}");
        }
    }

    #[test]
    fn mcnemar_exact_edge_cases() {
        assert_eq!(mcnemar_exact(0, 0), 1.0);
        assert_eq!(mcnemar_exact(5, 5), 1.0);
        assert_eq!(mcnemar_exact(500, 501), 1.0);
        // Counts that would overflow a factorial or underflow 0.5^n: computed in log space.
        // Printed by scipy 1.17.1, binomtest(b, b + c, 0.5).pvalue.
        let cases = [(4_990_000, 5_010_000, 2.5448004911550766e-10), (49_000, 51_000, 2.5887160383468943e-10), (49_990, 50_010, 0.952089349813629)];
        for (b, c, p) in cases {
            let got = mcnemar_exact(b, c);
            assert!(close(got, p, 1e-7 * p), "mcnemar({b}, {c}) = {got}, want {p}");
        }
        // 2 * 0.5^1000 = 2^-999, near the bottom of the f64 range but representable.
        assert!(close(mcnemar_exact(0, 1000).log2(), -999.0, 1e-9));
    }

    #[test]
    fn paired_counts_counts_and_rejects_unequal_lengths() {
        let a = [true, true, false, false, true];
        let b = [true, false, true, false, false];
        assert_eq!(paired_counts(&a, &b).unwrap(), (1, 2, 1, 1));
        assert_eq!(paired_counts(&[], &[]).unwrap(), (0, 0, 0, 0));
        let err = paired_counts(&a, &b[..3]).unwrap_err();
        assert!(matches!(err, ReportError::UnequalLengths { a: 5, b: 3 }));
    }

    #[test]
    fn holm_matches_a_hand_computed_family() {
        // The audit's six raw p of g2n2 vs gsp (issue 28), by hand: sorted 0.0005, 0.0005,
        // 0.011, 0.035, 0.044, 0.065 times 6, 5, 4, 3, 2, 1 = 0.003, 0.0025 -> 0.003 (kept
        // monotone), 0.044, 0.105, 0.088 -> 0.105, 0.065 -> 0.105; three stay under 0.05.
        let raw = [0.0005, 0.065, 0.0005, 0.044, 0.035, 0.011];
        let adj = holm(&raw);
        let want = [0.003, 0.105, 0.003, 0.105, 0.105, 0.044];
        for (a, w) in adj.iter().zip(want) {
            assert!((a - w).abs() < 1e-12, "{adj:?}");
        }
        assert_eq!(adj.iter().filter(|&&p| p < 0.05).count(), 3);
        assert_eq!(holm(&[0.2]), vec![0.2]);
        assert_eq!(holm(&[0.6, 0.9]), vec![1.0, 1.0]);
        assert!(holm(&[]).is_empty());
    }
}
