//! Enumerations of the core as clap `ValueEnum`s: the names come from the core (its serde
//! spellings), so the command line, the scenario files and `--help` agree.

use clap::builder::PossibleValue;
use clap::ValueEnum;
use mrarm_core::analysis::frf::Input;
use mrarm_core::damper::fluid::Fluid;
use mrarm_core::damper::DamperModel;
use mrarm_core::scenario::model_name;
use std::sync::OnceLock;

/// A damper model on the command line (`--model bouc-wen`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ModelArg(pub DamperModel);

impl ValueEnum for ModelArg {
    fn value_variants<'a>() -> &'a [Self] {
        static ALL: OnceLock<Vec<ModelArg>> = OnceLock::new();
        ALL.get_or_init(|| DamperModel::ALL.iter().map(|m| ModelArg(*m)).collect())
    }

    fn to_possible_value(&self) -> Option<PossibleValue> {
        static NAMES: OnceLock<Vec<(DamperModel, &'static str)>> = OnceLock::new();
        let names = NAMES.get_or_init(|| {
            DamperModel::ALL
                .iter()
                .map(|m| (*m, &*Box::leak(model_name(*m).into_boxed_str())))
                .collect()
        });
        names
            .iter()
            .find(|(m, _)| *m == self.0)
            .map(|(_, n)| PossibleValue::new(*n))
    }
}

/// The excitation of a frequency response (`--input road`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct InputArg(pub Input);

impl ValueEnum for InputArg {
    fn value_variants<'a>() -> &'a [Self] {
        &[
            InputArg(Input::ZA),
            InputArg(Input::Theta),
            InputArg(Input::Road),
        ]
    }

    fn to_possible_value(&self) -> Option<PossibleValue> {
        Some(PossibleValue::new(self.0.name()))
    }
}

/// An MR fluid by name (`--fluid MRF-132DG`).
#[derive(Clone, Debug, PartialEq)]
pub struct FluidArg(pub Fluid);

impl ValueEnum for FluidArg {
    fn value_variants<'a>() -> &'a [Self] {
        static ALL: OnceLock<Vec<FluidArg>> = OnceLock::new();
        ALL.get_or_init(|| {
            Fluid::names()
                .into_iter()
                .filter_map(Fluid::by_name)
                .map(FluidArg)
                .collect()
        })
    }

    fn to_possible_value(&self) -> Option<PossibleValue> {
        Some(PossibleValue::new(self.0.name))
    }
}
