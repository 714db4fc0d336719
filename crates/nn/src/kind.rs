//! Which network: one name per network, used alike by `train NET`, `evaluate --nets`, the
//! weights file (`weights/next/NAME.safetensors`) and its sidecar's `network` field.

/// Every network the tool trains.
// The variants' comments are not doc comments: clap would print each as a paragraph of
// every command's help.
#[allow(missing_docs)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, clap::ValueEnum)]
pub enum NetKind {
    // The voxel autoencoder (its encoder gives the graph networks' node features).
    #[value(name = "autoencoder")]
    Autoencoder,
    // Shape completion (the completed-normal sampler).
    #[value(name = "shape-completion")]
    ShapeCompletion,
    // GSP's per-object scorer.
    #[value(name = "gsp")]
    Gsp,
    // G2N2's graph scorer.
    #[value(name = "g2n2")]
    G2n2,
    // The ablation without message passing.
    #[value(name = "g2n2-nomsg")]
    G2n2NoMsg,
    // The ablation with a fully connected network over node slots.
    #[value(name = "g2n2-fcn")]
    G2n2Fcn,
    // The ablation with GCN layers.
    #[value(name = "g2n2-gcn")]
    G2n2Gcn,
    // 6gn's grasp evaluator.
    #[value(name = "6gn-evaluator")]
    SixDofEvaluator,
    // 6gn's grasp sampler (a VAE).
    #[value(name = "6gn-sampler")]
    SixDofSampler,
}

impl NetKind {
    /// All of them, in training order (the autoencoder first: the graph networks need it).
    pub const ALL: [NetKind; 9] = [Self::Autoencoder, Self::ShapeCompletion, Self::Gsp, Self::G2n2, Self::G2n2NoMsg, Self::G2n2Fcn, Self::G2n2Gcn, Self::SixDofEvaluator, Self::SixDofSampler];
    /// The candidate scorers `evaluate` compares on the same held-out candidates.
    pub const SCORERS: [NetKind; 5] = [Self::Gsp, Self::G2n2, Self::G2n2NoMsg, Self::G2n2Fcn, Self::G2n2Gcn];

    /// Its name.
    pub fn name(self) -> &'static str {
        match self {
            Self::Autoencoder => "autoencoder",
            Self::ShapeCompletion => "shape-completion",
            Self::Gsp => "gsp",
            Self::G2n2 => "g2n2",
            Self::G2n2NoMsg => "g2n2-nomsg",
            Self::G2n2Fcn => "g2n2-fcn",
            Self::G2n2Gcn => "g2n2-gcn",
            Self::SixDofEvaluator => "6gn-evaluator",
            Self::SixDofSampler => "6gn-sampler",
        }
    }

    /// The kind named `name`, or an error listing the names.
    pub fn by_name(name: &str) -> Result<NetKind, String> {
        Self::ALL.into_iter().find(|k| k.name() == name).ok_or_else(|| format!("unknown network '{name}'; one of: {}", Self::ALL.map(|k| k.name()).join(", ")))
    }

    /// The name sidecars written before the names were unified carry (`shape_completion`,
    /// `nomsg`, ...); loading still accepts it.
    pub fn former_sidecar_name(self) -> &'static str {
        match self {
            Self::ShapeCompletion => "shape_completion",
            Self::G2n2NoMsg => "nomsg",
            Self::G2n2Fcn => "fcn",
            Self::G2n2Gcn => "gcn",
            Self::SixDofEvaluator => "6gn_evaluator",
            Self::SixDofSampler => "6gn_sampler",
            other => other.name(),
        }
    }

    /// G2N2 or one of its ablations: scores candidate graphs over the encoder's node features.
    pub fn is_graph_scorer(self) -> bool {
        matches!(self, Self::G2n2 | Self::G2n2NoMsg | Self::G2n2Fcn | Self::G2n2Gcn)
    }

    /// One of 6gn's networks (trained on target point clouds, not voxel grids).
    pub fn is_sixdof(self) -> bool {
        matches!(self, Self::SixDofEvaluator | Self::SixDofSampler)
    }

    /// Trained to classify grasp success (AUC, accuracy and precision apply).
    pub fn is_classifier(self) -> bool {
        !matches!(self, Self::Autoencoder | Self::ShapeCompletion | Self::SixDofSampler)
    }
}

impl std::fmt::Display for NetKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::NetKind;
    use clap::ValueEnum;

    #[test]
    fn one_name_per_network() {
        for k in NetKind::ALL {
            // The command line's name is the one the rest of the tool uses.
            assert_eq!(k.to_possible_value().expect("every kind is listed").get_name(), k.name());
            assert_eq!(NetKind::by_name(k.name()), Ok(k));
        }
        assert_eq!(NetKind::value_variants().len(), NetKind::ALL.len());
        assert!(NetKind::by_name("g2n2_nomsg").unwrap_err().contains("g2n2-nomsg"));
    }
}
