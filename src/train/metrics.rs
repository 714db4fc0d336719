//! Binary-classifier metrics on held-out candidates: ROC-AUC (the rank statistic, ties counted
//! half), and accuracy and precision at a threshold.

/// Metrics of scores against labels.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Metrics {
    /// Area under the ROC curve; `None` when one class is absent.
    pub auc: Option<f64>,
    /// Accuracy at the threshold.
    pub accuracy: f64,
    /// Precision at the threshold; `None` when nothing is predicted positive.
    pub precision: Option<f64>,
    /// Recall at the threshold; `None` without positives.
    pub recall: Option<f64>,
    /// Examples.
    pub n: usize,
    /// Positives.
    pub positives: usize,
}

/// ROC-AUC = P(score of a random positive > score of a random negative), ties half.
pub fn roc_auc(scores: &[f32], labels: &[u8]) -> Option<f64> {
    let mut order: Vec<usize> = (0..scores.len()).collect();
    order.sort_by(|&a, &b| scores[a].total_cmp(&scores[b]));
    let (pos, neg) = (labels.iter().filter(|&&l| l == 1).count(), labels.iter().filter(|&&l| l != 1).count());
    if pos == 0 || neg == 0 {
        return None;
    }
    // Mid-ranks of tied groups; AUC = (sum of positive ranks - pos (pos + 1) / 2) / (pos neg).
    let mut rank_sum = 0.0;
    let mut i = 0;
    while i < order.len() {
        let mut j = i;
        while j + 1 < order.len() && scores[order[j + 1]] == scores[order[i]] {
            j += 1;
        }
        let mid = (i + j) as f64 / 2.0 + 1.0;
        rank_sum += mid * order[i..=j].iter().filter(|&&k| labels[k] == 1).count() as f64;
        i = j + 1;
    }
    Some((rank_sum - (pos * (pos + 1)) as f64 / 2.0) / (pos as f64 * neg as f64))
}

/// All metrics, predicting positive where `score >= threshold`.
pub fn evaluate(scores: &[f32], labels: &[u8], threshold: f32) -> Metrics {
    let (mut tp, mut fp, mut tn, mut fneg) = (0usize, 0usize, 0usize, 0usize);
    for (&s, &l) in scores.iter().zip(labels) {
        match (s >= threshold, l == 1) {
            (true, true) => tp += 1,
            (true, false) => fp += 1,
            (false, false) => tn += 1,
            (false, true) => fneg += 1,
        }
    }
    let n = scores.len();
    Metrics {
        auc: roc_auc(scores, labels),
        accuracy: (tp + tn) as f64 / n.max(1) as f64,
        precision: (tp + fp > 0).then(|| tp as f64 / (tp + fp) as f64),
        recall: (tp + fneg > 0).then(|| tp as f64 / (tp + fneg) as f64),
        n,
        positives: tp + fneg,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// AUC by its definition, over all pairs.
    fn naive_auc(s: &[f32], l: &[u8]) -> f64 {
        let (mut num, mut den) = (0.0, 0.0);
        for i in 0..s.len() {
            for j in 0..s.len() {
                if l[i] == 1 && l[j] == 0 {
                    den += 1.0;
                    num += if s[i] > s[j] {
                        1.0
                    } else if s[i] == s[j] {
                        0.5
                    } else {
                        0.0
                    };
                }
            }
        }
        num / den
    }

    #[test]
    fn auc_matches_the_pairwise_definition_with_ties() {
        let s = [0.1, 0.4, 0.35, 0.8, 0.4, 0.4, 0.9, 0.0, 0.35];
        let l = [0, 1, 0, 1, 0, 1, 1, 0, 1];
        assert!((roc_auc(&s, &l).unwrap() - naive_auc(&s, &l)).abs() < 1e-12);
        assert_eq!(roc_auc(&[0.1, 0.9], &[0, 1]), Some(1.0));
        assert_eq!(roc_auc(&[0.9, 0.1], &[0, 1]), Some(0.0));
        assert_eq!(roc_auc(&[0.5, 0.5], &[0, 1]), Some(0.5));
        assert_eq!(roc_auc(&[0.5, 0.7], &[1, 1]), None);
        let m = evaluate(&s, &l, 0.5);
        assert_eq!((m.n, m.positives), (9, 5));
        assert!((m.precision.unwrap() - 1.0).abs() < 1e-12 && (m.accuracy - 6.0 / 9.0).abs() < 1e-12);
    }
}
