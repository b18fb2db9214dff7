//! Which representation a composition is evaluated as: NeuForm (in a
//! blending mode), or either network alone.

use neuform_model::blend::BlendMode;

/// Which representation to evaluate.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variant {
    /// NeuForm: blended by the blending field, in the given mode.
    NeuForm(BlendMode),
    /// The generalizable network alone (lambda = 1 everywhere).
    Generalizable,
    /// The overfitted network(s) alone (lambda = 0 everywhere).
    Overfitted,
}

impl Variant {
    /// Every variant: the three representations and NeuForm's other
    /// blending modes (the ablations).
    pub const ALL: [Variant; 6] = [
        Variant::NeuForm(BlendMode::Parameters),
        Variant::Generalizable,
        Variant::Overfitted,
        Variant::NeuForm(BlendMode::QueryOnly),
        Variant::NeuForm(BlendMode::OccupancyOnly),
        Variant::NeuForm(BlendMode::Occupancy),
    ];

    /// Its name on the command line, in the Studio's requests and in reports.
    pub fn name(self) -> &'static str {
        match self {
            Variant::NeuForm(BlendMode::Parameters) => "neuform",
            Variant::NeuForm(BlendMode::QueryOnly) => "neuform-query-only",
            Variant::NeuForm(BlendMode::OccupancyOnly) => "neuform-occupancy-only",
            Variant::NeuForm(BlendMode::Occupancy) => "neuform-occupancy-blend",
            Variant::Generalizable => "generalizable",
            Variant::Overfitted => "overfitted",
        }
    }
}

/// By hand: clap derives `ValueEnum` only for variants without data.
impl clap::ValueEnum for Variant {
    fn value_variants<'a>() -> &'a [Self] {
        &Self::ALL
    }

    fn to_possible_value(&self) -> Option<clap::builder::PossibleValue> {
        Some(clap::builder::PossibleValue::new(self.name()))
    }
}

impl std::str::FromStr for Variant {
    type Err = String;

    /// By [`clap::ValueEnum`]'s names, so the Studio's requests and the
    /// command line read the same words.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        <Self as clap::ValueEnum>::from_str(s, false).map_err(|_| {
            let names: Vec<&str> = Self::ALL.iter().map(|v| v.name()).collect();
            format!("unknown variant {s:?}: expected one of {}", names.join(", "))
        })
    }
}
